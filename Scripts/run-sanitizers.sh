#!/usr/bin/env bash
# The C++ tests of the filter (the algorithmic core, the stability cases, the
# bad input, the core fuzz and the filter fuzz on real VTK data), the
# mapper's bad-input test and the mapper fuzz (offscreen under xvfb-run)
# built with AddressSanitizer + UndefinedBehavior Sanitizer and run; any
# report fails. Needs what Scripts/setup.sh installs (it runs it first). The
# build goes to build-asan/ (FLOWVOLUMES_ASAN_DIR). Prints the time of each
# stage and of the whole pass.
#
# Leaks in the rendering tests: the Mesa driver (swrast_dri.so) is kept
# loaded (preloaded) so that LeakSanitizer, which checks at exit after the GL
# library has unloaded it, still sees the driver's globals and can name its
# frames (otherwise its still-referenced blocks show as leaks from an
# "<unknown module>" that no suppression can match). Leaks inside Mesa / X
# that remain are suppressed (Scripts/lsan.supp: libraries outside the
# project only); the project's own are not.
#
#   bash Scripts/run-sanitizers.sh
#   FLOWVOLUMES_FUZZ_CASES=100000 bash Scripts/run-sanitizers.sh   # long fuzz runs too
# The long run: the core fuzz and the filter fuzz (each case in a child
# process, so every failure is listed and the run goes on) with that many
# cases. FLOWVOLUMES_FUZZ_SKIP=s1,s2 skips seeds of the filter fuzz.
set -euo pipefail
start=$SECONDS
stage() { echo "run-sanitizers: $1: $((SECONDS - ${2:-$start})) s"; }
# Every stage runs even when one before it failed; the failures are listed
# at the end and make the exit status 1.
failed=()
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
asan=${FLOWVOLUMES_ASAN_DIR:-$root/build-asan}
FLOWVOLUMES_BUILD_DIR=${FLOWVOLUMES_BUILD_DIR:-$root/build} "$root/Scripts/setup.sh" >/dev/null
if [ ! -f "$asan/build.ninja" ]; then
  cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
fi
# Debug + sanitizers run the C++ tests about 10x slower: a longer timeout.
cmake -DFLOWVOLUMES_TEST_TIMEOUT=1500 "$asan" >/dev/null
cmake --build "$asan" --target FlowVolumesCxxTests FlowVolumesRenderingTests
stage "build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$asan"
# The filter fuzz (400 cases) runs here as a CTest test, with the others.
t=$SECONDS
ctest --output-on-failure -L Cxx -j 2 || failed+=("C++ tests (ctest -L Cxx)")
stage "C++ tests" "$t"
# The rendering tests: the Mesa driver kept loaded (see above), Mesa / X
# leaks suppressed, the project's are not. Only the test process gets the
# preload (the ASan runtime first), not xvfb-run or the X server.
preload=$(gcc -print-file-name=libasan.so)
for dri in /usr/lib/"$(gcc -print-multiarch)"/dri/swrast_dri.so /usr/lib64/dri/swrast_dri.so; do
  if [ -f "$dri" ]; then
    preload="$preload $dri"
    break
  fi
done
rendering() {
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" env LD_PRELOAD="$preload" \
    LSAN_OPTIONS="suppressions=$root/Scripts/lsan.supp:print_suppressions=0" \
    ./bin/FlowVolumesRenderingTests "$@"
}
t=$SECONDS
rendering TestFlowVolumeMapperBadInput || failed+=(TestFlowVolumeMapperBadInput)
# The CI run's cases (Testing/Rendering/CMakeLists.txt).
rendering TestFlowVolumeMapperFuzz 200 1 || failed+=(TestFlowVolumeMapperFuzz)
stage "rendering tests (mapper bad input, mapper fuzz)" "$t"
if [ -n "${FLOWVOLUMES_FUZZ_CASES:-}" ]; then
  ./bin/FlowVolumesCxxTests TestFlowVolumeFuzz "" "$FLOWVOLUMES_FUZZ_CASES" ||
    failed+=("long core fuzz")
  ./bin/FlowVolumesCxxTests TestFlowVolumeFilterFuzz "" "$FLOWVOLUMES_FUZZ_CASES" 1 --fork \
    --time-limit="${FLOWVOLUMES_FUZZ_TIME_LIMIT:-120}" --skip="${FLOWVOLUMES_FUZZ_SKIP:-}" ||
    failed+=("long filter fuzz")
fi
stage "whole sanitizer pass"
if [ ${#failed[@]} -gt 0 ]; then
  printf 'run-sanitizers: FAILED: %s\n' "${failed[@]}"
  exit 1
fi
echo "run-sanitizers: all passed"
