#!/usr/bin/env bash
# sfrc-fft on one process and distributed over P processes (FFTW-MPI slabs), one thread each,
# one after the other on the same grid: seconds per iteration, speed-up, and the memory of
# process 0 (the fields' bytes it holds, and its peak resident memory).
#   bench/fft_mpi_scaling.sh BIN VOXELS "P1 P2 ..." [MPIEXEC ARGS...]
# Example: bench/fft_mpi_scaling.sh build/release/bin 128 "2" mpiexec --oversubscribe
set -euo pipefail
bin=$(realpath "$1") voxels=$2 counts=$3
shift 3
launcher=("${@:-mpiexec}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin/sfrc-fibres" -o rev.h5 -q
"$bin/sfrc-voxelise" rev.h5 -o grid.h5 --set voxels="$voxels" -q
settings=(--set matrix=pa6 --set fibre=e-glass --set load=normal --set tolerance=1e-4 --json -q)
extra=()  # more --set options of the next measure
measure() {  # processes, then the command
  local processes=$1
  shift
  "$@" grid.h5 -o "out$processes.h5" "${settings[@]}" "${extra[@]}" > "out$processes.json"
  /usr/bin/python3 - "$processes" <<'PY'
import json, sys
m = json.load(open(f"out{sys.argv[1]}.json"))["models"]["fft"]
print(sys.argv[1], m["seconds"], m["iterations"], m["memory_bytes"], m["peak_memory_bytes"] if "peak_memory_bytes" in m else 0)
PY
}
printf '| processes | s per iteration | speed-up | fields etc. per process (MiB) | peak resident, process 0 (MiB) |\n|---:|---:|---:|---:|---:|\n'
read -r _ base_s base_it base_mem base_peak < <(OMP_NUM_THREADS=1 measure 1 "$bin/sfrc-fft")
base=$(echo "$base_s / $base_it" | bc -l)
printf '| 1 | %.4f | 1.00 | %.0f | %.0f |\n' "$base" "$(echo "$base_mem/1048576" | bc -l)" "$(echo "$base_peak/1048576" | bc -l)"
# The serial path with the 3-d transforms the distributed one uses, and with threads instead.
extra=(--set passes=separate)
read -r _ s it mem peak < <(OMP_NUM_THREADS=1 measure 1 "$bin/sfrc-fft")
per=$(echo "$s / $it" | bc -l)
printf '| 1, separate passes | %.4f | %.2f | %.0f | %.0f |\n' "$per" "$(echo "$base / $per" | bc -l)" \
  "$(echo "$mem/1048576" | bc -l)" "$(echo "$peak/1048576" | bc -l)"
extra=(--set threads=2)
read -r _ s it mem peak < <(measure 1 "$bin/sfrc-fft")
extra=()
per=$(echo "$s / $it" | bc -l)
printf '| 1, 2 threads | %.4f | %.2f | %.0f | %.0f |\n' "$per" "$(echo "$base / $per" | bc -l)" \
  "$(echo "$mem/1048576" | bc -l)" "$(echo "$peak/1048576" | bc -l)"
for p in $counts; do
  read -r _ s it mem peak < <(OMP_NUM_THREADS=1 measure "$p" "${launcher[@]}" -n "$p" "$bin/sfrc-fft")
  per=$(echo "$s / $it" | bc -l)
  printf '| %d | %.4f | %.2f | %.0f | %.0f |\n' "$p" "$per" "$(echo "$base / $per" | bc -l)" \
    "$(echo "$mem/1048576" | bc -l)" "$(echo "$peak/1048576" | bc -l)"
done
