#!/usr/bin/env bash
# The DEM peer benchmark: the settle case of bench/liggghts/settle.in (copied from the project's
# shared benchmark inputs) run by LIGGGHTS 3.8 (Debian package `liggghts`, installed here) and by
# chute (bench_dem_settle, the same physics), one after the other on NP ranks (mpirun -np NP for
# both when NP > 1); prints particle-timesteps per second of both per phase, their ratio, peak
# memory (NP = 1) and chute's halo traffic (NP > 1).
#
#   bash bench/dem_vs_liggghts.sh [N=10000] [NCOLL=25000] [NDENSE=10000] [NP=1]
set -euo pipefail
N=${1:-10000}
NCOLL=${2:-25000}
NDENSE=${3:-10000}
NP=${4:-1}
root=$(cd "$(dirname "$0")/.." && pwd)

if ! command -v liggghts >/dev/null || ! [ -x /usr/bin/time ]; then
  echo "installing liggghts and time (Debian packages)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq liggghts time >/dev/null
fi
launch=()
if [ "$NP" -gt 1 ]; then
  launch=(mpirun -np "$NP" --allow-run-as-root)
  # Only where the ranks outnumber the cores: oversubscribed, Open MPI yields the core while it
  # polls for messages, which slows both codes' exchanges.
  [ "$NP" -gt "$(nproc)" ] && launch+=(--oversubscribe)
fi
build=${BUILD_DIR:-$root/build/release}
if ! [ -x "$build/bench/bench_dem_settle" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" --target bench_dem_settle >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root/bench/liggghts/settle.in" "$work/"
echo "settle: N=$N, collapse $NCOLL steps, dense $NDENSE steps, $NP rank(s) ($(nproc) cores, $(uname -m))"

(cd "$work" && /usr/bin/time -f "%M" -o liggghts.mem \
  "${launch[@]}" liggghts -in settle.in -var N "$N" -var NCOLL "$NCOLL" -var NDENSE "$NDENSE" -log none \
  >liggghts.out)
(cd "$work" && /usr/bin/time -f "%M" -o chute.mem \
  "${launch[@]}" "$build/bench/bench_dem_settle" "$N" "$NCOLL" "$NDENSE" >chute.out)

# LIGGGHTS: "Loop time of T on P procs for S steps with N atoms", the setup run first.
mapfile -t loops < <(grep '^Loop time of' "$work/liggghts.out")
if [ "${#loops[@]}" -lt 3 ]; then
  echo "LIGGGHTS did not finish both phases:" >&2
  tail -20 "$work/liggghts.out" >&2
  exit 1
fi
lig_rate() { awk '{print $12 * $9 / $4}' <<<"$1"; } # atoms * steps / seconds
lig_collapse=$(lig_rate "${loops[1]}")
lig_dense=$(lig_rate "${loops[2]}")
chute_collapse=$(awk '/^PHASE collapse/{for(i=1;i<=NF;i++) if($i ~ /^particle_steps_per_second=/){split($i,a,"="); print a[2]}}' "$work/chute.out")
chute_dense=$(awk '/^PHASE dense/{for(i=1;i<=NF;i++) if($i ~ /^particle_steps_per_second=/){split($i,a,"="); print a[2]}}' "$work/chute.out")
lig_mem=$(cat "$work/liggghts.mem")
chute_mem=$(cat "$work/chute.mem")

grep -E '^(chute settle|PHASE|HALO|MEMORY)' "$work/chute.out"
grep -E 'zmax|PHASE2_DONE' "$work/liggghts.out" | tail -2 || true
printf '\n%-10s %18s %18s %8s\n' phase "LIGGGHTS [p-st/s]" "chute [p-st/s]" ratio
printf '%-10s %18.4g %18.4g %8.2f\n' collapse "$lig_collapse" "$chute_collapse" \
  "$(awk -v a="$chute_collapse" -v b="$lig_collapse" 'BEGIN{print a/b}')"
printf '%-10s %18.4g %18.4g %8.2f\n' dense "$lig_dense" "$chute_dense" \
  "$(awk -v a="$chute_dense" -v b="$lig_dense" 'BEGIN{print a/b}')"
[ "$NP" -gt 1 ] && exit 0 # /usr/bin/time sees mpirun, not the ranks: no memory comparison
printf '%-10s %15.1f MiB %15.1f MiB %8.2f\n' "peak RSS" "$(awk -v k="$lig_mem" 'BEGIN{print k/1024}')" \
  "$(awk -v k="$chute_mem" 'BEGIN{print k/1024}')" "$(awk -v a="$chute_mem" -v b="$lig_mem" 'BEGIN{print a/b}')"
