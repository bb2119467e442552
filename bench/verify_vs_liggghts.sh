#!/usr/bin/env bash
# The chute verification case against LIGGGHTS (bench/README.md, "The verification case"): the
# DEM of `chute verify --quick` on example 05 (ore loaded onto the feed belt, over the rotating
# pulley, through hood and spoon onto the receiving belt), and the same set-up exported with
# `chute verify --export-liggghts` run by LIGGGHTS 3.8 (its dump removed, as chute writes no
# files here), each on 1 and 2 ranks. Prints wall-clock seconds, their ratio and each code's
# parallel efficiency.
#
#   bash bench/verify_vs_liggghts.sh [CASE=examples/05_head_chute_design/case.yaml]
#   QUICK=0 bash bench/verify_vs_liggghts.sh    # the full verify.end_time instead of --quick
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
case_file=$(realpath "${1:-$root/examples/05_head_chute_design/case.yaml}")
if ! command -v liggghts >/dev/null || ! [ -x /usr/bin/time ]; then
  echo "installing liggghts and time (Debian packages)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq liggghts time >/dev/null
fi
build=${BUILD_DIR:-$root/build/release}
if ! [ -x "$build/app/chute" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCHUTE_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" --target chute >/dev/null
chute=$build/app/chute
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

quick=()
[ "${QUICK:-1}" = 1 ] && quick=(--quick)
"$chute" verify "$case_file" "${quick[@]}" --export-liggghts "$work/liggghts" 2>/dev/null
sed -i '/^dump/d' "$work/liggghts/in.chute"

declare -A t_chute t_lig atoms loop_lig loop_chute
for np in 1 2; do
  launch=()
  [ "$np" -gt 1 ] && launch=(mpirun -np "$np" --allow-run-as-root)
  (cd "$work/liggghts" && /usr/bin/time -f "%e" -o "$work/lig.$np.time" \
    "${launch[@]}" liggghts -in in.chute -log none >"$work/lig.$np.out")
  t_lig[$np]=$(cat "$work/lig.$np.time")
  atoms[$np]=$(awk '/^Loop time of/ {n = $12} END {print n}' "$work/lig.$np.out")
  loop_lig[$np]=$(awk '/^Loop time of/ {t += $4} END {print t}' "$work/lig.$np.out")
  /usr/bin/time -f "%e" -o "$work/chute.$np.time" \
    "$chute" verify "$case_file" "${quick[@]}" --np "$np" --json >"$work/chute.$np.json" 2>/dev/null
  t_chute[$np]=$(cat "$work/chute.$np.time")
  loop_chute[$np]=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["performance"]["wall_time_s"])' "$work/chute.$np.json")
done
# table TITLE_LIG TITLE_CHUTE DECIMALS EFFICIENCY_LABEL LIG_1 LIG_2 CHUTE_1 CHUTE_2 [NOTE]: seconds
# at 1 and 2 ranks, their ratios and each code's efficiency.
table() {
  printf '%-6s %14s %14s %8s%s\n' ranks "$1" "$2" ratio "${9:-}"
  awk -v d="$3" -v label="$4" -v l1="$5" -v l2="$6" -v c1="$7" -v c2="$8" 'BEGIN {
    f = "%-6d %14." d "f %14." d "f %8.2f\n"
    printf f, 1, l1, c1, l1 / c1
    printf f, 2, l2, c2, l2 / c2
    printf "%s at 2 ranks: LIGGGHTS %.0f %%, chute %.0f %%\n", label, 50 * l1 / l2, 50 * c1 / c2 }'
}
table "LIGGGHTS [s]" "chute [s]" 1 efficiency "${t_lig[1]}" "${t_lig[2]}" "${t_chute[1]}" \
  "${t_chute[2]}" "   (LIGGGHTS ends with ${atoms[1]} / ${atoms[2]} atoms at 1 / 2 ranks)"
# The time-step loops alone (LIGGGHTS' "Loop time", chute's DEM wall-clock time): without the
# set-up each code runs on every rank (chute's design and meshing, LIGGGHTS' mesh reading).
table "LIGGGHTS loop" "chute DEM" 2 "loop efficiency" "${loop_lig[1]}" "${loop_lig[2]}" \
  "${loop_chute[1]}" "${loop_chute[2]}"
