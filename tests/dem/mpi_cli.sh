#!/usr/bin/env bash
# sfrc-dem under mpiexec, end to end: a linear-static tensile test with PETSc on two processes
# gives the moduli of one process with the factor; process 0 writes the output and the other's
# replicated run leaves nothing behind; a stopped quasi-static run resumes on two processes on the
# path of one that was not stopped; what is not distributed is refused on every process.
# Usage: mpi_cli.sh BIN_DIR MPIEXEC [MPIEXEC_FLAGS...]
set -euo pipefail
bin=$1
shift
mpiexec=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAILED: $*" >&2; exit 1; }

"$bin/sfrc-pack" -o pack.h5 --set particles=400 --set compacity=0.55 -q
tensile=(--set scene=tensile --set solver=linear-static --set material.E_mu="10 GPa" --set material.r_mu=0.5
         --set tensile.strain=1e-4 --set linear.tolerance=1e-12 --set linear.balance_tolerance=1e-10)
"$bin/sfrc-dem" pack.h5 -o one.h5 "${tensile[@]}" --set linear.solver=direct --json -q > one.json
before=$(ls /tmp | grep -c '^sfrc-dem-rank' || true)
"${mpiexec[@]}" -n 2 "$bin/sfrc-dem" pack.h5 -o two.h5 "${tensile[@]}" --set linear.solver=petsc --json -q > two.json
[ -f two.h5 ] || fail "two processes wrote no two.h5"
after=$(ls /tmp | grep -c '^sfrc-dem-rank' || true)
[ "$after" -le "$before" ] || fail "a process left its private output folder in /tmp"
/usr/bin/python3 - <<'PY' || fail "one and two processes disagree"
import json
a = json.load(open("one.json"))["tensile"]
b = json.load(open("two.json"))["tensile"]
for k in ("E", "nu"):
    d = abs(a[k] - b[k]) / abs(a[k])
    print(f"{k}: one process {a[k]:.9g}, two {b[k]:.9g}, relative difference {d:.1e}")
    assert d < 1e-6, (k, d)
PY

# --resume on two processes: a quasi-static DCB stopped after 3 increments (as on Ctrl-C; a
# checkpoint every 2) and resumed gives the bits of the run that was not stopped. The processes
# other than 0 resume from a copy of process 0's work folder; the kept preconditioner (`matrix:
# preconditioned`) is built again from the model state the checkpoint holds for it.
"$bin/sfrc-pack" -o dcb.h5 --set particles=600 --set compacity=0.55 --set 'box_size=[12 mm, 2 mm, 2 mm]' \
  --set periodic=false --set seed=5 -q
cat > dcb.yaml <<'YAML'
scene: delamination
solver: quasi-static
physics: [beams, interface_links]
material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 300 J/m^2, G_IIc: 300 J/m^2,
                  precrack: {length: 4 mm}, contact: false}
delamination: {test: DCB, displacement: 0.25 mm, E: 20 GPa}
linear: {solver: petsc}
quasi_static: {control: dissipation, increments: 10, max_iterations: 60, matrix: preconditioned}
output: {frames: 2, series: 200, checkpoint_steps: 2}
YAML
"${mpiexec[@]}" -n 2 "$bin/sfrc-dem" dcb.yaml dcb.h5 -o whole.h5 -q
set +e
"${mpiexec[@]}" -n 2 -x SFRC_DEM_INTERRUPT_AFTER_STEPS=3 "$bin/sfrc-dem" dcb.yaml dcb.h5 -o resumed.h5 -q 2> stop.txt
status=$?
set -e
[ "$status" -ne 0 ] || fail "the interrupted run did not stop"
[ ! -e resumed.h5 ] || fail "the interrupted run wrote its output"
[ -f .resumed.h5.work/checkpoint.h5 ] || fail "the interrupted run left no checkpoint: $(cat stop.txt)"
"${mpiexec[@]}" -n 2 "$bin/sfrc-dem" dcb.yaml dcb.h5 -o resumed.h5 --resume 2> resume.txt
grep -q "resumed from .* at increment [23]" resume.txt || fail "no resume: $(cat resume.txt)"
[ ! -e .resumed.h5.work ] || fail "the resumed run left its work folder"
/usr/bin/python3 - <<'PY' || fail "the resumed run and the uninterrupted one differ"
import h5py, numpy as np
a, b = h5py.File("whole.h5", "r")["series"], h5py.File("resumed.h5", "r")["series"]
print(f"resume on two processes: {len(a['displacement'])} and {len(b['displacement'])} records")
for name in ("displacement", "force", "opening", "crack_length", "energy_dissipated"):
    x, y = a[name][()], b[name][()]
    gap = np.max(np.abs(x - y)) / max(np.max(np.abs(x)), 1e-300) if len(x) == len(y) else float("inf")
    print(f"resume on two processes: {name} differs by {gap:.1e} of its largest value")
    assert np.array_equal(x, y), (name, gap)
PY

# The explicit solver is not distributed: refused by every process, nothing written.
set +e
"${mpiexec[@]}" -n 2 "$bin/sfrc-dem" pack.h5 -o explicit.h5 --set scene=tensile --set solver=explicit \
  --set material.E_mu="10 GPa" --set material.r_mu=0.5 --set material.density="1000 kg/m^3" 2> error.txt
status=$?
set -e
[ "$status" -ne 0 ] || fail "an explicit run on two processes was not refused"
for rank in "rank 0 of 2" "rank 1 of 2"; do
  grep -q "($rank): error: .*distributes only PETSc\|($rank): ended: another process" error.txt ||
    fail "nothing from $rank: $(cat error.txt)"
done
grep -q "error: .*distributes only PETSc" error.txt || fail "no process named the error: $(cat error.txt)"
[ ! -e explicit.h5 ] || fail "the refused run wrote its output"
echo "mpi_cli: ok"
