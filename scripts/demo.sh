#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, and run the main
# demo: "take the glass on the table" (examples/take_glass.xml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
prehend=build/cli/prehend
out=out/take_glass

echo
echo "== Take the glass on the table =="
"$prehend" run examples/take_glass.xml --out "$out" --video --size 1280x720 --camera follow
echo
echo "Outputs in $out/:"
echo "  animation.mp4  the run rendered off-screen (H.264, 1280x720, 30 fps)"
echo "  animation.glb  glTF 2.0: the skinned human, skeleton, animation and objects (Blender, three.js, ...)"
echo "  animation.bvh  the skeleton and its joint-angle tracks (metres, ZXY degrees)"
echo "  tracks.csv     time, root transform and every DOF (degrees), one row per tick"
echo "  report.json    behaviours with outcomes, the grasp's contacts, penetration, limit checks"
echo "  run.prehend    the saved run: render or export it again without simulating"
echo
echo "More: $prehend render $out --frames --camera hand; $prehend export $out --format fbx --naming rig;"
echo "      $prehend --help; other plans in examples/; the body model: $prehend body"
