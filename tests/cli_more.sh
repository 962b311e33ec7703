#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_more.sh SLEWVOP -- compare, trace, sweep, warnings and determinism.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 113
PY=$(command -v python3 || echo /usr/bin/python3)
# compare --format json: the keys of issue 5, and the bound of the test suite
"$S" compare cases/case1.ini --format json > "$T/c.json" 2>/dev/null
if "$PY" - "$T/c.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
keys = ["max", "rms", "max_during", "max_after", "amplitude", "relative"]
for part in (d, d["linear"]):
    for q in ("psi", "u"):
        assert all(k in part[q] for k in keys), (q, part[q].keys())
assert d["psi"]["max_during"] < 1.5e-3 and d["u"]["max_during"] < 1.5e-3
assert d["psi"]["max"] >= d["psi"]["max_during"] and d["psi"]["max"] >= d["psi"]["max_after"]
PYEOF
then ok "compare --format json: keys psi/u/linear x max rms max_during max_after amplitude relative; during-slew error < 1.5e-3" "issue 5 interface"
else bad "compare json" "issue 5 interface" "python check failed"; fi
"$S" compare cases/case1.ini | grep -q '^psi (51-52) ' && ok "compare text table" "issue 5" || bad "compare text" "issue 5" "no psi row"
n=$("$S" compare cases/case1.ini --format tsv --points 11 | grep -vc '^#')
[ "$n" = 11 ] && ok "compare --format tsv: 11 rows" "issue 5" || bad "compare tsv" "issue 5" "$n rows"
# trace: each step headed by its equation numbers, each with a check
tr=$("$S" trace cases/case1.ini 2>/dev/null)
for eq in "(17)-(19)" "(22)" "(23)-(27)" "(28)-(31)" "(41)-(43), (48)" "(44)-(45)" "(46)-(50)" "(51)" "(17), (20), (35)-(37), (52)-(53)"; do
    echo "$tr" | grep '^Step ' | grep -qF -- "  $eq  " && ok "trace has the step $eq" "issue 5 trace" || bad "trace step $eq" "issue 5 trace" "missing"
done
# trace: each computational check against a bound set here (not by the
# trace), for all 8 cases; the validity indicators (resonance distance, the
# change of A_p, the error against the numerics) depend on the case and are
# asserted where the paper's claim is sharp (case 1), else left as notes
for k in 1 2 3 4 5 6 7 8; do
    "$S" trace cases/case$k.ini 2>/dev/null > "$T/tr$k.txt"
    "$PY" - "$T/tr$k.txt" "$k" <<'PYEOF'
import re, sys
path, case = sys.argv[1], int(sys.argv[2])
# check-name fragment -> bound on |value| (the source of each bound in the comment)
bounds = [
    ("average gravitational moment at psi0", 1e-12),     # psi0 solves (17): round-off
    ("(symmetry)", 1e-12),                               # C12 = (eps eps_l/2) C21 identically
    ("from the Jacobian of the exact (12)-(13)", 1e-6),  # forward differences, h ~ 1e-8
    ("the exact (13) at rest", 1e-10),                   # (30)-(31) are exact at rest
    ("the same for (12), the dropped", 1e-10),
    ("|det(C_K - omega^2 C_M)|", 1e-12),                 # omega_p, omega_v roots of (41)
    ("largest relative residual of the forced systems", 1e-12),
    ("largest difference of (40) at theta = 0", 1e-12),  # (48): (40) meets the initial state
    ("A'*_p, A'*_v", 1e-12),                             # the paper: they vanish after the slew
    ("exact equilibrium of (14)-(15)", 1e-6),            # second order in the small terms
]
sharp = {1: [("largest error of (51) against the numerical solution", 1.5e-3)]}  # cli_more compare bound
seen = set()
for line in open(path, encoding="utf-8"):
    m = re.match(r"^  check: (.*): (\S+)$", line.rstrip("\n"))
    if not m:
        continue
    name, val = m.group(1), float(m.group(2))
    hit = [b for b in bounds + sharp.get(case, []) if b[0] in name]
    if not hit:
        print(f"NOTE trace case {case}: {name}: {val:g} (a case-dependent indicator, no bound)")
        continue
    frag, bound = hit[0]
    seen.add(frag)
    ok = abs(val) < bound
    print(f"{'PASS' if ok else 'FAIL'} trace case {case}: {name}: observed {val:g} {'<' if ok else '>='} bound {bound:g} [trace check]")
for frag, bound in bounds + sharp.get(case, []):
    if frag not in seen:
        print(f"FAIL trace case {case}: no check '{frag}' in the trace [trace check]")
