#!/usr/bin/env bash
# Runs every scenario of scenarios.csv, two at a time (SCENARIO_JOBS), and
# prints each run's line, then a markdown table per
# category: feasible scenarios that succeeded within the tolerance, infeasible
# ones that failed with the expected reason, and the largest penetration of
# any run in the category; then the failing scenarios and the wall time.
#   tests/scenarios/summarize.sh PROGRAM [OUTDIR]
# OUTDIR (default: a temporary folder, removed afterwards) receives each
# run's output folder and records.tsv. Exit code 0 iff every scenario passed.
set -u
if [ $# -lt 1 ] || [ $# -gt 2 ]; then echo "usage: $0 PROGRAM [OUTDIR]" >&2; exit 2; fi
here=$(cd "$(dirname "$0")" && pwd)
program=$(realpath "$1")
if [ $# -eq 2 ]; then
  out=$2; mkdir -p "$out"; keep=1
else
  out=$(mktemp -d); keep=0
fi
records=$out/records.tsv
: >"$records"
begin=$(date +%s.%N)
# Two runs at a time (SCENARIO_JOBS), each recording into its own file;
# records.tsv lists them in the manifest's order.
mkdir -p "$out/records.d"
run_one() {  # CATEGORY FEASIBLE PLAN EXPECT BASE
  printf '%s\t%s\t' "$1" "$2" >"$out/records.d/$5.tsv"
  SCENARIO_RECORD=$out/records.d/$5.tsv bash "$here/run_scenario.sh" "$program" "$here/$3" "$out/$5" "$2" "$4" </dev/null
}
export -f run_one
export here program out
rows() {
  tail -n +2 "$here/scenarios.csv" | while IFS= read -r row; do
    case $row in ''|'#'*) continue ;; esac
    plan=${row%%,*}; rest=${row#*,}
    category=${rest%%,*}; rest=${rest#*,}
    feasible=${rest%%,*}; rest=${rest#*,}
    expect=${rest%%,*}
    printf '%s\0%s\0%s\0%s\0%s\0' "$category" "$feasible" "$plan" "$expect" "$(basename "$plan" .xml)"
  done
}
rows | xargs -0 -n 5 -P "${SCENARIO_JOBS:-2}" bash -c 'run_one "$@"' _
rows | xargs -0 -n 5 sh -c 'cat "$0/records.d/$5.tsv" 2>/dev/null' "$out" >"$records"
end=$(date +%s.%N)

python3 - "$records" "$begin" "$end" <<'PY'
import sys
records, begin, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
order = ["standing", "position", "body", "clutter", "flat", "lying", "handled", "button", "sequence", "infeasible"]
rows = []
for line in open(records):
    f = line.rstrip("\n").split("\t")
    if len(f) < 10:
        continue
    cat, feas, plan, passed, code, success, pen, tol, wall, reason = f[:10]
    rows.append(dict(cat=cat, feas=feas == "yes", plan=plan.rsplit("/", 1)[-1], passed=passed == "1", code=int(code),
                     pen=float(pen) if pen else None, wall=float(wall), reason=reason))
cats = [c for c in order if any(r["cat"] == c for r in rows)] + sorted({r["cat"] for r in rows} - set(order))

def frac(sel):
    return "%d / %d" % (sum(r["passed"] for r in sel), len(sel)) if sel else "-"

print()
print("| category | feasible succeeded / total | infeasible failed with the reason / total | max penetration (mm) |")
print("|---|---|---|---|")
for c in cats + ["all"]:
    sel = rows if c == "all" else [r for r in rows if r["cat"] == c]
    pens = [r["pen"] for r in sel if r["pen"] is not None]
    name = "**all**" if c == "all" else c
    print("| %s | %s | %s | %s |" % (name, frac([r for r in sel if r["feas"]]), frac([r for r in sel if not r["feas"]]),
                                     "%.2f" % max(pens) if pens else "-"))
bad = [r for r in rows if not r["passed"]]
if bad:
    print()
    print("Failing scenarios:")
    for r in bad:
        what = ("must fail, exit %d" % r["code"]) if not r["feas"] else ("exit %d" % r["code"])
        if r["feas"] and r["code"] == 0:
            what = "penetration %.2f mm" % r["pen"]
        print("- %s (%s, %s): %s" % (r["plan"], r["cat"], what, r["reason"] or "-"))
print()
print("%d scenarios, %d passed; wall time %.1f s (sum of runs %.1f s)" % (
    len(rows), sum(r["passed"] for r in rows), end - begin, sum(r["wall"] for r in rows)))
sys.exit(0 if not bad else 1)
PY
status=$?
[ $keep -eq 1 ] || rm -rf "$out"
exit $status
