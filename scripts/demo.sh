#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, and run the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
prehend=build/cli/prehend

echo
echo "== The default virtual human (stature 1.75 m) =="
"$prehend" body
echo
echo "== A reach: right wrist in front of the body, fingers forward, palm facing left =="
"$prehend" ik --target=-0.25,1.1,0.35 --rotation=-90,0,0
echo
echo "== The same reach for a small hand and body (5th-percentile woman) =="
"$prehend" ik --stature 1.52 --hand-length 0.165 --hand-breadth 0.069 --target=-0.22,0.95,0.30 --rotation=-90,0,0
echo
echo "Full model: $prehend body [--json]; help: $prehend --help"
