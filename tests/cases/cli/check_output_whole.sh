#!/usr/bin/env bash
# Outputs whole or not at all (issue 17 item 9): every file is written to NAME.part and renamed
# into place when complete. Under a file-size limit the write fails; the command must exit 2 with
# one error line naming the file it could not write and the files it did write, and leave neither
# a truncated file under the final name nor a .part file.
#   check_output_whole.sh CHUTE MATERIAL_CASE MESH_CASE SCRATCH_DIR
set -uo pipefail
chute=$1 material_case=$2 mesh_case=$3 scratch=$4
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
# A file growing past `ulimit -f` gets SIGXFSZ, which kills the process unless ignored; ignored
# here (and so in the child, which inherits it), the write fails with EFBIG as on a full disk.
trap '' XFSZ
# run LIMIT_KB ARGS...: runs chute under a file-size limit of LIMIT_KB KiB; sets rc, err
run_limited() {
  local limit=$1
  shift
  # Progress lines (mesh: part by part) are not messages; the error must be the one line left.
  err=$( (ulimit -f "$limit" && "$chute" "$@" >/dev/null) 2>&1)
  rc=$?
  err=$(printf '%s\n' "$err" | grep -v -E '^(mesh|dem|verify): ' || true)
}
no_part_files() { # dir, what
  local left
  left=$(find "$1" -name '*.part')
  [[ -z $left ]] || fail "$2: .part file(s) left: $left"
}
one_error_line() { # what
  [[ $(printf '%s\n' "$err" | grep -c .) -eq 1 ]] || fail "$1: expected one error line, got: $err"
  [[ $err == error:* ]] || fail "$1: the message does not start with 'error:': $err"
}

# 1. material: material.json (56 kB for example 01) cannot be written under a 4 KiB limit.
out=$scratch/material_limited
run_limited 4 material "$material_case" -o "$out"
[[ $rc -eq 2 ]] || fail "material under ulimit -f 4: exit code $rc, expected 2 ($err)"
one_error_line "material under ulimit -f 4"
[[ $err == *"cannot write '$out/material.json'"* ]] ||
  fail "material under ulimit -f 4: the message does not name $out/material.json: $err"
[[ $err == *"no file was written"* ]] ||
  fail "material under ulimit -f 4: the message does not say that no file was written: $err"
[[ ! -e $out/material.json ]] || fail "material under ulimit -f 4: a (truncated) material.json left"
no_part_files "$out" "material under ulimit -f 4"

# 2. mesh: mesh.json and mesh.txt (under 12 KiB) are written, the first STL (29 kB) is not.
out=$scratch/mesh_limited
run_limited 12 mesh "$mesh_case" -o "$out"
[[ $rc -eq 2 ]] || fail "mesh under ulimit -f 12: exit code $rc, expected 2 ($err)"
one_error_line "mesh under ulimit -f 12"
[[ $err == *"cannot write '$out/stl/"*".stl'"* ]] ||
  fail "mesh under ulimit -f 12: the message does not name an STL under $out/stl: $err"
[[ $err == *"wrote 2 file(s): $out/mesh.json, $out/mesh.txt"* ]] ||
  fail "mesh under ulimit -f 12: the message does not list mesh.json and mesh.txt: $err"
[[ -z $(find "$out" -name '*.stl') ]] || fail "mesh under ulimit -f 12: an STL file left"
no_part_files "$out" "mesh under ulimit -f 12"
if command -v python3 >/dev/null &&
  ! python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$out/mesh.json"; then
  fail "mesh under ulimit -f 12: mesh.json is not whole JSON"
fi

# 3. material under 64 KiB: every file but the HTML report (85 kB, written last) is written; the
# report is absent, not truncated.
out=$scratch/material_no_page
run_limited 64 material "$material_case" -o "$out"
[[ $rc -eq 2 ]] || fail "material under ulimit -f 64: exit code $rc, expected 2 ($err)"
one_error_line "material under ulimit -f 64"
[[ $err == *"cannot write '$out/material.html'"* ]] ||
  fail "material under ulimit -f 64: the message does not name $out/material.html: $err"
[[ ! -e $out/material.html ]] || fail "material under ulimit -f 64: a (truncated) material.html left"
[[ -s $out/material.json ]] || fail "material under ulimit -f 64: material.json not written"
no_part_files "$out" "material under ulimit -f 64"

# 4. Without a limit both succeed and leave no .part file.
out=$scratch/material_ok
run_limited unlimited material "$material_case" -o "$out"
[[ $rc -eq 0 ]] || fail "material: exit code $rc, expected 0 ($err)"
[[ -s $out/material.json && -s $out/material.html ]] || fail "material: no material.json or .html"
no_part_files "$out" "material"
out=$scratch/mesh_ok
run_limited unlimited mesh "$mesh_case" -o "$out"
[[ $rc -eq 0 ]] || fail "mesh: exit code $rc, expected 0 ($err)"
[[ -s $out/stl/assembly.stl && -s $out/off/assembly.off && -s $out/vtp/assembly.vtp ]] ||
  fail "mesh: an assembly file is missing"
no_part_files "$out" "mesh"

if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "ok: outputs whole or absent under a file-size limit, no .part file left"
