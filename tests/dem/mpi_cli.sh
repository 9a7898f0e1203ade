#!/usr/bin/env bash
# sfrc-dem under mpiexec, end to end: a linear-static tensile test with PETSc on two processes
# gives the moduli of one process with the factor; process 0 writes the output and the other's
# replicated run leaves nothing behind; what is not distributed is refused on every process.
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
