#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded number of inputs and time (issue 17): its seed corpus (tests/fuzz/corpus/...,
# read only) plus a scratch corpus it grows, inputs up to MAX_LEN bytes (default 4 kB; a checkpoint
# payload is about 8 kB), 5 s per input, 2 GB. Exit 0 when
# nothing was found; otherwise libFuzzer's report and the crashing input (saved in WORK) fail the
# test. 77 (ctest skips) when the target was not built (no clang with libFuzzer).
#   run_fuzzer.sh FUZZER SEED_DIR WORK_DIR SECONDS [MAX_LEN]
set -uo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4 max_len=${5:-4096}
if [[ ! -x $fuzzer ]]; then
  echo "skipped: $fuzzer was not built (clang++ with libFuzzer is needed)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/corpus" || exit 1
cd "$work" || exit 1
# A fixed seed and run count make the test repeatable: the same inputs on every machine, found
# faults reproduce and a passing tree stays passing. FUZZ_SEED=0 (libFuzzer's random seed) and a
# larger FUZZ_RUNS explore further; SECONDS caps the time either way.
"$fuzzer" -seed="${FUZZ_SEED:-1}" -runs="${FUZZ_RUNS:-10000}" -max_total_time="$seconds" \
  -max_len="$max_len" -timeout=5 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$seeds" >"$work/log" 2>&1
rc=$?
tail -n 25 "$work/log"
if ((rc != 0)); then
  echo "FAIL: $(basename "$fuzzer") exit $rc; inputs kept in $work: $(ls "$work" | grep -E '^(crash|leak|timeout|oom)-' | tr '\n' ' ')"
  exit 1
fi
echo "ok: $(basename "$fuzzer"), $seconds s, $(ls "$work/corpus" | wc -l) new inputs, no crash"
