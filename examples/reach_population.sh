#!/usr/bin/env bash
# The same reach for virtual humans from a 5th-percentile woman to a
# 95th-percentile man: each reaches a point at 70% of its own arm's length in
# front of its right shoulder, fingers forward, palm facing left.
#   examples/reach_population.sh [path/to/prehend]
set -euo pipefail
prehend=${1:-build/cli/prehend}
# stature, hand length, hand breadth (m): ANSUR 1988 5th/50th/95th percentiles
sizes=("1.52 0.165 0.069" "1.63 0.181 0.078" "1.76 0.194 0.090" "1.87 0.205 0.097")
for s in "${sizes[@]}"; do
  read -r stature hl hb <<< "$s"
  # Right shoulder at x = -(0.259/2 - 0.01) S, y = 0.818 S; arm reach 0.332 S.
  target=$(awk -v S="$stature" 'BEGIN { printf "%.4f,%.4f,%.4f", -(0.1195*S), 0.818*S - 0.10, 0.7*0.332*S }')
  result=$("$prehend" ik --stature "$stature" --hand-length "$hl" --hand-breadth "$hb" \
      --target="$target" --rotation=-90,0,0 | sed -n 's/.*m: //p')
  printf 'stature %s m, hand %s x %s m: %s\n' "$stature" "$hl" "$hb" "$result"
done
