#!/usr/bin/env bash
# sfrc-fft under mpiexec, end to end: the effective tensor and the gathered local fields of two
# processes are those of one; a configuration error stops every process with its message,
# writes nothing and leaves an existing output as it was.
# Usage: mpi_cli.sh BIN_DIR MPIEXEC [MPIEXEC_FLAGS...]
set -euo pipefail
bin=$1
shift
mpiexec=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAILED: $*" >&2; exit 1; }

"$bin/sfrc-fibres" -o rev.h5 -q
"$bin/sfrc-voxelise" rev.h5 -o grid.h5 --set voxels=13 --set composite=true -q
settings=(--set matrix=pa6 --set fibre=e-glass --set tolerance=1e-10 --set fields=true)
"$bin/sfrc-fft" grid.h5 -o one.h5 "${settings[@]}" --json -q > one.json
"${mpiexec[@]}" -n 2 "$bin/sfrc-fft" grid.h5 -o two.h5 "${settings[@]}" --json -q > two.json
[ -f two.h5 ] && [ -f two.xdmf ] || fail "two processes wrote no two.h5 / two.xdmf"
/usr/bin/python3 - <<'PY' || fail "one and two processes disagree"
import json, h5py, numpy as np
a = json.load(open("one.json"))["models"]["fft"]
b = json.load(open("two.json"))["models"]["fft"]
C1, C2 = np.array(a["C"]), np.array(b["C"])
d = np.abs(C1 - C2).max() / np.abs(C1).max()
print(f"effective tensor: relative difference {d:.2e}")
assert d < 1e-10, d
with h5py.File("one.h5") as f, h5py.File("two.h5") as g:
    for name in ("strain", "stress"):
        x, y = f["fields/" + name][...], g["fields/" + name][...]
        assert x.shape == y.shape, (x.shape, y.shape)
        e = np.abs(x - y).max() / np.abs(x).max()
        print(f"{name}: relative difference {e:.2e}")
        assert e < 1e-6, e
PY

# A configuration error on every process: each says so, the job fails, nothing is written.
echo "an earlier result" > kept.h5
set +e
"${mpiexec[@]}" -n 2 "$bin/sfrc-fft" grid.h5 -o kept.h5 --set matrix=pa6 2> error.txt
status=$?
set -e
[ "$status" -ne 0 ] || fail "a missing material did not fail the job"
for rank in "rank 0 of 2" "rank 1 of 2"; do
  grep -q "($rank): error: .*fibre.*missing material" error.txt || fail "no error from $rank: $(cat error.txt)"
done
[ "$(cat kept.h5)" = "an earlier result" ] || fail "the existing output was changed"
ls ./*.tmp.* 2>/dev/null && fail "a temporary file was left behind"
echo "mpi_cli: ok"
