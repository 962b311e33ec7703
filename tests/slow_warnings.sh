#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# slow_warnings.sh SLEWVOP -- the measured warning rule on 200 random
# spacecraft (sweep --random 200 --seed 7: about 13 s of CPU, the largest
# single cost of the suite), checked row by row against compare and solve
# run separately; and the same for the slow form (--model derived --form
# improved, issue 18.5; about 6-10 s more; its false flags <= 15 %, 3 rows re-checked),
# and the consistent improved form's over one orbit (issue 27 item 5; about 31 s more).  make test runs it on each build; make check does not
# (issue 17.13: make check under 100 s of CPU); tests/cli_warnings.sh keeps
# the rest of the warning checks.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 9
PY=$(command -v python3 || echo /usr/bin/python3)
N=200
"$S" sweep cases/case1.ini --random $N --seed 7 -j 2 > "$T/r.tsv" 2>/dev/null
# the rule's rates from a sweep --random table against its bounds, one check for each sample below:
# rates.py TABLE MIN_GOOD FALSE_MAX [HEADER ...] (HEADER: lines among the table's first three)
cat > "$T/rates.py" <<'PYEOF'
import re, sys
path, min_good, false_max, heads = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4:]
lines = open(path).read().splitlines()
assert all(h in lines[:3] for h in heads), lines[:3]
rows = [l.split("\t") for l in lines if not l.startswith("#")]
ok = [r for r in rows if r[-1] == "ok"]
bad = [r for r in ok if r[-3] == "1"]; good = [r for r in ok if r[-3] == "0"]
# warned: a code other than the notice "torus" (issue 26.6; as the summary counts)
w = lambda r: any(c not in ("-", "torus") for c in r[-2].split(","))
caught = sum(w(r) for r in bad); flagged = sum(w(r) for r in good)
m = re.search(r"(\d+) bad, (\d+) of them warned \(catch ([\d.]+)%\); (\d+) good, (\d+) of them warned", [l for l in lines if l.startswith("# summary: ")][0])
assert m and int(m.group(1)) == len(bad) and int(m.group(2)) == caught and int(m.group(4)) == len(good) and int(m.group(5)) == flagged, "summary != rows"
assert len(bad) >= 50 and len(good) >= min_good, (len(bad), len(good))
assert caught >= 0.99 * len(bad), (caught, len(bad))
assert flagged <= false_max * len(good), (flagged, len(good))
PYEOF
sum=$(tail -1 "$T/r.tsv")
"$PY" "$T/rates.py" "$T/r.tsv" 30 0.25 && ok "sweep --random 200 --seed 7: $sum" "issues 9, 16: catch >= 99 %, false flags <= 25 %" || bad "measured warning rule" "issue 9" "$sum"
# the tool's verdicts, row by row, against compare and solve run on a case file
# written from the row (angles in rad, 17 digits)
cat > "$T/pick.py" <<'PYEOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if not l.startswith("#")]
ok = [r for r in rows if r[-1] == "ok"]
nb, ng = (3, 3) if len(sys.argv) < 4 else (2, 1)
w = lambda r: any(c not in ("-", "torus") for c in r[-2].split(","))  # the notice "torus" is no flag (issue 26.6)
pick = [r for r in ok if r[-3] == "1" and w(r)][:nb] + [r for r in ok if r[-3] == "0" and not w(r)][:ng]
keys = "epsilon length_ratio r_v J01 J02 J03 alpha0 delta_alpha delta_theta psi dpsi u du".split()
sec = {"epsilon": "spacecraft", "alpha0": "slew", "psi": "initial"}
for r in pick:
    path = "%s/%srow%s.ini" % (sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "", r[0])
    with open(path, "w") as f:
        f.write("[case]\ntitle = row %s\n" % r[0])
        for k, v in zip(keys, r[1:14]):
            if k in sec:
                f.write("[%s]\n" % sec[k])
            unit = " rad" if k in ("alpha0", "delta_alpha", "delta_theta", "psi") else ""
            f.write("%s = %s%s\n" % (k, repr(float(v)), unit))
    print(path, r[-3], "1" if w(r) else "0", float(r[9]) + 0.52359877559829882)
