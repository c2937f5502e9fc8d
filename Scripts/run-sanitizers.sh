#!/usr/bin/env bash
# The C++ tests of the filter (the algorithmic core, the stability cases, the
# bad input and a fuzz smoke) built with AddressSanitizer + UndefinedBehavior
# Sanitizer and run; any report fails. Needs what Scripts/setup.sh installs
# (it runs it first). The build goes to build-asan/ (FLOWVOLUMES_ASAN_DIR).
#
#   bash Scripts/run-sanitizers.sh            # about 4 minutes on 2 cores
#   FLOWVOLUMES_FUZZ_CASES=100000 bash Scripts/run-sanitizers.sh   # a long fuzz run too (4.5 min per 10^5)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
asan=${FLOWVOLUMES_ASAN_DIR:-$root/build-asan}
FLOWVOLUMES_BUILD_DIR=${FLOWVOLUMES_BUILD_DIR:-$root/build} "$root/Scripts/setup.sh" >/dev/null
if [ ! -f "$asan/build.ninja" ]; then
  cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
fi
# Debug + sanitizers run the C++ tests about 10x slower: a longer timeout.
cmake -DFLOWVOLUMES_TEST_TIMEOUT=1500 "$asan" >/dev/null
cmake --build "$asan" --target FlowVolumesCxxTests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$asan"
ctest --output-on-failure -L Cxx -j 2
if [ -n "${FLOWVOLUMES_FUZZ_CASES:-}" ]; then
  ./bin/FlowVolumesCxxTests TestFlowVolumeFuzz "" "$FLOWVOLUMES_FUZZ_CASES"
fi
