#!/usr/bin/env bash
# Set up (Scripts/setup.sh) and run the whole FlowVolumes test suite under Xvfb.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FLOWVOLUMES_BUILD_DIR:-$root/build}
"$root/Scripts/setup.sh"
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j 2 "$@"