PYEOF
done
"$S" trace cases/case1.ini --format tex | grep -q '\\paragraph{Step 1' && ok "trace --format tex" "report section 3" || bad "trace tex" "report" "no paragraph"
# warnings: Case 8 is near resonance (and warned on stderr, exit 0); Case 1 is not
"$S" solve cases/case8.ini >/dev/null 2>"$T/w"; rc=$?
[ $rc = 0 ] && grep -q "slewvop: warning: cases/case8.ini: near resonance: omega_9 = 65.97" "$T/w" && ok "case 8 near-resonance warning" "paper-notes, issue 5" || bad "case8 warning" "issue 5" "rc=$rc $(cat "$T/w")"
"$S" solve cases/case1.ini >/dev/null 2>"$T/w"; [ ! -s "$T/w" ] && ok "case 1: no warning" "issue 5" || bad "case1 warning" "issue 5" "$(cat "$T/w")"
sed 's/^delta_theta = 10 deg$/delta_theta = 60 deg/' cases/case1.ini > "$T/long.ini"
# a long slew (Delta theta/2pi = 0.17) is warned about only when its closed form is
# bad (issue 9: the long-slew rule flagged good closed forms, measured by sweep --random)
"$S" solve "$T/long.ini" >/dev/null 2>"$T/w"
lb=$("$S" compare "$T/long.ini" --to 1.5707963267948966 --format json 2>/dev/null | "$PY" -c 'import json,sys; d=json.load(sys.stdin); print(int(d["psi"]["max"] > 0.2 * d["psi"]["amplitude"] or d["u"]["max"] > 0.2 * d["u"]["amplitude"]))')
lw=$(grep -c '^slewvop: warning: ' "$T/w"); [ "$lw" -gt 0 ] && lw=1
[ "$lb" = "$lw" ] && ok "60 deg slew: warned ($lw) exactly when its closed form is bad ($lb)" "issue 9 measured rule" || bad "long slew warning" "issue 9" "bad $lb warned $lw: $(cat "$T/w")"
# sweep: header, grid order, -j independence
"$S" sweep cases/case1.ini --vary delta_theta=5deg:10deg:4 --vary r_v=60:120:4 -j 1 > "$T/s1"
"$S" sweep cases/case1.ini --vary delta_theta=5deg:10deg:4 --vary r_v=60:120:4 -j 2 > "$T/s2"
[ "$(head -1 "$T/s1")" = "# delta_theta[deg] r_v psi_max psi_rel u_max u_rel status" ] && ok "sweep header" "issue 5 interface" || bad "sweep header" "issue 5" "$(head -1 "$T/s1")"
[ "$(grep -vc '^#' "$T/s1")" = 16 ] && ok "sweep 4 x 4 = 16 rows" "issue 5" || bad "sweep rows" "issue 5" "$(grep -vc '^#' "$T/s1")"
cmp -s "$T/s1" "$T/s2" && ok "sweep -j 1 and -j 2 give the same bytes" "issue 5 determinism" || bad "sweep -j" "issue 5" "differ"
row=$(sed -n 14p "$T/s1")
case "$row" in "10	60	"*) ok "sweep: the first --vary varies slowest (row 13 is delta_theta = 10, r_v = 60)" "issue 5";; *) bad "sweep order" "issue 5" "$row";; esac
# the sweep's point at Case 1 equals compare of Case 1 (401 points)
p=$(echo "$row" | cut -f3); q=$("$S" compare cases/case1.ini --points 401 --format json | "$PY" -c 'import json,sys; print(json.load(sys.stdin)["psi"]["max"])')
"$PY" -c "import sys; a,b=float('$p'),float('$q'); sys.exit(0 if abs(a-b) <= 1e-6*b else 1)" && ok "sweep point = compare of the same case ($p)" "issue 5 consistency" || bad "sweep vs compare" "issue 5" "$p vs $q"
# the progress line goes to a terminal only
if command -v script >/dev/null; then
    prog=$(script -qec "$S sweep cases/case1.ini --vary r_v=60:70:20 -o $T/pp.tsv" /dev/null | tr '\r' '\n' | grep -c 'sweep: 20/20 points')
    [ "$prog" -ge 1 ] && ok "sweep progress line on a terminal" "issue 5" || bad "sweep progress" "issue 5" "none"
else
    skip "sweep progress line on a terminal" "script(1) (util-linux) is not installed"
fi
"$S" sweep cases/case1.ini --vary r_v=60:70:20 -o "$T/pp.tsv" 2>"$T/pe"; [ ! -s "$T/pe" ] && ok "no progress line when stderr is not a terminal" "issue 5" || bad "sweep progress off a terminal" "issue 5" "$(head -c 80 "$T/pe")"
"$S" sweep --help | grep -q "usage: slewvop sweep" && ok "sweep --help" "brief" || bad "sweep --help" "brief" "none"
# determinism: every command twice gives the same bytes
for c in "integrate cases/case4.ini --points 101" "solve cases/case4.ini" "solve cases/case4.ini --format json" \
         "solve cases/case4.ini --format tex" "analytic cases/case4.ini --points 101" "compare cases/case4.ini --format json" \
         "trace cases/case4.ini" "check cases/case4.ini paper/case4.printed"; do
    "$S" $c > "$T/a" 2>&1; "$S" $c > "$T/b" 2>&1
    cmp -s "$T/a" "$T/b" && ok "same bytes twice: $c" "issue 6 determinism" || bad "determinism: $c" "issue 6" "differ"
done
exit 0
