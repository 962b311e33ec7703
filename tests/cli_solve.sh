#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_solve.sh SLEWVOP -- solve, analytic and check: interfaces, printed-number
# counts per case (a regression that loses a match fails), errors.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 36
PY=$(command -v python3 || echo /usr/bin/python3)

out=$("$S" solve cases/case1.ini)
want='ψ = -0.0084 + (0.0291θ + 0.0639) sin(1.4678θ + 2.9826)'
echo "$out" | grep -qF -- "$want" && ok "solve case1 paper format: constant, p mode" "Section 6 layout; U1 for the slope" || bad "solve case1 paper format" "Section 6" "$(echo "$out" | sed -n 6p)"
echo "$out" | grep -qF -- '- 0.1138 sin(3.0006θ) + 0.0109 sin(36.0068θ) + 0.0175 sin(3.0006θ - 0.0823)' && ok "solve case1 forced terms as printed" "Case 1 printed" || bad "solve case1 forced terms" "Case 1 printed" "not found"
echo "$out" | grep -qF -- 'ψ = -0.0798 + 0.0190 sin(1.4431θ' && ok "solve case1 after slew: -0.0798 + 0.0190 sin(1.4431θ" "Case 1 printed" || bad "solve case1 after" "Case 1 printed" "not found"
"$S" solve cases/case1.ini --ascii > "$T/ascii.txt" 2>/dev/null; rc=$?
if [ $rc = 0 ] && [ -s "$T/ascii.txt" ] && ! LC_ALL=C grep -q '[^ -~]' "$T/ascii.txt"; then ok "--ascii is plain ASCII" "issue 3 interface"
else bad "--ascii is plain ASCII" "issue 3 interface" "rc=$rc, $(wc -c <"$T/ascii.txt") bytes, or a non-ASCII byte"; fi
"$S" solve cases/case1.ini --ascii | grep -qF 'psi = -0.0084 + (0.0291*theta + 0.0639) sin(1.4678*theta + 2.9826)' && ok "--ascii spelling" "issue 3 interface" || bad "--ascii spelling" "issue 3" "$("$S" solve cases/case1.ini --ascii | sed -n 6p)"
for k in 1 2 3 4 5 6 7 8; do
    "$S" solve cases/case$k.ini --format json > "$T/s.json" || { bad "solve case$k json" "issue 3" "exit $?"; continue; }
    if "$PY" - "$T/s.json" <<'PYEOF'
import json, sys, math
d = json.load(open(sys.argv[1]))
need_d = ["psi0","C11","C12","C13","C14","C21","C22","C23","C24","omega_p","omega_v","alpha_p","alpha_v",
          "forcing","A_p0","gamma_p0","A_v0","gamma_v0","F","G","dA_p","dgamma_p","dA_v","dgamma_v"]
need_a = ["psi0","C11","C24","omega_p","omega_v","alpha_p","alpha_v","D23","A13","A23","A_p","gamma_p","A_v","gamma_v","dgamma_p","dgamma_v"]
assert "inputs" in d
assert all(k in d["during"] for k in need_d), [k for k in need_d if k not in d["during"]]
assert all(k in d["after"] for k in need_a)
assert [f["i"] for f in d["during"]["forcing"]] == list(range(3, 10))
assert len(d["during"]["F"]) == 4 and len(d["during"]["G"]) == 4
assert d["after"]["A_p"] >= 0 and d["after"]["A_v"] >= 0 and d["during"]["A_p0"] >= 0
def walk(x):
    if isinstance(x, dict): [walk(v) for v in x.values()]
    elif isinstance(x, list): [walk(v) for v in x]
    elif isinstance(x, float): assert math.isfinite(x)
walk(d)
PYEOF
    then ok "solve case$k --format json: all keys, finite, amplitudes >= 0" "issue 3 JSON contract"
    else bad "solve case$k --format json" "issue 3 JSON contract" "python check failed"; fi
