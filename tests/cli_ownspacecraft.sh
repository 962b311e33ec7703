#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_ownspacecraft.sh SLEWVOP -- your own spacecraft end to end (issue 28):
# [physical] files in the engineer's units, a case on standard input ("-")
# in every command that reads one.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 31
# units in: 700000 m and 120 s read as 700 km and Delta theta = Omega 120 s
sed 's/^altitude = .*/altitude = 700000 m/; s/^delta_theta = .*/delta_theta = 2 min/' cases/physical.ini > "$T/m.ini"
sed 's/^altitude = .*/altitude = 700 km/; s/^delta_theta = .*/delta_theta = 120 s/' cases/physical.ini > "$T/km.ini"
a=$("$S" params "$T/m.ini" --format json | sed 1,3d); b=$("$S" params "$T/km.ini" --format json | sed 1,3d)
[ -n "$a" ] && [ "$a" = "$b" ] && ok "700000 m and 2 min give the same set as 700 km and 120 s" "units.h" \
  || bad "units in" "units.h" "params differ"
"$S" params "$T/km.ini" | grep -q "lasts 120 s" && ok "params: the slew of 120 s lasts 120 s" "Delta theta = Omega t" \
  || bad "params 120 s" "units.h" "$("$S" params "$T/km.ini" | grep lasts)"
sed 's/^delta_theta = .*/delta_theta = 120 s/' cases/case1.ini > "$T/nd.ini"
expect_error "a duration in a [spacecraft] case" "$T/nd.ini:13: delta_theta: a slew duration needs the orbit rate" params "$T/nd.ini"
# standard input: the same bytes as from the file (its name read <stdin>)
for c in "integrate --points 5" "solve --format json" "analytic --points 5" "compare --points 2001" "trace" \
         "frequencies" "params" "budget" "sweep --vary delta_theta=5deg:10deg:2" "truncation --modes 2 --points 5"; do
    set -- $c; cmd=$1; shift
    a=$("$S" "$cmd" cases/case6.ini "$@" 2>&1); b=$("$S" "$cmd" - "$@" < cases/case6.ini 2>&1)
    [ -n "$a" ] && [ "$a" = "${b//<stdin>/cases/case6.ini}" ] && ok "$cmd - < case6.ini: as from the file, named <stdin>" "issue 28 item 6" \
      || bad "$cmd -" "issue 28 item 6" "differs: $(diff <(echo "$a") <(echo "$b") | head -3)"
done
sed 's/^m1 = 20 kg/m1 = -20 kg/' cases/physical.ini > "$T/neg.ini"
"$S" solve - < "$T/neg.ini" > "$T/so" 2> "$T/se"; rc=$?
[ $rc -ne 0 ] && [ ! -s "$T/so" ] && [ "$(cat "$T/se")" = "slewvop: <stdin>:5: m1: mass -20 kg is not positive" ] \
  && ok "an error on standard input: <stdin>:LINE: KEY: reason" "issue 28 item 6" || bad "stdin error" "issue 28" "rc=$rc $(cat "$T/se")"
"$S" compare - - --format json < cases/case1.ini > "$T/so" 2> "$T/se"; rc=$?
[ $rc -ne 0 ] && [ ! -s "$T/so" ] && grep -q "^slewvop: <stdin>: standard input was read already" "$T/se" && [ "$(wc -l < "$T/se")" = 1 ] \
  && ok "standard input twice: one line, no output" "issue 28 item 6" || bad "stdin twice" "issue 28" "rc=$rc $(cat "$T/se")"
# the verdict line and its remedy (issue 28 item 5); the figures it names recomputed by the command it names
PY=/usr/bin/python3
rel() { "$PY" -c 'import json,sys; d=json.load(sys.stdin); print(repr(max(d["psi"]["relative"], d["u"]["relative"])))'; }
RS=tests/data/boom_resonant.ini
v=$("$S" compare "$RS" 2>/dev/null | tail -1)
want=$("$S" compare "$RS" --model derived --form improved --format json 2>/dev/null | rel)
got=$(echo "$v" | sed -n 's/.*use --model derived --form improved (measured \([^)]*\))$/\1/p')
own=$("$S" compare "$RS" --format json 2>/dev/null | rel)
[[ $v == "verdict: the closed form does not hold on this case: measured error "* ]] && [ -n "$got" ] \
  && "$PY" -c "import sys; sys.exit(0 if abs($got/$want-1) < 5e-3 and $own > 0.05 and $want < 0.05 else 1)" \
  && ok "resonant boom: does not hold ($own), remedy --model derived --form improved ($got = compare's $want)" "issue 28 item 5" \
  || bad "resonant verdict" "issue 28 item 5" "$v / want $want"
