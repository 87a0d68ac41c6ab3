#!/usr/bin/env bash
# Writes docs/bad-input.md: every class of bad input tried, the command, the exit status and the
# one-line message slosh gives, from real runs (usage: tools/bad_input_table.sh [slosh binary]).
set -uo pipefail
cd "$(dirname "$0")/.."
slosh="${1:-./build/slosh}"
target="${2:-docs/bad-input.md}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
printf 'unit m\n0 0\n1 0\n0.2 1\n1 1.2\n0.5 -0.5\n0 2\n' > "$tmp/crossing.txt"
printf 'unit m\n0 0\n1 zero\n' > "$tmp/malformed.txt"
printf 'unit m\n0 0\n1 nan\n1 1\n0 1\n' > "$tmp/nan.txt"
printf 'unit m\n0 0\n1 0\n1 0\n0 1\n' > "$tmp/zero-length.txt"
printf 'unit m\n0 0\n-1 0.5\n0 1\n' > "$tmp/negative.txt"
printf 'unit m\n0.5 0\n1 0\n' > "$tmp/open.txt"
printf 'unit m\n0 0\n1 0\n1 1\n0.5 1\n0.5 2\n0 2\n' > "$tmp/ledge.txt"
: > "$tmp/empty.toml"
printf 'name = "x"\nlength_unit = "m"\n[[segment]\n' > "$tmp/malformed.toml"
printf 'name = "x"\nlength_unit = "cubit"\n' > "$tmp/unit.toml"
printf 'name = "x"\nlength_unit = "m"\n[[segment]]\ntype = "line"\nfrom = [0, 0]\nto = [1, 0]\n[[segment]]\ntype = "line"\nfrom = [1, 0.5]\nto = [1, 1]\n' > "$tmp/gap.toml"
printf 'name = "x"\nlength_unit = "m"\n[[segment]]\ntype = "spline"\nfrom = [0, 0]\nto = [1, 0]\n' > "$tmp/type.toml"
printf 'a,b\n1,2,3\n' > "$tmp/ragged.csv"
base='name = "x"\nlength_unit = "m"\n[[segment]]\ntype = "line"\nfrom = [0, 0]\nto = [1, 0]\n[[segment]]\ntype = "line"\nto = [1, 2]\n'
printf "$base"'[[baffle]]\nheight = 0.5\nwidth = 0.1\ninner_radius = 0.9\n' > "$tmp/baffle-both.toml"
printf "$base"'[[baffle]]\nheight = 0.5\ninner_radius = 1.5\nlabel = "ring 1"\n' > "$tmp/baffle-outside.toml"
printf "$base"'[liquid]\nkinematic_viscosity = "1e-6"\n' > "$tmp/viscosity.toml"
# issue 12, part B: crashes and hangs, silent wrong output, messages
square() { printf 'name = "x"\nlength_unit = "m"\n[[segment]]\ntype = "line"\nfrom = [0, 0]\nto = [%s, 0]\n[[segment]]\ntype = "line"\nto = [%s, %s]\n[[segment]]\ntype = "line"\nto = [0, %s]\n' "$1" "$1" "$1" "$1"; }
square 1e140 > "$tmp/side-1e140.toml"
square 1e-150 > "$tmp/side-1e-150.toml"
square 1e308 > "$tmp/side-1e308.toml"
{ printf 'name = "x"\nlength_unit = "m"\n['; for ((k = 1; k < 50000; ++k)); do printf 'a.'; done; printf 'a]\n'; } > "$tmp/deep.toml"
awk 'BEGIN { print "unit m"; print "0 0"; for (k = 0; k <= 100000; ++k) printf "%.9f %.9f\n", 1 + 0.01 * sin(40 * k / 100000), k / 100000; print "0.5 -0.5"; print "0 1" }' > "$tmp/long-crossing.txt"
sed 's/^length_unit = "m"/length_unit = "m"\naxial_acceleraton = "3 g0"/' cases/cylinder-flat.toml > "$tmp/misspelt.toml"
sed 's/^density = /densty = /' cases/cylinder-flat.toml > "$tmp/densty.toml"
printf 'name = "x"\nlength_unit = "m"\nliquid = "water"\n[[segment]]\ntype = "line"\nfrom = [0, 0]\nto = [1, 0]\n[[segment]]\ntype = "line"\nto = [1, 1]\n' > "$tmp/liquid-string.toml"
sed 's/^length_unit = "m"/length_unit = "m"\ntable = "nonexistent.csv"/' cases/cylinder-flat.toml > "$tmp/no-table.toml"
printf 'name = "x"\nlength_unit = "m"\n[[segment]]\ntype = "table"\nz = [0, 1, 2]\nr = [1, 1]\n' > "$tmp/unequal.toml"
cases=(
  "fill above the tank|modes --case cases/cylinder-flat.toml --fill '5 m'"
  "fill below the tank|modes --case cases/cylinder-flat.toml --fill '-1 m'"
  "fill on a horizontal wall (full tank)|modes --case cases/cylinder-flat.toml --fill '4 m'"
  "nearly empty tank|modes --case cases/sphere.toml --fill '-0.9999999 m'"
  "unknown unit|modes --case cases/cylinder-flat.toml --fill '1 furlong'"
  "missing unit|modes --case cases/cylinder-flat.toml --fill '1'"
  "NaN fill|modes --case cases/cylinder-flat.toml --fill 'nan m'"
  "fill by volume more than the tank holds|modes --case cases/sphere.toml --fill '120 %'"
  "fill range of mixed quantities|sweep --case cases/sphere.toml --range '10 %:1 m^3:10 %'"
  "unknown unit system|modes --case cases/cylinder-flat.toml --fill '1 m' --units imperial"
  "unknown VTK encoding|modes --case cases/cylinder-flat.toml --fill '1 m' --vtu x.vtu --vtk-format base85"
  "unknown acceleration unit|modes --case cases/cylinder-flat.toml --fill '1 m' --accel '3 parsec'"
  "crossing contour|modes --contour $tmp/crossing.txt --fill '0.5 m'"
  "malformed contour file|modes --contour $tmp/malformed.txt --fill '0.5 m'"
  "NaN in a contour file|modes --contour $tmp/nan.txt --fill '0.5 m'"
  "zero-length segment|modes --contour $tmp/zero-length.txt --fill '0.5 m'"
  "negative radius|modes --contour $tmp/negative.txt --fill '0.5 m'"
  "open contour that encloses nothing|modes --contour $tmp/open.txt --fill '0.5 m'"
  "fill exactly on a horizontal ledge|modes --contour $tmp/ledge.txt --fill '1 m'"
  "empty case file|modes --case $tmp/empty.toml --fill '1 m'"
  "malformed TOML|modes --case $tmp/malformed.toml --fill '1 m'"
  "unknown length unit in a case|modes --case $tmp/unit.toml --fill '1 m'"
  "gap between segments|modes --case $tmp/gap.toml --fill '0.5 m'"
  "unknown segment type|modes --case $tmp/type.toml --fill '0.5 m'"
  "missing file|modes --case does/not/exist.toml --fill '1 m'"
  "too many modes for the mesh|modes --case cases/cylinder-flat.toml --fill '1 m' --preset coarse --modes 500"
  "unknown preset|modes --case cases/cylinder-flat.toml --fill '1 m' --preset bogus"
  "empty sweep range|sweep --case cases/cylinder-flat.toml --range '2 m:1 m:0.1 m'"
  "sweep fill outside the tank|sweep --case cases/cylinder-flat.toml --fills '0.5 m,9 m'"
  "unknown sweep column|sweep --case cases/cylinder-flat.toml --fills '1 m' --columns lambda,frobnication"
  "table rows without a table|sweep --case cases/cylinder-flat.toml --table-rows"
  "ragged CSV table|check-table --table $tmp/ragged.csv"
  "baffle with both width and inner radius|modes --case $tmp/baffle-both.toml --fill '1 m'"
  "baffle beyond the wall|modes --case $tmp/baffle-outside.toml --fill '1 m'"
  "viscosity without unit|modes --case $tmp/viscosity.toml --fill '1 m'"
  "square tank of side 1e140 m (CGAL overflow)|modes --case $tmp/side-1e140.toml --fill '5e139 m'"
  "square tank of side 1e-150 m (endless refinement)|modes --case $tmp/side-1e-150.toml --fill '5e-151 m'"
  "tank of side 1e308 m|modes --case $tmp/side-1e308.toml --fill '0.5 m'"
  "50,000-level dotted table header|modes --case $tmp/deep.toml --fill '1 m'"
  "self-crossing contour of 100,000 points|modes --contour $tmp/long-crossing.txt --fill '0.5 m'"
  "fill 1e-6 m above a flat bottom|modes --case cases/cylinder-flat.toml --fill '1e-6 m'"
  "contour from a device|modes --contour /dev/zero --fill '1 m'"
  "directory as a table|check-table --table tables"
  "misspelt case key|modes --case $tmp/misspelt.toml --fill '1 m'"
  "misspelt liquid key|modes --case $tmp/densty.toml --fill '1 m'"
  "liquid given as a string|modes --case $tmp/liquid-string.toml --fill '0.5 m'"
  "missing referenced table (modes)|modes --case $tmp/no-table.toml --fill '1 m'"
  "missing referenced table (sweep)|sweep --case $tmp/no-table.toml --fills '1 m'"
  "unequal z and r arrays|modes --case $tmp/unequal.toml --fill '0.5 m'"
  "azimuthal order the mesh cannot resolve|modes --case cases/cylinder-flat.toml --fill '1 m' --orders 1000"
  "denormal fill|modes --case cases/cylinder-flat.toml --fill '1e-320 m'"
  "number out of range|modes --case cases/cylinder-flat.toml --fill '1e400 m'"
)
# Outputs, exit codes and limits (issue 12): commands run whole, as written. (A worker thread
# that cannot be created and memory running out exit with 6; they need an address-space limit,
# which the sanitizer build cannot run under, so tests/verify/commands/test_hostile_outputs.cpp
# and test_out_of_memory.cpp show them.)
slosh() { "$slosh" "$@"; }
mkdir -p "$tmp/DIR" "$tmp/a_folder"
echo "years of work" > "$tmp/DIR/notes.txt"
echo "keep" > "$tmp/existing_file"
cp cases/cylinder-flat.toml "$tmp/in.toml"
cp tables/lwt-lo2-slosh.csv "$tmp/t.csv"
whole=(
  "report into a folder slosh did not write|slosh report --case cases/cone-45.toml -o $tmp/DIR"
  "report into DIR/|slosh report --case cases/cone-45.toml -o $tmp/DIR/"
  "report into the current folder|slosh report --case cases/cone-45.toml -o ."
  "report onto an existing file|slosh report --case cases/cone-45.toml -o $tmp/existing_file"
  "output is the case file|slosh modes --case $tmp/in.toml -o $tmp/in.toml"
  "sweep output is the case file|slosh sweep --case $tmp/in.toml -o $tmp/in.toml"
  "export-vtk output is the case file|slosh export-vtk --case $tmp/in.toml --fill '1 m' -o $tmp/in.toml"
  "mesh output is the case file|slosh modes --case $tmp/in.toml --fill '1 m' --vtu $tmp/in.toml"
  "two outputs in one file|slosh modes --case $tmp/in.toml --fill '1 m' --vtu $tmp/m.vtu --msh $tmp/m.vtu"
  "table findings over the table|slosh check-table --table $tmp/t.csv -o $tmp/t.csv"
  "output folder missing|slosh modes --case $tmp/in.toml --fill '1 m' -o $tmp/missing/out.txt"
  "output is a folder (found after the solve; no output written)|slosh modes --case $tmp/in.toml --fill '1 m' --preset coarse --msh $tmp/m.msh -o $tmp/a_folder"
  "standard output full (modes)|slosh modes --case cases/cylinder-flat.toml --fill '1 m' --preset coarse >/dev/full"
  "standard output full (sweep)|slosh sweep --case cases/cylinder-flat.toml --fills '1 m' --preset coarse -q >/dev/full"
  "standard output full (check-table)|slosh check-table --table tables/lwt-lo2-slosh.csv >/dev/full"
  "no modes|slosh export-vtk --case cases/sphere.toml --fill '0.2 m' --modes 0 -o $tmp/x.vtu"
  "negative azimuthal order|slosh export-vtk --case cases/sphere.toml --fill '0.2 m' --orders -1 -o $tmp/x.vtu"
  "element order out of range (bench)|slosh bench --element-orders 9"
  "unknown report preset|slosh report --case cases/sphere.toml --preset bogus -o $tmp/r"
  "element order 0|slosh modes --case cases/cylinder-flat.toml --fill '1 m' --element-order 0"
  "mesh size 0|slosh modes --case cases/cylinder-flat.toml --fill '1 m' --mesh-size 0"
  "no threads|slosh sweep --case cases/cylinder-flat.toml -j 0"
  "negative threads|slosh sweep --case cases/cylinder-flat.toml -j -1"
  "more threads than the cap|slosh sweep --case cases/cylinder-flat.toml -j 1000"
  "unknown option|slosh modes --case cases/cylinder-flat.toml --fill '1 m' --frobnicate"
)
{
  echo "# Bad input and the messages it gets"
  echo
  echo "Generated by \`tools/bad_input_table.sh\` from real runs of \`slosh\` (do not edit by hand)."
  echo "Every bad input gets one line on stderr and a non-zero exit status (2: input, 3: mesh,"
  echo "4: numerical failure, 5: output cannot be written, 6: system resources; 1 is an internal"
  echo "error, a bug); with \`-o FILE\`, no file is written, and nothing that existed is changed."
  echo "Memory running out (also inside the sparse Cholesky factorization) and a worker thread that"
  echo "cannot be created exit with 6 and a one-line message naming the resource; they need a memory"
  echo "limit to be shown, so they are not in the table below."
  echo
  echo "| class | command | exit | message |"
  echo "| --- | --- | --- | --- |"
  for c in "${cases[@]}"; do
    name="${c%%|*}"; args="${c#*|}"
    msg=$(eval "$slosh $args -o $tmp/out" 2>&1 >/dev/null); st=$?
    shown=$(echo "$args" | sed "s#$tmp/#tmp/#g")
    msg=$(echo "$msg" | sed "s#$tmp/#tmp/#g; s#|#\\\\|#g")
    echo "| $name | \`slosh $shown\` | $st | $msg |"
  done
  # Whole commands (their own -o, redirections, limits), with "slosh" standing for the binary.
  for c in "${whole[@]}"; do
    name="${c%%|*}"; cmd="${c#*|}"
    msg=$(eval "$cmd" 2>&1 >/dev/null); st=$?
    shown=$(echo "$cmd" | sed "s#$tmp/#tmp/#g")
    msg=$(echo "$msg" | sed "s#$tmp/#tmp/#g; s#|#\\\\|#g")
    echo "| $name | \`$shown\` | $st | $msg |"
  done
} > "$target"
echo "wrote $target"
