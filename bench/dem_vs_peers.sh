#!/usr/bin/env bash
# The DEM peer benchmark against LIGGGHTS 3.8 and LAMMPS (Debian packages `liggghts`, `lammps`,
# installed here) on the settle case, one core, every law against its peer:
#   full                   Hertz + Mindlin + SJKR + EPSD2   LIGGGHTS settle.in
#   hertz_mindlin          Hertz + Mindlin                  LAMMPS gran/hertz/history
#   hertz_mindlin          Hertz + Mindlin                  LAMMPS granular (hertz/material, tsuji)
#   hertz_mindlin_rolling  Hertz + Mindlin + EPSD2          LAMMPS granular + rolling sds
# Each pair runs REPEATS times, peer and chute alternating (the order flips every repeat, so a
# drift of the machine's speed falls on both); it prints each run's particle-timesteps per second
# per phase, the median of the pairs' ratios, peak memory and the final bed heights.
# LAMMPS starts from chute's pack (bench_dem_settle writes it; create_atoms random would overlap).
#
#   bash bench/dem_vs_peers.sh [N=10000] [NCOLL=25000] [NDENSE=10000] [REPEATS=3] [CASES=all]
# CASES: a comma list of liggghts,hertz_history,granular,granular_rolling.
set -euo pipefail
N=${1:-10000}
NCOLL=${2:-25000}
NDENSE=${3:-10000}
REPEATS=${4:-3}
CASES=${5:-liggghts,hertz_history,granular,granular_rolling}
root=$(cd "$(dirname "$0")/.." && pwd)

if ! command -v liggghts >/dev/null || ! command -v lmp >/dev/null || ! [ -x /usr/bin/time ]; then
  echo "installing liggghts, lammps and time (Debian packages)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq --no-install-recommends liggghts lammps time >/dev/null
fi
build=${BUILD_DIR:-$root/build/release}
if ! [ -x "$build/bench/bench_dem_settle" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" --target bench_dem_settle >/dev/null
chute=$build/bench/bench_dem_settle

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root/bench/liggghts/settle.in" "$root"/bench/lammps/*.in "$work/"
W=$(awk -v n="$N" 'BEGIN{printf "%.10g", 0.2*sqrt(n/10000.0)}')
params=$(python3 "$root/bench/lammps/matched_parameters.py")
"$chute" "$N" 0 0 full "$work/pack.data" >/dev/null
echo "settle: N=$N, collapse $NCOLL steps, dense $NDENSE steps, $REPEATS repeats, 1 core" \
  "($(nproc) cores, $(uname -m), LAMMPS $(lmp -h | sed -n 's/^Large-scale.*Simulator - //p' | head -1))"

# peer_run CASE OUT: runs the peer of CASE, its log in OUT.
peer_run() {
  local args=()
  case $1 in
    liggghts) (cd "$work" && /usr/bin/time -f "%M" -o "$2.mem" liggghts -in settle.in -var N "$N" \
                 -var NCOLL "$NCOLL" -var NDENSE "$NDENSE" -log none >"$2") ;;
    hertz_history) args=(-in settle_hertz_history.in) ;;
    granular) args=(-in settle_granular.in -var ROLL 0) ;;
    granular_rolling) args=(-in settle_granular.in -var ROLL 1) ;;
  esac
  if [ ${#args[@]} -gt 0 ]; then
    # shellcheck disable=SC2086 # params is a list of -var NAME VALUE words
    (cd "$work" && /usr/bin/time -f "%M" -o "$2.mem" lmp "${args[@]}" -var PACK pack.data -var W "$W" \
      -var NCOLL "$NCOLL" -var NDENSE "$NDENSE" $params -log none >"$2")
  fi
}
law_of() {
  case $1 in
    liggghts) echo full ;;
    hertz_history | granular) echo hertz_mindlin ;;
    granular_rolling) echo hertz_mindlin_rolling ;;
  esac
}
peer_name() {
  case $1 in
    liggghts) echo "LIGGGHTS 3.8 settle.in" ;;
    hertz_history) echo "LAMMPS gran/hertz/history" ;;
    granular) echo "LAMMPS granular" ;;
    granular_rolling) echo "LAMMPS granular + rolling sds" ;;
  esac
}
# "Loop time of T on P procs for S steps with N atoms": the setup run first, then the phases.
peer_rate() { grep '^Loop time of' "$1" | sed -n "$2p" | awk '{print $12 * $9 / $4}'; }
chute_rate() {
  awk -v ph="$2" '$1=="PHASE" && $2==ph {for(i=1;i<=NF;i++) if($i ~ /^particle_steps_per_second=/){split($i,a,"="); print a[2]}}' "$1"
}
median() { sort -g | awk '{v[NR]=$1} END{print (NR%2) ? v[(NR+1)/2] : 0.5*(v[NR/2]+v[NR/2+1])}'; }

printf '\n%-32s %-9s %14s %14s %7s %18s %16s\n' peer phase "peer [p-st/s]" "chute [p-st/s]" ratio \
  "peak RSS peer/chute" "zmax peer/chute"
IFS=, read -r -a cases <<<"$CASES"
for c in "${cases[@]}"; do
  law=$(law_of "$c")
  : >"$work/ratios.collapse" && : >"$work/ratios.dense"
  for r in $(seq 1 "$REPEATS"); do
    if [ $((r % 2)) -eq 1 ]; then
      peer_run "$c" "$work/peer.out"
      /usr/bin/time -f "%M" -o "$work/chute.out.mem" "$chute" "$N" "$NCOLL" "$NDENSE" "$law" >"$work/chute.out"
    else
      /usr/bin/time -f "%M" -o "$work/chute.out.mem" "$chute" "$N" "$NCOLL" "$NDENSE" "$law" >"$work/chute.out"
      peer_run "$c" "$work/peer.out"
    fi
    if [ "$(grep -c '^Loop time of' "$work/peer.out")" -lt 3 ]; then
      echo "$(peer_name "$c") did not finish both phases:" >&2
      tail -20 "$work/peer.out" >&2
      exit 1
    fi
    for ph in collapse dense; do
      line=2 && [ $ph = dense ] && line=3
      p=$(peer_rate "$work/peer.out" $line)
      q=$(chute_rate "$work/chute.out" $ph)
      awk -v a="$q" -v b="$p" 'BEGIN{print a/b}' >>"$work/ratios.$ph"
      pm=$(awk '{printf "%.1f", $1/1024}' "$work/peer.out.mem")
      qm=$(awk '{printf "%.1f", $1/1024}' "$work/chute.out.mem")
      zp=$(sed -n 's/.*PHASE2_DONE.*zmax=\([0-9.e+-]*\).*/\1/p' "$work/peer.out" | head -1)
      zq=$(sed -n 's/.*zmax=\([0-9.]*\).*/\1/p' "$work/chute.out" | head -1)
      printf '%-32s %-9s %14.4g %14.4g %7.2f %18s %16s\n' "$(peer_name "$c") #$r" $ph "$p" "$q" \
        "$(tail -1 "$work/ratios.$ph")" "$pm/$qm MiB" "$(printf '%.3f/%.3f' "$zp" "$zq")"
    done
  done
  printf '%-32s median of the ratios: collapse %.2f, dense %.2f (chute law %s)\n\n' "$(peer_name "$c")" \
    "$(median <"$work/ratios.collapse")" "$(median <"$work/ratios.dense")" "$law"
done
