#!/usr/bin/env bash
# Runs one scenario of the suite and says whether the program did what a
# person would: tests/scenarios/run_scenario.sh PROGRAM PLAN OUTDIR FEASIBLE [EXPECT]
#
#   FEASIBLE yes: passes iff `PROGRAM run PLAN --out OUTDIR --quiet` exits 0
#                 and the report's max_penetration <= its tolerance;
#   FEASIBLE no:  passes iff it exits 1 and the report's failure message
#                 matches the regular expression EXPECT (POSIX extended, searched).
#
# Prints one line: the plan, PASS/FAIL, what happened, the failure reason and
# the maximum penetration. With SCENARIO_RECORD=FILE set it also appends one
# tab-separated record (plan, pass, exit code, success, max penetration mm,
# tolerance mm, wall seconds, reason) to FILE (summarize.sh uses it).
# SCENARIO_TIMEOUT (seconds, default 300) stops a hung run (exit 124).
# The verdict is scenario_check's (scenario_check.cpp, built with the tests):
# SCENARIO_CHECK names it, else the one in build/ beside the sources.
set -u
if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  echo "usage: $0 PROGRAM PLAN OUTDIR yes|no [EXPECT]" >&2
  exit 2
fi
program=$1 plan=$2 outdir=$3 feasible=$4 expect=${5:-}
case $feasible in yes|no) ;; *) echo "$0: FEASIBLE must be yes or no, got '$feasible'" >&2; exit 2 ;; esac
if [ "$feasible" = no ] && [ -z "$expect" ]; then
  echo "$0: an infeasible scenario needs EXPECT (a regex for the failure reason)" >&2
  exit 2
fi
[ -n "$outdir" ] && [ "$outdir" != / ] || { echo "$0: bad OUTDIR '$outdir'" >&2; exit 2; }

check=${SCENARIO_CHECK:-$(cd "$(dirname "$0")/../.." && pwd)/build/tests/scenarios/scenario_check}
[ -x "$check" ] || { echo "$0: no scenario_check at '$check' (build the tests, or set SCENARIO_CHECK)" >&2; exit 2; }

rm -rf -- "$outdir"
mkdir -p -- "$(dirname -- "$outdir")"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
start=$(date +%s.%N)
timeout "${SCENARIO_TIMEOUT:-300}" "$program" run "$plan" --out "$outdir" --quiet >"$log" 2>&1
code=$?
end=$(date +%s.%N)

"$check" "$plan" "$outdir/report.json" "$code" "$feasible" "$expect" "$log" \
  "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')" ${SCENARIO_RECORD:+"$SCENARIO_RECORD"}
