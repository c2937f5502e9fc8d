#!/usr/bin/env bash
# FlowVolumes setup: installs the Debian 12 packages it needs (only those
# missing), configures with Ninja (once) and builds. Idempotent: a second run
# only rebuilds what changed.
#
#   Scripts/setup.sh            # build into ./build
#   FLOWVOLUMES_BUILD_DIR=... Scripts/setup.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FLOWVOLUMES_BUILD_DIR:-$root/build}

missing=()
while read -r pkg; do
  [ -z "$pkg" ] && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done < <(grep -v '^#' "$root/Scripts/debian-packages.txt")
if [ ${#missing[@]} -gt 0 ]; then
  echo "FlowVolumes: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build"
