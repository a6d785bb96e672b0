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
"$prehend" run examples/take_glass.xml --out "$out"
echo
echo "Outputs in $out/:"
echo "  tracks.csv     time, root transform and every DOF (degrees), one row per tick"
echo "  animation.bvh  the skeleton and its joint-angle tracks (metres, ZXY degrees)"
echo "  report.json    behaviours with outcomes, the grasp's contacts, penetration, limit checks"
echo
echo "More: $prehend --help; other plans in examples/; the body model: $prehend body"
