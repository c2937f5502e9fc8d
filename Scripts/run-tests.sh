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
# The C++ tests again under AddressSanitizer + UBSan (build-asan/, about 4
# minutes); FLOWVOLUMES_SKIP_SANITIZERS=1 leaves them out.
if [ -z "${FLOWVOLUMES_SKIP_SANITIZERS:-}" ]; then
  "$root/Scripts/run-sanitizers.sh"
fi
