#!/usr/bin/env bash
# The user guide's screenshots of the real ParaView GUI: plays the GUI
# test recordings (their image checks left out) in paraview on a private X
# server and grabs the whole screen: Testing/GUI/FlowVolumeGUIWidgets.xml up
# to the seed sphere (gui-seed-sphere.png) and to the Clip's plane
# (gui-clip-plane.png); Testing/GUI/FlowVolumeGUITime.xml up to animation
# time 0.5, the panel scrolled to Volume Type (gui-path-volume.png: a path
# volume's smoke grown half way). Needs xvfb, xwd (x11-apps) and ImageMagick's
# convert (/usr/bin/convert); the plugin from build/.
#
#   bash docs/make_gui_screenshots.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
plugin_dir=$(dirname "$(find "$build/lib" -name FlowVolumes.so | head -1)")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
recording="$root/Testing/GUI/FlowVolumeGUIWidgets.xml"

# shot <name> <last event line> [<event>]: the recording up to that line
# (and the extra event, if any), then a grab.
shot() {
  local name=$1 last=$2 extra=${3:-} display=:77
  { head -n "$last" "$recording" | grep -v pqcompareview; echo "$extra"; echo "</pqevents>"; } > "$work/$name.xml"
  Xvfb $display -screen 0 1152x768x24 -noreset >/dev/null 2>&1 &
  local xpid=$!
  sleep 2
  DISPLAY=$display PV_PLUGIN_PATH="$plugin_dir" paraview --dr \
    --test-script="$work/$name.xml" >/dev/null 2>&1 &
  local ppid=$!
  sleep 40 # the recording plays and the view settles
  DISPLAY=$display xwd -root -silent > "$work/$name.xwd"
  kill $ppid $xpid 2>/dev/null || true
  wait $ppid $xpid 2>/dev/null || true
  /usr/bin/convert "$work/$name.xwd" "$root/docs/images/$name.png"
  echo "docs/images/$name.png"
}
shot gui-seed-sphere "$(grep -n 'FlowVolumeGUIWidget.png' "$recording" | cut -d: -f1)"
shot gui-clip-plane "$(grep -n 'FlowVolumeGUIClip.png' "$recording" | cut -d: -f1)"
recording="$root/Testing/GUI/FlowVolumeGUITime.xml"
shot gui-path-volume "$(grep -n 'FlowVolumeGUITimeHalf.png' "$recording" | cut -d: -f1)" \
  '<pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_vcontainer/1QScrollBar0" command="set_int" arguments="450" />'