done
"$S" solve cases/case2.ini --format tex | grep -qF '\begin{align*}' && ok "solve --format tex gives LaTeX" "issue 3 interface" || bad "solve tex" "issue 3" "no align"
# analytic: layout, and continuity with the initial state
a=$("$S" analytic cases/case2.ini --points 5)
[ "$(echo "$a" | head -1)" = "# theta psi dpsi u du" ] && [ "$(echo "$a" | wc -l)" = 6 ] && ok "analytic layout" "issue 3 interface" || bad "analytic layout" "issue 3" "$(echo "$a" | head -2)"
v=$(echo "$a" | sed -n 2p | cut -f2)
"$PY" -c "import sys; sys.exit(0 if abs(float('$v') - 0.1) < 1e-13 else 1)" && ok "analytic psi(0) = 0.1 (case 2)" "(51) at theta = 0" || bad "analytic psi(0)" "(51)" "$v"
# check: the number of matches per case (regression guard) and no UNEXPLAINED
declare -A want_match=([1]=50 [2]=44 [3]=47 [4]=44)
for k in 1 2 3 4; do
    "$S" check cases/case$k.ini paper/case$k.printed --radians paper > "$T/c.tsv"; rc=$?
    sum=$(grep '^# summary' "$T/c.tsv")
    m=$(echo "$sum" | sed -E 's/.* ([0-9]+) match.*/\1/'); u=$(echo "$sum" | sed -nE 's/.* ([0-9]+) UNEXPLAINED.*/\1/p')
    [ "$rc" = 0 ] && [ -z "$u" ] && ok "check case$k: exit 0, nothing UNEXPLAINED" "errata ledger" || bad "check case$k" "errata ledger" "rc=$rc $sum"
    [ "$m" = "${want_match[$k]}" ] && ok "check case$k: $m printed numbers match" "regression count" || bad "check case$k matches" "regression count" "$m, want ${want_match[$k]}"
done
grep -q $'^during.u.f4.amp\t0.0010\t-0.000964\t-19.6\tN3$' <("$S" check cases/case2.ini paper/case2.printed) && ok "check names the erratum N3 for Case 2's +0.0010" "errata ledger N3" || bad "check N3" "ledger" "row not found"
for k in 5 6 7 8; do
    "$S" check cases/case$k.ini paper/case$k.printed > "$T/c.tsv" && grep -qx "# summary case$k: 10 numbers: 10 match, 0 explained, 0 open" "$T/c.tsv" && ok "check case$k: printed header matches the case file" "Section 6 headers" || bad "check case$k header" "Section 6 headers" "$(tail -1 "$T/c.tsv")"
done
# an empty ledger leaves the misprints UNEXPLAINED and check fails
printf 'id\tkind\twhere\tcovers\tprinted\tused\tevidence\ttest\n' > "$T/empty.tsv"
"$S" check cases/case1.ini paper/case1.printed --ledger "$T/empty.tsv" > "$T/c.tsv"; rc=$?
[ "$rc" = 2 ] && grep -q "15 UNEXPLAINED" "$T/c.tsv" && ok "check without the ledger: 15 UNEXPLAINED, exit 2 (an error exits 1)" "check contract" || bad "check empty ledger" "check contract" "rc=$rc $(tail -1 "$T/c.tsv")"
# errors
expect_error "solve bad format" "solve: --format: 'xml' is not paper, json, tex or cheb" solve cases/case1.ini --format xml
expect_error "check missing printed file" "nope.printed: cannot open" check cases/case1.ini nope.printed
printf '[during]\npsi = 0.1 sin(3.0θ + )\n' > "$T/bad.printed"
expect_error "check malformed printed file" "$T/bad.printed:2: expected a number" check cases/case1.ini "$T/bad.printed"
for c in solve analytic check; do "$S" $c --help | grep -q "usage: slewvop $c" && ok "$c --help" "brief" || bad "$c --help" "brief" "no usage"; done
exit 0