PYEOF
"$PY" "$T/pick.py" "$T/r.tsv" "$T" > "$T/rows.txt"
n=0
while read -r path want_bad want_warn end; do
    "$S" compare "$path" --to "$end" --format json > "$T/c.json" 2>/dev/null
    got_bad=$("$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(int(d["psi"]["max"] > 0.2 * d["psi"]["amplitude"] or d["u"]["max"] > 0.2 * d["u"]["amplitude"]))' "$T/c.json")
    got_warn=$("$S" solve "$path" 2>&1 >/dev/null | grep -c '^slewvop: warning: ')
    [ "$got_warn" -gt 0 ] && got_warn=1
    if [ "$got_bad" = "$want_bad" ] && [ "$got_warn" = "$want_warn" ]; then n=$((n + 1)); else echo "# $path: bad $got_bad (tool $want_bad), warned $got_warn (tool $want_warn)"; fi
done < "$T/rows.txt"
[ "$n" = 6 ] && ok "6 rows of sweep --random: bad and warned as compare and solve say" "issue 9: two routes" || bad "rows against compare/solve" "issue 9" "$n of 6 agree"
# the rules named in the issue appear in the sample
for code in residual-psi large-pitch-after resonance; do
    grep -v '^#' "$T/r.tsv" | cut -f18 | tr ',' '\n' | grep -qx "$code" && ok "warning '$code' fires in the sample" "issue 9 rules" || bad "warning '$code'" "issue 9 rules" "never fires"
done
# the large-term rule is gone (issue 16: no catch of its own, most false flags)
grep -v '^#' "$T/r.tsv" | cut -f18 | tr ',' '\n' | grep -qx large-term && bad "no large-term warning" "issue 16" "fires" \
    || ok "no large-term warning in the sample (rule removed)" "issue 16: measured, no catch of its own"
# issue 18.5: the slow form's warnings on the same 200 spacecraft (the report
# has seed 1 and N = 400; measured seeds 1-4 with N = 400: validity.h)
"$S" sweep cases/case1.ini --random $N --seed 7 --model derived --form improved -j 2 > "$T/i.tsv" 2>/dev/null
sum=$(grep "^# summary: " "$T/i.tsv")
"$PY" "$T/rates.py" "$T/i.tsv" 50 0.15 "# form: improved" && ok "sweep --random 200 --seed 7 --model derived --form improved: $sum" "issue 18.5: catch >= 99 %, false flags <= 15 % (measured at 129bfb5: seeds 1-6 at N = 400 4.8-11.4 %, seed 7 at N = 200 5.95 %)" || bad "the slow form's warning rule" "issue 18.5" "$sum"
# the slow form's verdicts, row by row (2 bad and warned, 1 good and not),
# against compare and solve run separately with --model derived --form improved
"$PY" "$T/pick.py" "$T/i.tsv" "$T" i > "$T/irows.txt"
n=0
while read -r path want_bad want_warn end; do
    "$S" compare "$path" --to "$end" --model derived --form improved --format json > "$T/c.json" 2>/dev/null
    got_bad=$("$PY" -c 'import json,sys; d=json.load(open(sys.argv[1])); print(int(d["psi"]["max"] > 0.2 * d["psi"]["amplitude"] or d["u"]["max"] > 0.2 * d["u"]["amplitude"]))' "$T/c.json")
    got_warn=$("$S" solve "$path" --model derived --form improved 2>&1 >/dev/null | grep -v 'invariant torus did not converge' | grep -c '^slewvop: warning: ')
    [ "$got_warn" -gt 0 ] && got_warn=1
    if [ "$got_bad" = "$want_bad" ] && [ "$got_warn" = "$want_warn" ]; then n=$((n + 1)); else echo "# $path: bad $got_bad (tool $want_bad), warned $got_warn (tool $want_warn)"; fi
done < "$T/irows.txt"
[ "$n" = 3 ] && ok "3 rows of sweep --random --model derived --form improved: bad and warned as compare and solve say" "issue 18.5: two routes" || bad "slow-form rows against compare/solve" "issue 18.5" "$n of 3 agree"
# issue 27 item 5: the consistent improved form's warnings over the span
# compare --to orbit reports (sweep --random --to orbit judges them there):
# catch >= 99 %, false flags <= 25 % (measured with seed 1, N = 1000:
# 561/562 = 99.82 % [99.01, 100.00], 17/424 = 4.01 % [2.35, 6.34],
# Clopper-Pearson 95 %; seed 7, N = 200: 109/109, 7/90 = 7.8 %)
"$S" sweep cases/case1.ini --random $N --seed 7 --model consistent --form improved --to orbit -j 2 > "$T/co.tsv" 2>/dev/null
sum=$(grep "^# summary: " "$T/co.tsv")
"$PY" "$T/rates.py" "$T/co.tsv" 50 0.25 "# model: consistent" "# form: improved" && ok "sweep --random 200 --seed 7 --model consistent --form improved --to orbit: $sum" "issue 27 item 5: catch >= 99 %, false flags <= 25 %" || bad "the consistent form's warnings over one orbit" "issue 27 item 5" "$sum"
