#!/usr/bin/env bash
# Runs one scenario of the suite and says whether the program did what a
# person would: tests/scenarios/run_scenario.sh PROGRAM PLAN OUTDIR FEASIBLE [EXPECT]
#
#   FEASIBLE yes: passes iff `PROGRAM run PLAN --out OUTDIR --quiet` exits 0
#                 and the report's max_penetration <= its tolerance;
#   FEASIBLE no:  passes iff it exits 1 and the report's failure message
#                 matches the regular expression EXPECT (Python re.search).
#
# Prints one line: the plan, PASS/FAIL, what happened, the failure reason and
# the maximum penetration. With SCENARIO_RECORD=FILE set it also appends one
# tab-separated record (plan, pass, exit code, success, max penetration mm,
# tolerance mm, wall seconds, reason) to FILE (summarize.sh uses it).
# SCENARIO_TIMEOUT (seconds, default 300) stops a hung run (exit 124).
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

rm -rf -- "$outdir"
mkdir -p -- "$(dirname -- "$outdir")"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
start=$(date +%s.%N)
timeout "${SCENARIO_TIMEOUT:-300}" "$program" run "$plan" --out "$outdir" --quiet >"$log" 2>&1
code=$?
end=$(date +%s.%N)

python3 - "$plan" "$outdir/report.json" "$code" "$feasible" "$expect" "$log" "$start" "$end" "${SCENARIO_RECORD:-}" <<'PY'
import json, os, re, sys
plan, report_path, code, feasible, expect, log, start, end, record = sys.argv[1:]
code = int(code)
wall = float(end) - float(start)
name = os.path.basename(plan)
report = None
if os.path.exists(report_path):
    try:
        with open(report_path) as f:
            report = json.load(f)
    except ValueError:
        report = None  # a half-written report: treated as none
output = open(log, errors="replace").read().strip()

if report is not None:
    pen = report.get("max_penetration")
    tol = report.get("tolerance")
    success = bool(report.get("success"))
    reason = report.get("failure") or ""
else:
    pen = tol = None
    success = False
    # no report: a crash, a hang or bad input; the program's last line says why
    last = output.splitlines()[-1] if output else ""
    reason = {124: "timed out (killed after %ss)" % os.environ.get("SCENARIO_TIMEOUT", "300")}.get(code, last or "no report.json")
    if code > 128:
        reason = "killed by signal %d; %s" % (code - 128, reason)

# the reason without the plan's path, for the one-line summary
short = re.sub(r"^\S*?%s:" % re.escape(name), name + ":", reason)

if feasible == "yes":
    ok_pen = pen is not None and tol is not None and pen <= tol + 1e-6
    passed = code == 0 and success and ok_pen
    if code == 0 and not ok_pen and pen is not None:
        why = "succeeded but penetrated %.2f mm > tolerance %.2f mm" % (1000 * pen, 1000 * tol)
    elif code == 0:
        why = "succeeded"
    else:
        why = "exit %d" % code
else:
    matches = bool(reason) and re.search(expect, reason) is not None
    passed = code == 1 and matches
    if code == 0:
        why = "succeeded, but it must fail"
    elif code == 1 and not matches:
        why = "failed, but the reason does not match /%s/" % expect
    elif code == 1:
        why = "failed as expected"
    else:
        why = "exit %d" % code

pen_text = "%.2f mm" % (1000 * pen) if pen is not None else "-"
tol_text = "%.1f mm" % (1000 * tol) if tol is not None else "-"
print("%s: %s (%s: %s) | reason: %s | max penetration %s (tolerance %s) | %.1f s" % (
    name, "PASS" if passed else "FAIL", "feasible" if feasible == "yes" else "must fail", why,
    short or "-", pen_text, tol_text, wall))
if not passed and report is None and output:
    print("  program output: " + " / ".join(output.splitlines()[-3:]))
if record:
    with open(record, "a") as f:
        f.write("\t".join([plan, "1" if passed else "0", str(code), "1" if success else "0",
                           "" if pen is None else "%.4f" % (1000 * pen), "" if tol is None else "%.4f" % (1000 * tol),
                           "%.2f" % wall, reason.replace("\t", " ").replace("\n", " ")]) + "\n")
sys.exit(0 if passed else 1)
PY
