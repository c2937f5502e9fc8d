#!/usr/bin/env bash
# Set up (Scripts/setup.sh) and run the whole FlowVolumes test suite under Xvfb.
# -noreset: tests run in parallel, and an X server that resets when its last
# client leaves refuses the next one for a moment.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FLOWVOLUMES_BUILD_DIR:-$root/build}
"$root/Scripts/setup.sh"
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j 2 "$@"