v=$("$S" compare cases/case1.ini --model derived --form improved --tolerance 5% 2>/dev/null | tail -1)
own=$("$S" compare cases/case1.ini --model derived --form improved --format json 2>/dev/null | rel)
# (the consistent improved form, far closer against its own numerics, is named as "closer still")
got=$(echo "$v" | sed -n 's/^verdict: the closed form holds on this case: measured error \([^ ]*\) of the response in u (tolerance 0.05)\(; closer still: --model consistent --form improved (measured [^)]*)\)\?$/\1/p')
[ -n "$got" ] && "$PY" -c "import sys; sys.exit(0 if abs($got/$own-1) < 5e-3 else 1)" \
  && ok "trusted case 1 (derived, improved): holds, error $got = compare's relative, no remedy (consistent closer still)" "issue 28 item 5" \
  || bad "trusted verdict" "issue 28 item 5" "$v / $own"
v=$("$S" analytic "$RS" --points 3 2>&1 >/dev/null | tail -1)
[[ $v == "slewvop: verdict: $RS: the closed form does not hold on this case: estimated error "*"; use --model derived --form improved (estimated "* ]] \
  && ok "analytic of the resonant boom: the estimate's verdict and remedy on stderr" "issue 28 item 5" || bad "analytic verdict" "issue 28" "$v"
"$S" compare "$RS" --format json 2>/dev/null | "$PY" -c 'import json,sys; v=json.load(sys.stdin)["verdict"]; assert not v["holds"] and v["better"]["model"] == "derived" and v["better"]["form"] == "improved" and v["tolerance"] == 0.05' \
  && ok "compare --format json: the verdict object" "issue 28 item 5" || bad "json verdict" "issue 28" "no verdict object"
v=$("$S" compare cases/case3.ini 2>/dev/null | tail -1)
[[ $v == "verdict: the closed form does not hold on this case: measured error 0.1"*" of the response in psi (tolerance 0.05); use --model "* ]] \
  && ok "a [spacecraft] case without --tolerance: compare still ends with the verdict (Case 3's paper form, error 0.109 > 5 %)" "issue 28 item 5" \
  || bad "case 3 verdict" "issue 28 item 5" "$v"
"$S" compare cases/case1.ini --format tsv 2>&1 >/dev/null | grep -q verdict && bad "tsv verdict" "issue 28" "a verdict on stderr without --tolerance" \
  || ok "compare --format tsv of a [spacecraft] case: no verdict on stderr without --tolerance" "issue 28 item 5"
expect_error "--tolerance 0" "compare: --tolerance: '0' is not a fraction in (0, 1]" compare cases/case1.ini --tolerance 0
# sweep over what the engineer controls (issue 28 item 4): a point of the grid against compare of the same file
sed 's/^delta_theta = .*/delta_theta = 60 s/; s/^EI = .*/EI = 3000 N m^2/' cases/boom.ini > "$T/b60.ini"
want=$("$S" compare "$T/b60.ini" --points 20001 --format json 2>/dev/null | "$PY" -c 'import json,sys; d=json.load(sys.stdin); print(repr(d["psi"]["relative"]))')
got=$("$S" sweep cases/boom.ini --vary EI=3000:9000:4 --vary delta_theta=60s:180s:3 --points 20001 -j 1 --format json 2>/dev/null \
      | "$PY" -c 'import json,sys; d=json.load(sys.stdin); assert d["keys"] == ["EI[N*m^2]", "delta_theta[s]"] and len(d["rows"]) == 12; r=d["rows"][0]; assert r["EI[N*m^2]"] == 3000 and r["delta_theta[s]"] == 60; print(repr(r["psi_rel"]))')
[ -n "$got" ] && "$PY" -c "import sys; sys.exit(0 if abs($got/$want-1) < 1e-5 else 1)" \
  && ok "sweep --vary EI --vary delta_theta in s: the point (3000 N m^2, 60 s) is compare of that file ($got)" "issue 28 item 4" \
  || bad "physical sweep" "issue 28 item 4" "sweep $got, compare $want"
# JSON of an improved-form sweep in another model: still one JSON document
# (its '#' lines of the text formats are keys), the row the model's compare
got=$("$S" sweep cases/case1.ini --vary r_v=40:80:3 --model derived --form improved --points 20001 -j 1 --format json 2>/dev/null \
      | "$PY" -c 'import json,sys; d=json.load(sys.stdin); assert (d["model"], d["closed_model"], d["form"], d["constants"]) == ("derived", "derived", "improved", "printed"), d; print(repr(d["rows"][0]["u_rel"]))')
