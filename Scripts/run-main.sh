#!/usr/bin/env bash
# Set up (Scripts/setup.sh) and run the main job: a flow volume of Crawfis'
# tornado (a built-in analytic field), written to flowvolumes-output/ as
# tornado-flowvolume.vtu and rendered to tornado.png with pvbatch.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FLOWVOLUMES_BUILD_DIR:-$root/build}
out=${1:-$root/flowvolumes-output}
"$root/Scripts/setup.sh"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvbatch "$root/Examples/tornado.py" \
  --plugin "$build/lib/paraview-5.11/plugins/FlowVolumes/FlowVolumes.so" --output "$out"
