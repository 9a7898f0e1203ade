#!/usr/bin/env bash
# sfrc-dem's linear-static tensile solve with PETSc's GAMG on one process and on P processes
# (the V-cycle distributed, the model replicated), beside our multigrid on one process: set-up
# and solve seconds, iterations, and each process's peak resident memory (GNU time), one run after
# the other, one thread each.
#   bench/dem_mpi_scaling.sh BIN PARTICLES "P1 P2 ..." [MPIEXEC ARGS...]
set -euo pipefail
bin=$(realpath "$1") particles=$2 counts=$3
shift 3
launcher=("${@:-mpiexec}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/sfrc-pack" -o pack.h5 --set particles="$particles" --set compacity=0.58 -q
tensile=(--set scene=tensile --set solver=linear-static --set material.E_mu="10 GPa" --set material.r_mu=0.5
         --set tensile.strain=1e-4)
printf '| solver | processes | iterations | setup s | solve s | peak resident per process (MiB) | E (GPa) |\n|---|---:|---:|---:|---:|---:|---:|\n'
row() {  # label processes json peak-kB
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
label, processes, path, peak = sys.argv[1:5]
j = json.load(open(path))
r = j["solver_report"]
print(f"| {label} | {processes} | {r['iterations']} | {r['seconds_setup']:.2f} | {r['seconds_solve']:.2f} | {int(peak) / 1024:.0f} | {j['tensile']['E'] / 1e9:.6f} |")
PY
}
OMP_NUM_THREADS=1 /usr/bin/time -f "%M" -o amg.time "$bin/sfrc-dem" pack.h5 -o amg.h5 "${tensile[@]}" --set linear.solver=amg --json -q > amg.json
row amg 1 amg.json "$(tail -1 amg.time)"
OMP_NUM_THREADS=1 /usr/bin/time -f "%M" -o one.time "$bin/sfrc-dem" pack.h5 -o one.h5 "${tensile[@]}" --set linear.solver=petsc --json -q > one.json
row petsc 1 one.json "$(tail -1 one.time)"
for p in $counts; do
  # GNU time around each process, each writing a file named after its rank.
  OMP_NUM_THREADS=1 "${launcher[@]}" -n "$p" sh -c '/usr/bin/time -f %M -o "$0.$OMPI_COMM_WORLD_RANK.time" "$@"' "p$p" \
    "$bin/sfrc-dem" pack.h5 -o "p$p.h5" "${tensile[@]}" --set linear.solver=petsc --json -q > "p$p.json"
  peak=$(cat p$p.*.time 2>/dev/null | sort -n | tail -1)
  row petsc "$p" "p$p.json" "${peak:-0}"
done