want=$(sed 's/^r_v = .*/r_v = 40/' cases/case1.ini | "$S" compare - --model derived --form improved --points 20001 --format json 2>/dev/null | "$PY" -c 'import json,sys; print(repr(json.load(sys.stdin)["u"]["relative"]))')
[ -n "$got" ] && [ -n "$want" ] && "$PY" -c "import sys; sys.exit(0 if abs($got/$want-1) < 1e-5 else 1)" \
  && ok "sweep --model derived --form improved --format json: one JSON document naming model and form; r_v = 40 is compare's ($got)" "issue 28 item 4" \
  || bad "improved sweep JSON" "issue 28 item 4" "sweep '$got', compare '$want' (the '# form' line made the JSON invalid)"
sed 's/^altitude = .*/altitude = 400 km/' cases/boom.ini > "$T/b400.ini"
want=$("$S" compare "$T/b400.ini" --points 20001 --format json 2>/dev/null | "$PY" -c 'import json,sys; print(repr(json.load(sys.stdin)["u"]["relative"]))')
got=$("$S" sweep cases/boom.ini --vary altitude=400km:800km:3 --points 20001 -j 1 2>/dev/null | sed -n 2p | cut -f5)
[ -n "$got" ] && "$PY" -c "import sys; sys.exit(0 if abs($got/$want-1) < 1e-5 else 1)" \
  && ok "sweep --vary altitude: 400 km is compare of the file at 400 km, the slew's 120 s held" "issue 28 item 4" \
  || bad "altitude sweep" "issue 28" "sweep $got compare $want"
"$S" sweep cases/boom.ini --vary hinge_offset=-1:1:2 -j 1 2>/dev/null | grep -q "^-1	-	-	-	-	physical:hinge_offset	-	-$" \
  && ok "a point that is not physical: status physical:KEY" "issue 28 item 4" || bad "unphysical point" "issue 28" "no status"
"$S" sweep cases/boom.ini --vary m1=4kg:6kg:2 --format text -j 1 2>/dev/null | head -1 | grep -q "^m1\[kg\] .*psi_max .*status  *psi_max_deg  tip_max_m$" \
  && ok "sweep --format text: aligned columns with units" "issue 28 item 4" || bad "text sweep" "issue 28" "header"
expect_error "EI of a [spacecraft] case" "sweep: --vary: EI needs a [physical] case" sweep cases/case1.ini --vary EI=1:2:2
# units out (issue 28 item 2): frequencies of a [physical] case in rad/s and Hz, from Omega = sqrt(mu/R^3) by hand
"$S" frequencies cases/boom.ini --format json 2>/dev/null | "$PY" -c '
import json, math, sys
d = json.load(sys.stdin); p = d["physical"]
Om = math.sqrt(3.986004418e14 / (6378137.0 + 700e3) ** 3)
assert abs(p["omega_v_hz"] / (d["omega_v"] * Om / (2 * math.pi)) - 1) < 1e-12 and abs(p["omega_p_rad_s"] / (d["omega_p"] * Om) - 1) < 1e-12
assert abs(p["period_v_s"] * p["omega_v_hz"] - 1) < 1e-12 and abs(p["tip_e_m"] - 6 * d["u_e"]) < 1e-15' \
  && ok "frequencies --format json: omega_v_hz = omega_v* Omega / 2 pi, Omega = sqrt(mu/R^3) by hand" "issue 28 item 2" \
  || bad "frequencies physical" "issue 28 item 2" "json"
# --to as a time for a [physical] case: 10 min = 600 s = theta 600 Omega, Omega by hand; not for a [spacecraft] case
"$S" integrate cases/boom.ini --to "10 min" --points 2 2>/dev/null | tail -1 | "$PY" -c '
import math, sys
r = sys.stdin.read().split()
Om = math.sqrt(3.986004418e14 / (6378137.0 + 700e3) ** 3)
assert abs(float(r[0]) / (600 * Om) - 1) < 1e-12 and float(r[5]) == 600, r' \
  && [ "$("$S" integrate cases/boom.ini --to 600s --points 2 2>/dev/null | md5sum)" = "$("$S" integrate cases/boom.ini --to "10 min" --points 2 2>/dev/null | md5sum)" ] \
  && ! "$S" integrate cases/case1.ini --to 600s --points 2 >/dev/null 2>&1 \
  && ! "$S" integrate cases/boom.ini --to 1e9s --points 2 >/dev/null 2>&1 \
  && ok "--to 10 min = --to 600s = theta 600 Omega (Omega by hand); refused for a [spacecraft] case and past 1000 pi" "issue 28 item 1" \
  || bad "--to a time" "issue 28 item 1" "integrate --to 10 min"
a=$("$S" frequencies cases/boom.ini --units nondim); b=$("$S" frequencies cases/boom.ini)
[ "$a" = "$(echo "$b" | grep -v '^  physical (Omega')" ] && echo "$b" | grep -q "omega_v\* = 11.05 rad/s = 1.75867 Hz" \
  && ok "frequencies: the physical line (rad/s, Hz); --units nondim drops it, nothing else" "issue 28 item 2" || bad "units nondim" "issue 28" "$b"
