#!/usr/bin/env bash
# Quasi-static path following on the DCB (dcb-resolution.yaml's specimens): seconds per Newton
# iteration against the number of particles, for each Newton matrix (quasi_static.matrix) and
# linear solver, from the first CAP seconds of each run (-v log: the increments' iterations and
# times). One run after the other, one thread each.
#   bench/qs_newton_scaling.sh BIN CALIBRATION CAP "N1:PACK1:STRENGTH1 N2:PACK2:STRENGTH2 ..." "updated:direct preconditioned:direct ..."
set -euo pipefail
bin=$1 calibration=$2 cap=$3 sizes=$4 variants=$5
work=$(mktemp -d)
printf '| particles | matrix | linear | Newton iterations | increments | s per Newton iteration |\n|---:|---|---|---:|---:|---:|\n'
for size in $sizes; do
  IFS=: read -r n pack strength <<<"$size"
  for variant in $variants; do
    IFS=: read -r matrix linear <<<"$variant"
    cat >"$work/scene.yaml" <<YAML
scene: delamination
solver: quasi-static
physics: [beams, interface_links]
material: {E: 135 GPa, nu: 0.24, density: 1600 kg/m^3}
interface_links: {axis: z, normal_strength: $strength, shear_strength: $strength, G_Ic: 0.56 N/mm, G_IIc: 0.56 N/mm,
                  precrack: {axis: x, length: 13.5 mm}, contact: false}
delamination: {test: DCB, displacement: 2 mm, E: 135 GPa, nu: 0.24}
linear: {solver: $linear}
quasi_static: {control: dissipation, increments: 5, tolerance: 1e-5, max_iterations: 60, matrix: $matrix}
output: {frames: 0, series: 300}
YAML
    rm -rf "$work/run.h5" "$work/.run.h5.work"
    OMP_NUM_THREADS=1 timeout -s TERM "$cap" "$bin/sfrc-dem" "$work/scene.yaml" "$pack" "$calibration" -o "$work/run.h5" -v \
      >/dev/null 2>"$work/log.txt" || true
    # From the first Newton matrix to the last completed increment.
    /usr/bin/python3 - "$work/log.txt" "$n" "$matrix" "$linear" <<'PY'
import re, sys, datetime
log, n, matrix, linear = sys.argv[1:]
def t(line): return datetime.datetime.strptime(line[1:13], "%H:%M:%S.%f")
start = end = None; its = incs = 0
for line in open(log):
    if start is None and "lambda = 0" in line and "control" in line: start = t(line)
    m = re.search(r"increment \d+ \(.*?\): .*?, (\d+) Newton iterations", line)
    if m and start is not None: its += int(m.group(1)); incs += 1; end = t(line)
sec = (end - start).total_seconds() if end else float("nan")
print(f"| {n} | {matrix} | {linear} | {its} | {incs} | {sec / its if its else float('nan'):.3f} |")
PY
  done
done
rm -rf "$work"
