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
# Each process says why it stopped: its own error or, ended by the launcher first, that another
# process failed; at least one names the error.
for rank in "rank 0 of 2" "rank 1 of 2"; do
  grep -q "($rank): error: .*fibre.*missing material\|($rank): ended: another process" error.txt ||
    fail "nothing from $rank: $(cat error.txt)"
done
grep -q "error: .*fibre.*missing material" error.txt || fail "no process named the error: $(cat error.txt)"
[ "$(cat kept.h5)" = "an earlier result" ] || fail "the existing output was changed"
ls ./*.tmp.* 2>/dev/null && fail "a temporary file was left behind"
# One process failing alone (its memory budget, set for it only, refuses the run) while the other
# waits in the transforms: the job ends, the failing process names its error, the other says
# it was ended, and nothing is written.
set +e
timeout 120 "${mpiexec[@]}" -n 1 "$bin/sfrc-fft" grid.h5 -o lone.h5 "${settings[@]}" \
  : -n 1 env SFRC_MEMORY_BYTES=1000 "$bin/sfrc-fft" grid.h5 -o lone.h5 "${settings[@]}" > /dev/null 2> lone.txt
status=$?
set -e
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "a process failing alone did not end the job (status $status)"
grep -q "(rank 1 of 2): error: .*memory" lone.txt || fail "no error from the failing process: $(cat lone.txt)"
grep -q "(rank 0 of 2): ended: another process of the job failed" lone.txt || fail "the other process said nothing: $(cat lone.txt)"
[ ! -e lone.h5 ] || fail "the failed job wrote its output"
ls ./*.tmp.* 2>/dev/null && fail "a temporary file was left behind"

# A pipeline step with ranks: 2 runs under the launcher, and gives the one-process result.
cat > pipeline.yaml <<YAML
name: mpi
steps:
  fibres: {tool: sfrc-fibres}
  grid: {tool: sfrc-voxelise, inputs: [fibres], with: {voxels: 13, composite: true}}
  one: {tool: sfrc-fft, inputs: [grid], with: {matrix: pa6, fibre: e-glass, tolerance: 1e-10}}
  two: {tool: sfrc-fft, inputs: [grid], ranks: 2, launcher: "${mpiexec[*]}",
        with: {matrix: pa6, fibre: e-glass, tolerance: 1e-10}}
YAML
"$bin/sfrc-run" pipeline.yaml --dry-run --workdir runs > plan.txt
grep -q "sfrc-fft x2 .* per process" plan.txt || fail "the plan does not show the step's processes: $(cat plan.txt)"
"$bin/sfrc-run" pipeline.yaml --workdir runs -q
# Both steps have the same configuration; their folders differ by the key, which has the ranks.
two_log=$(grep -l "over 2 processes" runs/fft/*/log.txt | head -1)
one_log=$(grep -L "over 2 processes" runs/fft/*/log.txt | head -1)
one=${one_log%log.txt}fft.h5
two=${two_log%log.txt}fft.h5
[ -n "$one_log" ] && [ -n "$two_log" ] && [ -f "$one" ] && [ -f "$two" ] || fail "the pipeline's outputs are missing: $(find runs)"
ONE=$one TWO=$two /usr/bin/python3 - <<'PY' || fail "the pipeline's one- and two-process steps disagree"
import os, h5py, numpy as np
with h5py.File(os.environ["ONE"]) as f, h5py.File(os.environ["TWO"]) as g:
    a, b = f["effective/fft/C"][...], g["effective/fft/C"][...]
d = np.abs(a - b).max() / np.abs(a).max()
print(f"pipeline: relative difference {d:.2e}")
assert d < 1e-10, d
PY
echo "mpi_cli: ok"
