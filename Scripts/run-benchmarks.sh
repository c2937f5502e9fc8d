#!/usr/bin/env bash
# Set up (Scripts/setup.sh) and run every benchmark: the work-precision report
# (docs/work-precision.md and its plots), the filter and mapper benchmarks
# (printed; their tables are in docs/benchmarks.md and docs/rendering.md),
# the parallel benchmark (printed, and the plot of docs/parallel.md).
# About 30 minutes on 2 cores; needs no GPU (Mesa llvmpipe under Xvfb).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FLOWVOLUMES_BUILD_DIR:-$root/build}
"$root/Scripts/setup.sh"
export PYTHONPATH="$build/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
xvfb="xvfb-run -a -s -noreset"
$xvfb /usr/bin/python3 "$root/Benchmarks/work_precision.py" --output "$root/docs" "$@"
/usr/bin/python3 "$root/Benchmarks/bench_filter.py"
$xvfb /usr/bin/python3 "$root/Benchmarks/bench_mapper.py"
$xvfb /usr/bin/python3 "$root/Benchmarks/bench_translucent.py"
# Parallel runs (pvbatch under mpirun, 1-4 ranks): table and plot of docs/parallel.md.
$xvfb /usr/bin/python3 "$root/Benchmarks/bench_mpi.py" \
  --plugin "$build/lib/paraview-5.11/plugins/FlowVolumes/FlowVolumes.so" --threads 1 \
  --plot "$root/docs/images/mpi-scaling.png"
