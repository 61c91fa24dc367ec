#!/usr/bin/env bash
# The ParaView files read back by an independent reader (tests/tools/vtu_read.py,
# Python's standard library only): the default binary export against the
# ASCII export of the same checkpoint, and a run's time series with its .pvd
# collection, before and after a resume. Usage: vtu_files_test.sh PATH/TO/sulci
set -u
sulci=$(realpath "$1")
reader="$(dirname "$(realpath "$0")")/../tools/vtu_read.py"
# shellcheck source=check_helpers.sh
source "$(dirname "$(realpath "$0")")/check_helpers.sh"

cat > small.json <<'JSON'
{ "mesh": {"nx": 12, "ny": 12, "nz": 4}, "load": {"lambda_x": 0.6, "lambda_y": 0.6},
  "perturbation": {"amplitude": 0.1}, "run": {"steps": 120}, "output": {"every": 20} }
JSON
"$sulci" run small.json --out run --quiet

# One checkpoint, both formats; the binary file holds the same numbers.
"$sulci" export run/state.ckpt --vtu binary.vtu 2>/dev/null
"$sulci" export run/state.ckpt --vtu ascii.vtu --ascii 2>/dev/null
check "the binary export says it is zlib-compressed" \
  grep -qa 'compressor="vtkZLibDataCompressor"' binary.vtu
check "and holds appended raw data" grep -qa '<AppendedData encoding="raw">' binary.vtu
check "the ASCII export has no appended data" bash -c '! grep -q AppendedData ascii.vtu'
check "the reader finds the same grid in both (counts, indices in range, every value)" \
  python3 "$reader" compare binary.vtu ascii.vtu
check "the binary file is smaller than the ASCII one" \
  test "$(stat -c %s binary.vtu)" -lt "$(stat -c %s ascii.vtu)"
check "a mesh of 12 x 12 x 4 nodes has 5 x 12 x 12 x 3 tetrahedra" grep -qa 'NumberOfCells="2160"' binary.vtu
# Single precision: the same grid to Float32's digits, in a smaller file.
"$sulci" export run/state.ckpt --vtu single.vtu --float32 2>/dev/null
check "--float32 writes Float32 arrays" grep -qa 'type="Float32" Name="stress"' single.vtu
check "holding the same numbers to 2e-7" python3 "$reader" compare single.vtu ascii.vtu 2e-7
check "but not to the doubles' 1e-8" bash -c "! python3 '$reader' compare single.vtu ascii.vtu >/dev/null 2>&1"
check "in a smaller file than the doubles'" test "$(stat -c %s single.vtu)" -lt "$(stat -c %s binary.vtu)"
expect_error 2 "exclude each other" "$sulci" export run/state.ckpt --vtu x.vtu --ascii --float32
# A file cut short, or a block damaged, is found by the reader.
head -c 20000 binary.vtu > cut.vtu
check "the reader refuses a cut file" bash -c "! python3 '$reader' check cut.vtu 2>/dev/null"
# An ASCII export over a binary one (and back) is allowed: both are VTK files.
check "binary over ASCII is allowed" "$sulci" export run/state.ckpt --vtu ascii.vtu 2>/dev/null
expect_error 4 "is not a VTK file" "$sulci" export run/state.ckpt --vtu run/energy.csv

# A run's time series: vtu/state_k.vtu holds step 20 k, series.pvd lists them.
"$sulci" run small.json --out series --quiet --vtu-every 20
check "the run wrote states 0 to 6" test -s series/vtu/state_000006.vtu -a ! -e series/vtu/state_000007.vtu
check "series.pvd lists the seven files, each readable, at steps 0 to 120" \
  python3 "$reader" series series/series.pvd 7
check "the pvd's last entry is step 120" grep -q 'timestep="120" group="" part="0" file="vtu/state_000006.vtu"' series/series.pvd
"$sulci" export series/state.ckpt --vtu final.vtu --ascii 2>/dev/null
check "the last file holds the run's final state (the ASCII export of its checkpoint)" \
  python3 "$reader" compare series/vtu/state_000006.vtu final.vtu

# A series in single precision, resumed in single precision.
"$sulci" run small.json --out single_full --quiet --vtu-every 40 --vtu-float32
"$sulci" run small.json --out single_part --quiet --vtu-every 40 --vtu-float32 --set run.steps=50
"$sulci" resume single_part --steps 120 --quiet
check "a Float32 series records its precision" grep -q '"binary-float32"' single_part/vtu/series.json
check "and resume goes on in it" diff -r single_full/vtu single_part/vtu
check "its files hold Float32 arrays" grep -qa 'type="Float32" Name="J"' single_part/vtu/state_000003.vtu

# A run cut short and resumed ends with the same files and collection.
"$sulci" run small.json --out part --quiet --vtu-every 20 --set run.steps=50
check "the short run's collection lists steps 0, 20 and 40" python3 "$reader" series part/series.pvd 3
cp -r part part_at_50
"$sulci" resume part --steps 120 --quiet
check "resumed, the time series is the uninterrupted run's, file for file" diff -r series/vtu part/vtu
check "and so is series.pvd" cmp -s series/series.pvd part/series.pvd
check "and the checkpoint" cmp -s series/state.ckpt part/state.ckpt

# Resume checks the series as it checks the frames (on copies of the run cut at 50).
rm -rf edited && cp -r part_at_50 edited
printf 'x' >> edited/vtu/state_000002.vtu
expect_error 2 "vtu differs" "$sulci" resume edited --steps 160
rm -rf edited && cp -r part_at_50 edited && rm edited/vtu/state_000001.vtu
expect_error 2 "vtu holds 2 files" "$sulci" resume edited --steps 160
rm -rf edited && cp -r part_at_50 edited && rm edited/vtu/series.json
expect_error 2 "vtu/series.json is missing" "$sulci" resume edited --steps 160
rm -rf edited && cp -r part_at_50 edited
expect_error 2 "allowed: 20, or 0" "$sulci" resume edited --steps 160 --vtu-every 30
rm -rf edited && cp -r part_at_50 edited && "$sulci" resume edited --steps 160 --quiet --vtu-every 0
check "resume --vtu-every 0 writes no more files" test ! -e edited/vtu/state_000003.vtu
check "and its collection still lists the three" python3 "$reader" series edited/series.pvd 3

# --force removes exactly the run's files: the series and its collection, not a stranger's file.
touch series/vtu/notes.txt series/vtu/state_000002.vtu.tmp.12345 series/vtu/notes.txt.tmp.1
"$sulci" run small.json --out series --quiet --force --set run.steps=20  # no series this time
check "--force removed the old series" test ! -e series/vtu/state_000001.vtu -a ! -e series/series.pvd
check "and left a file the run did not write" test -e series/vtu/notes.txt -a -e series/vtu/notes.txt.tmp.1
check "a killed write's temporary of the series went too" test ! -e series/vtu/state_000002.vtu.tmp.12345
# Resume clears such a temporary as well.
rm -rf edited && cp -r part_at_50 edited && touch edited/vtu/state_000004.vtu.tmp.999
"$sulci" resume edited --steps 60 --quiet
check "resume removes a temporary a killed run left in vtu/" test ! -e edited/vtu/state_000004.vtu.tmp.999
expect_error 2 "allowed 0 (none) to 1e12" "$sulci" run small.json --out bad --vtu-every -3
mkdir -p elsewhere linked && touch linked/energy.csv && ln -s ../elsewhere linked/vtu
expect_error 2 "vtu\" is a symbolic link" "$sulci" run small.json --out linked --force --vtu-every 10

echo "vtu_files_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
