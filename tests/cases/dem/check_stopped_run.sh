#!/usr/bin/env bash
# A DEM run that stops early still closes its outputs (issue 17 item 9; docs/dem/output-and-export.md
# "A run that stops early"): series.csv holds complete rows only, and simulate.json says that the
# run stopped early, why, and the state where it stopped.
#   1. SIGTERM mid-run: the run stops after the step under way, writes its summary and its
#      checkpoint, and ends by the signal (exit status 143); no .part file is left.
#   2. series.csv grows past a file-size limit mid-run: exit 2 naming series.csv, the summary
#      written, series.csv cut back to complete rows.
#   check_stopped_run.sh CHUTE BASE_CASE SCRATCH_DIR
set -uo pipefail
chute=$1 base=$2 scratch=$3
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
# whole_series FILE WHAT: a header and rows of 12 numbers, each line ended by a newline.
whole_series() {
  [[ -s $1 ]] || { fail "$2: no series.csv"; return; }
  [[ $(tail -c 1 "$1" | od -An -c | tr -d ' ') == '\n' ]] || fail "$2: series.csv ends mid-row"
  local bad
  bad=$(tail -n +2 "$1" | awk -F, 'NF != 12 { print NR + 1 ": " $0 }' | head -3)
  [[ -z $bad ]] || fail "$2: series.csv has incomplete rows: $bad"
  [[ $(head -1 "$1") == "time [s],"* ]] || fail "$2: series.csv has no header"
}
# stopped_summary JSON WHAT PATTERN: simulate.json parses, completed is false and
# stopped_because matches PATTERN.
stopped_summary() {
  python3 - "$1" "$3" <<'PY' || fail "$2: simulate.json does not say why the run stopped"
import json, re, sys
j = json.load(open(sys.argv[1]))
assert j["completed"] is False, j.get("completed")
assert re.search(sys.argv[2], j["stopped_because"]), j["stopped_because"]
assert any("stopped early" in w for w in j["warnings"]), j["warnings"]
PY
}

# 1. SIGTERM. 20 spheres for 1000 s with a row every 1 ms and checkpoints: far longer than the
# wait. The run is stopped once three rows are there.
long_case=$scratch/long.yaml
sed -e 's/^  end_time: 0.01 s$/  end_time: 1000 s/' "$base" >"$long_case"
printf '  output:\n    series_interval: 1 ms\n    checkpoint_interval: 500 s\n' >>"$long_case"
out=$scratch/sigterm
"$chute" simulate "$long_case" -o "$out" >/dev/null 2>"$scratch/sigterm.log" &
pid=$!
for _ in $(seq 1 3000); do
  [[ -f $out/series.csv && $(wc -l <"$out/series.csv") -ge 4 ]] && break
  sleep 0.01
done
kill -TERM "$pid" 2>/dev/null || fail "SIGTERM: the run had ended before it was signalled"
wait "$pid"
rc=$?
[[ $rc -eq 143 ]] || fail "SIGTERM: exit status $rc, expected 143 (ended by SIGTERM): $(cat "$scratch/sigterm.log")"
whole_series "$out/series.csv" "SIGTERM"
stopped_summary "$out/simulate.json" "SIGTERM" "^stopped by SIGTERM at t = .* of 1000 s"
[[ -s $out/simulate.txt ]] || fail "SIGTERM: no simulate.txt"
[[ -s $out/checkpoint.bin ]] || fail "SIGTERM: no checkpoint at the stop"
grep -q "stopped by SIGTERM" "$scratch/sigterm.log" || fail "SIGTERM: the run did not say it stopped"
left=$(find "$out" -name '*.part')
[[ -z $left ]] || fail "SIGTERM: .part file(s) left: $left"

# 2. A file-size limit of 4 KiB: series.csv (a 230-byte header, rows of about 130 bytes every
# 0.1 ms for 10 ms) outgrows it after about 30 rows; the summary (about 3 kB) still fits.
# SIGXFSZ is ignored so that the write fails with EFBIG, as on a full disk.
limited_case=$scratch/limited.yaml
cp "$base" "$limited_case"
printf '  output:\n    series_interval: 0.1 ms\n' >>"$limited_case"
out=$scratch/limited
trap '' XFSZ
err=$( (ulimit -f 4 && "$chute" simulate "$limited_case" -o "$out" >/dev/null) 2>&1)
rc=$?
trap - XFSZ
[[ $rc -eq 2 ]] || fail "file-size limit: exit code $rc, expected 2: $err"
[[ $(printf '%s\n' "$err" | grep -c '^error:') -eq 1 ]] || fail "file-size limit: expected one error line: $err"
[[ $err == *"cannot write '$out/series.csv'"* ]] || fail "file-size limit: the error does not name series.csv: $err"
whole_series "$out/series.csv" "file-size limit"
stopped_summary "$out/simulate.json" "file-size limit" "cannot write '.*series.csv'"
left=$(find "$out" -name '*.part')
[[ -z $left ]] || fail "file-size limit: .part file(s) left: $left"

if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "ok: a run stopped by SIGTERM or by a failed write leaves whole series rows and a summary saying why"
