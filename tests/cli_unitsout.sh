#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_unitsout.sh SLEWVOP -- units out (issue 28 item 2): a [physical] case's
# results in s, Hz, rad/s, deg and m beside the nondimensional ones, in
# solve, integrate, analytic, compare and the warnings.  Every physical
# value is checked against its own conversion here: the orbit rate from the
# altitude by hand (Omega = sqrt(mu/R^3), WGS 84), Hz = rad/s / 2 pi, tip =
# l u with l = 6 m read off the case file, deg = rad 180/pi.  --units nondim
# gives the nondimensional output alone; a [spacecraft] case is unchanged.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
PY=/usr/bin/python3
plan 26
B=cases/boom.ini   # l = 6 m, 700 km, a slew of 120 s
OM='import math; Om = math.sqrt(3.986004418e14 / (6378137.0 + 700e3) ** 3); l = 6.0'
# solve --format json: "physical" against the nondimensional keys
"$S" solve $B --format json 2>/dev/null | "$PY" -c "$OM"'
import json, math, sys
d = json.load(sys.stdin); p = d["physical"]; r = lambda a, b: abs(a / b - 1) < 1e-12
assert r(p["Omega_rad_s"], Om) and p["l_m"] == l
assert abs(p["delta_theta_s"] - 120) < 1e-9 and r(p["delta_theta_s"], d["inputs"]["delta_theta"] / Om)
for ph in ("during", "after"):
    q, L = p[ph], d[ph]
    assert r(q["omega_v_hz"], L["omega_v"] * Om / (2 * math.pi)) and r(q["omega_p_rad_s"], L["omega_p"] * Om)
    assert r(q["omega_v_rad_s"] / q["omega_v_hz"], 2 * math.pi) and r(q["omega_p_hz"], L["omega_p"] * Om / (2 * math.pi))
assert r(p["during"]["psi_const_deg"], math.degrees(d["during"]["psi_const"]))
assert r(p["during"]["tip_const_m"], l * d["during"]["u_const"])
a = d["after"]
assert r(p["after"]["psi_const_deg"], math.degrees(a["psi0"] + a["A13"])) and r(p["after"]["tip_const_m"], l * a["A23"])
assert r(p["after"]["A_p_deg"], math.degrees(a["A_p"])) and r(p["after"]["tip_amplitude_m"], l * a["A_v"])' \
  && ok "solve json: physical (Hz = omega Omega/2 pi, Omega by hand; tip = l u; deg; 120 s)" "issue 28 item 2" \
  || bad "solve json physical" "issue 28 item 2" "a conversion"
# solve text: the block after the closed form, its numbers those of the JSON
txt=$("$S" solve $B --digits 9 2>/dev/null)
hz=$("$S" solve $B --format json 2>/dev/null | "$PY" -c 'import json,sys; print("%.6g" % json.load(sys.stdin)["physical"]["after"]["omega_v_hz"])')
echo "$txt" | grep -q "^In physical units (Omega = .* rad/s.*l = 6 m): the slew takes 120 s$" \
  && echo "$txt" | grep -q "^  after the slew: .*omega_v\* = 11.05 rad/s = $hz Hz; .* tip amplitude .* m$" \
  && ok "solve: the physical block (120 s, omega_v* = 11.05 rad/s = $hz Hz, tip amplitude in m)" "issue 28 item 2" \
  || bad "solve text physical" "issue 28 item 2" "$(echo "$txt" | tail -3)"
# --units nondim: the nondimensional output alone, in every layout
for f in paper tex; do
    a=$("$S" solve $B --format $f --digits 9 --units nondim 2>&1); b=$("$S" solve $B --format $f --digits 9 2>/dev/null)
    n=$(echo "$a" | wc -l)
    [ "$a" = "$(echo "$b" | head -n "$n")" ] && [ "$(echo "$b" | wc -l)" = $((n + 3)) ] \
      && ! echo "$a" | grep -q "physical units" \
      && ok "solve --format $f --units nondim: the same lines without the 3 of physical units" "issue 28 item 2" \
      || bad "solve $f nondim" "issue 28 item 2" "$(diff <(echo "$a") <(echo "$b") | head -3)"
done
"$S" solve $B --format json --units nondim > "$T/a.json" 2>/dev/null; "$S" solve $B --format json > "$T/b.json" 2>/dev/null
"$PY" -c 'import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
assert "physical" not in a and "physical" in b; del b["physical"]; assert a == b' "$T/a.json" "$T/b.json" \
  && ok "solve json --units nondim: the object without its \"physical\" key" "issue 28 item 2" || bad "solve json nondim" "issue 28" "keys"
# integrate and analytic: five columns appended, each its conversion
for cmd in integrate analytic; do
    "$S" $cmd $B --points 41 2>/dev/null > "$T/p.tsv"; "$S" $cmd $B --points 41 --units nondim 2>/dev/null > "$T/n.tsv"
    "$PY" -c "$OM"'
import math, sys
rows = [l.split("\t") for l in open(sys.argv[1]).read().splitlines()]
assert rows[0] == ["# theta psi dpsi u du t_s psi_deg dpsi_deg_s tip_m dtip_m_s"]
nd = open(sys.argv[2]).read().splitlines()
assert nd[0] == "# theta psi dpsi u du" and len(nd) == len(rows) == 42
for row, n in zip(rows[1:], nd[1:]):
    assert "\t".join(row[:5]) == n
    th, psi, dpsi, u, du, t, pd, dpd, tip, dtip = map(float, row)
    c = lambda a, b: abs(a - b) <= 1e-12 * max(abs(b), 1e-300)
    assert c(t, th / Om) and c(pd, math.degrees(psi)) and c(dpd, math.degrees(dpsi) * Om)
    assert c(tip, l * u) and c(dtip, l * du * Om)
assert abs(float(rows[-1][5]) - (math.pi / 6) / Om) < 1e-9' "$T/p.tsv" "$T/n.tsv" \
      && ok "$cmd: t_s psi_deg dpsi_deg_s tip_m dtip_m_s appended (theta/Omega, deg, l u); nondim the first five" "issue 28 item 2" \
      || bad "$cmd physical columns" "issue 28 item 2" "$(head -2 "$T/p.tsv")"
done
"$S" integrate $B --model consistent --modes 2 --points 5 2>/dev/null | head -1 | grep -qx "# theta psi dpsi u1 du1 u2 du2 t_s psi_deg dpsi_deg_s" \
  && ok "integrate --modes 2: t_s psi_deg dpsi_deg_s (the modal u_j are no tip deflection)" "physout.h" || bad "modes 2 header" "physout.h" "header"
# compare: JSON "physical", the text table before the verdict, TSV columns
"$S" compare $B --format json 2>/dev/null | "$PY" -c "$OM"'
import json, math, sys
d = json.load(sys.stdin); p = d["physical"]; r = lambda a, b: abs(a / b - 1) < 2e-6   # %.6e of both sides
assert abs(p["end_s"] / (d["end"] / Om) - 1) < 1e-12
for ph, q in (("psi_deg", d["psi"]), ("tip_m", d["u"])):
    f = (lambda x: math.degrees(x)) if ph == "psi_deg" else (lambda x: l * x)
    for k in ("max", "rms", "max_during", "max_after", "amplitude"):
        assert r(p[ph][k], f(q[k])) and r(p["linear"][ph][k], f(d["linear"][ph[:3] if ph == "psi_deg" else "u"][k]))
assert list(d)[-1] == "verdict" and list(d)[-2] == "physical"' \
  && ok "compare json: physical errors in deg and m (l u), end in s; the verdict last" "issue 28 item 2" \
  || bad "compare json physical" "issue 28 item 2" "a conversion"
txt=$("$S" compare $B 2>/dev/null); nd=$("$S" compare $B --units nondim 2>/dev/null)
echo "$txt" | tail -1 | grep -q "^verdict: " && echo "$txt" | grep -q "^tip (51-52) m  " \
  && [ "$(echo "$txt" | grep -v -e "^in physical units" -e "^psi (51-52) deg" -e "^tip (51-52) m" -e "^psi (40) deg" \
         -e "^tip (40) m" -e "^ \{20,\}max  *rms  *max_during  *max_after  *amplitude$")" = "$nd" ] \
  && ok "compare text: 6 lines in deg and m before the verdict; --units nondim without them" "issue 28 item 2" \
  || bad "compare text physical" "issue 28 item 2" "$(diff <(echo "$txt") <(echo "$nd") | head -4)"
"$S" compare $B --format tsv --points 3000 2>/dev/null > "$T/p.tsv"; "$S" compare $B --format tsv --points 3000 --units nondim 2>/dev/null > "$T/n.tsv"
"$PY" -c "$OM"'
import math, sys
rows = [l.split("\t") for l in open(sys.argv[1]).read().splitlines()]; nd = open(sys.argv[2]).read().splitlines()
assert rows[0][0].split() == "# theta psi_num psi_ana psi_lin u_num u_ana u_lin t_s psi_num_deg psi_ana_deg psi_lin_deg tip_num_m tip_ana_m tip_lin_m".split()
assert nd[0] == "# theta psi_num psi_ana psi_lin u_num u_ana u_lin" and len(nd) == len(rows)
for row, n in zip(rows[1:], nd[1:]):
    v = list(map(float, row)); assert "\t".join(row[:7]) == n
    c = lambda a, b: abs(a - b) <= 1e-12 * max(abs(b), 1e-300)
    assert c(v[7], v[0] / Om) and all(c(v[8 + i], math.degrees(v[1 + i])) and c(v[11 + i], l * v[4 + i]) for i in range(3))' "$T/p.tsv" "$T/n.tsv" \
  && ok "compare tsv: 7 columns in s, deg and m after the seven" "issue 28 item 2" || bad "compare tsv physical" "issue 28 item 2" "$(head -1 "$T/p.tsv")"
# the warnings: a frequency quoted in Hz too (the boom at EI = 5 N m^2, a 1.2 deg slew: omega_5 near omega_v)
sed 's/^delta_theta = .*/delta_theta = 1.2 deg/' tests/data/boom_resonant.ini > "$T/res.ini"
w=$("$S" solve "$T/res.ini" 2>&1 >/dev/null | grep "near resonance"); wn=$("$S" solve "$T/res.ini" --units nondim 2>&1 >/dev/null | grep "near resonance")
"$S" solve "$T/res.ini" --format json 2>/dev/null | "$PY" -c "$OM"'
import json, math, re, sys
d = json.load(sys.stdin)["during"]; w = sys.argv[1]
m = re.search(r"omega_(\d) = (\S+) \((\S+) Hz\) is within .* of omega_v = (\S+) \((\S+) Hz\)", w)
f = [x for x in d["forcing"] if x["i"] == int(m.group(1))][0]
assert abs(float(m.group(3)) / (f["omega"] * Om / (2 * math.pi)) - 1) < 1e-5
assert abs(float(m.group(5)) / (d["omega_v"] * Om / (2 * math.pi)) - 1) < 1e-5' "$w" \
  && [ "$(echo "$w" | sed 's/ ([^ ]* Hz)//g')" = "$wn" ] \
  && ok "warning near resonance: omega_i and omega_v in Hz too (omega Omega/2 pi); --units nondim as before" "issue 28 item 2" \
  || bad "warning Hz" "issue 28 item 2" "$w / $wn"
w=$("$S" compare "$T/res.ini" --points 100 2>&1 >/dev/null | grep "too coarse")
echo "$w" | grep -q "fastest component (omega = [0-9.]* ([0-9.]* Hz)); [0-9]* would resolve it" \
  && ok "compare --points too coarse: the fastest frequency in Hz too" "issue 28 item 2" || bad "coarse Hz" "issue 28 item 2" "$w"
# a [spacecraft] case: no physical value, --units nondim changes nothing
for c in "solve" "analytic --points 5" "integrate --points 5" "compare --format json"; do
    set -- $c; cmd=$1; shift
    a=$("$S" $cmd cases/case1.ini "$@" 2>&1); b=$("$S" $cmd cases/case1.ini "$@" --units nondim 2>&1)
    [ -n "$a" ] && [ "$a" = "$b" ] && ! echo "$a" | grep -q -e "_deg" -e "physical" || { bad "$cmd case1" "issue 28 item 2" "differs"; continue; }
done
a=$("$S" analytic cases/case1.ini --points 3 | head -1)
[ "$a" = "# theta psi dpsi u du" ] && ok "[spacecraft] case1: solve/analytic/integrate/compare the same with and without --units nondim" "issue 28 item 2" \
  || bad "case1 header" "issue 28" "$a"
# no false zero (issue 28 item 3): a [physical] case's default decimals print no nonzero number as 0 and drop
# no term: the same terms, groups and phases as at --digits 12, every number of them nonzero
skel() { "$S" solve "$1" --ascii "${@:2}" 2>/dev/null | grep -E "^(psi|u) =" | sed -E 's/[0-9]+\.[0-9]+/N/g'; }
for c in cases/boom.ini tests/data/boom_resonant.ini cases/physical.ini; do
    zeros=$("$S" solve "$c" --ascii 2>/dev/null | grep -E "^(psi|u) =" | grep -oE "[0-9]+\.[0-9]+" | awk '$1 == 0' | wc -l)
    [ -n "$(skel "$c")" ] && [ "$(skel "$c")" = "$(skel "$c" --digits 12)" ] && [ "$zeros" = 0 ] \
      && ok "solve $c: no number printed as 0, no term dropped (the terms of --digits 12)" "issue 28 item 3" \
      || bad "false zero $c" "issue 28 item 3" "zeros=$zeros $(diff <(skel "$c") <(skel "$c" --digits 12) | head -3)"
done
# the rule matters: at the decimals of the 0.5 % rule alone (9; --units nondim keeps them) the boom's
# vibration rate dA_v = 2.2e-10 is dropped, and the default says 10 decimals
[ "$(skel $B --digits 9)" != "$(skel $B --digits 12)" ] && [ "$(skel $B --units nondim)" = "$(skel $B --digits 9)" ] \
  && "$S" solve $B 2>/dev/null | grep -q "^(closed form printed with 10 decimals; solve --digits)$" \
  && ok "boom.ini: 9 decimals drop a term; the physical default prints 10, --units nondim keeps 9" "issue 28 item 3" \
  || bad "false zero rule" "issue 28 item 3" "$("$S" solve $B 2>/dev/null | grep decimals)"
# an explicit --digits that prints a nonzero number as 0 says so (9 decimals drop the boom's dA_v =
# 2.2e-10, in psi and u, as above; 10, the physical default, none); --units nondim keeps today's silence
w9=$("$S" solve $B --digits 9 2>&1 >/dev/null); w10=$("$S" solve $B --digits 10 2>&1 >/dev/null)
wn=$("$S" solve $B --digits 9 --units nondim 2>&1 >/dev/null)
[ "$w9" = "slewvop: warning: $B: 2 nonzero numbers of the closed form print as 0 at 9 decimals (--format json has every digit)" ] \
  && [ -z "$w10" ] && [ -z "$wn" ] \
  && ok "solve --digits 9: a warning names the 2 numbers printed as 0; --digits 10 and --units nondim none" "issue 28 item 3; brief: no silent wrong number" \
  || bad "--digits false zero warning" "issue 28 item 3" "9: '$w9' 10: '$w10' nondim: '$wn'"
# design's scan warning: its step and the vibration period in s too (20 to 80 s in 13 rows: 5 s steps)
w=$("$S" design $B --tip-max 1e-6 --from 20 --to 80 --points 13 2>&1 >/dev/null | grep "the scan steps")
echo "$w" | "$PY" -c "$OM"'
import re, sys
m = re.search(r"steps (\S+) rad of theta \((\S+) s\), over a quarter of the vibration period \((\S+) = (\S+) s\)", sys.stdin.read())
st, st_s, p, p_s = map(float, m.groups())
assert abs(st_s / 5 - 1) < 2e-3 and abs(st_s / (st / Om) - 1) < 2e-3 and abs(p_s / (p / Om) - 1) < 2e-3' \
  && ok "design: the scan's step (5 s) and the vibration period in s too (theta / Omega)" "issue 28 item 2" || bad "design warning s" "issue 28 item 2" "$w"
# sweep (TSV, JSON, text): psi_max_deg tip_max_m after the existing columns, each its conversion of the
# row's psi_max (deg) and u_max (l u); --units nondim the rows without them
"$S" sweep $B --vary EI=3000:9000:3 2>/dev/null > "$T/p.tsv"; "$S" sweep $B --vary EI=3000:9000:3 --units nondim 2>/dev/null > "$T/n.tsv"
"$PY" -c "$OM"'
import math, sys
rows = [x.split("\t") for x in open(sys.argv[1]).read().splitlines()]; nd = open(sys.argv[2]).read().splitlines()
assert rows[0] == ["# EI[N*m^2] psi_max psi_rel u_max u_rel status psi_max_deg tip_max_m"]
assert nd[0] == "# EI[N*m^2] psi_max psi_rel u_max u_rel status" and len(nd) == len(rows) == 4
r = lambda a, b: abs(a / b - 1) < 2e-6   # %.6e of both sides
for row, n in zip(rows[1:], nd[1:]):
    assert "\t".join(row[:6]) == n and row[5] == "ok" and len(row) == 8
    assert r(float(row[6]), math.degrees(float(row[1]))) and r(float(row[7]), l * float(row[3]))' "$T/p.tsv" "$T/n.tsv" \
  && ok "sweep tsv: psi_max_deg = psi_max 180/pi, tip_max_m = 6 m u_max after status; nondim the six columns" "issue 28 item 2" \
  || bad "sweep tsv physical" "issue 28 item 2" "$(head -2 "$T/p.tsv")"
"$S" sweep $B --vary EI=3000:9000:3 --format json 2>/dev/null > "$T/p.json"; "$S" sweep $B --vary EI=3000:9000:3 --format json --units nondim 2>/dev/null > "$T/n.json"
"$S" sweep $B --vary beam_length=6:8:2 2>/dev/null > "$T/l.tsv"
"$PY" -c "$OM"'
import json, math, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2])); r = lambda x, y: abs(x / y - 1) < 2e-6
assert len(a["rows"]) == 3
for p, n in zip(a["rows"], b["rows"]):
    assert list(p)[-2:] == ["psi_max_deg", "tip_max_m"] and "psi_max_deg" not in n
    assert r(p["psi_max_deg"], math.degrees(p["psi_max"])) and r(p["tip_max_m"], l * p["u_max"])
    del p["psi_max_deg"], p["tip_max_m"]; assert p == n
assert {k: v for k, v in a.items() if k != "rows"} == {k: v for k, v in b.items() if k != "rows"}
# a varied beam length: the tip is the row'"'"'s own l u (6 m, then 8 m)
rows = [x.split("\t") for x in open(sys.argv[3]).read().splitlines()[1:]]
assert [float(x[0]) for x in rows] == [6.0, 8.0]
for x in rows:
    assert x[5] == "ok" and r(float(x[7]), float(x[0]) * float(x[3])) and r(float(x[6]), math.degrees(float(x[1])))' \
  "$T/p.json" "$T/n.json" "$T/l.tsv" \
  && ok "sweep json: psi_max_deg, tip_max_m keys (deg, l u); nondim the same rows without them; --vary beam_length: tip = the row's l u" "issue 28 item 2" \
  || bad "sweep json physical" "issue 28 item 2" "$(head -c 300 "$T/p.json")"
txt=$("$S" sweep $B --vary EI=3000:9000:3 --format text 2>/dev/null); nd=$("$S" sweep $B --vary EI=3000:9000:3 --format text --units nondim 2>/dev/null)
echo "$txt" | head -1 | grep -q " status  *psi_max_deg  tip_max_m$" \
  && [ "$(echo "$txt" | sed -E 's/ +[^ ]+ +[^ ]+$//')" = "$(echo "$nd" | sed -E 's/ +$//')" ] \
  && echo "$txt" | "$PY" -c "$OM"'
import math, sys
for x in sys.stdin.read().splitlines()[1:]:
    f = x.split(); assert abs(float(f[6]) / math.degrees(float(f[1])) - 1) < 2e-4 and abs(float(f[7]) / (l * float(f[3])) - 1) < 2e-4' \
  && ok "sweep text: psi_max_deg tip_max_m columns after status (deg, l u); nondim the columns before them" "issue 28 item 2" \
  || bad "sweep text physical" "issue 28 item 2" "$(echo "$txt" | head -2)"
# budget: the hand-over rows in deg, deg/s, m, m/s and the after-slew errors in deg and m
"$S" budget $B --format json 2>/dev/null > "$T/p.json"; "$S" budget $B --format json --units nondim 2>/dev/null > "$T/n.json"
"$PY" -c "$OM"'
import json, math, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2])); r = lambda x, y: abs(x / y - 1) < 2e-6
p = a.pop("physical"); assert a == b and list(b)[-1] == "gyro"
for v in ("paper", "linear", "fg", "alpha29", "full"):
    q, h = p["handover"][v], a["handover"][v]
    assert r(q["psi_deg"], math.degrees(h["psi"])) and r(q["dpsi_deg_s"], math.degrees(h["dpsi"]) * Om)
    assert r(q["tip_m"], l * h["u"]) and r(q["dtip_m_s"], l * h["du"] * Om)
for v in ("closed", "exact", "improved", "improved_exact", "linear"):
    assert r(p["after"][v]["psi_deg"], math.degrees(a["after"][v]["psi"])) and r(p["after"][v]["tip_m"], l * a["after"][v]["u"])' \
  "$T/p.json" "$T/n.json" \
  && ok "budget json: physical handover {psi_deg, dpsi_deg_s, tip_m, dtip_m_s}, after {psi_deg, tip_m}; nondim without it" "issue 28 item 2" \
  || bad "budget json physical" "issue 28 item 2" "a conversion"
txt=$("$S" budget $B 2>/dev/null); nd=$("$S" budget $B --units nondim 2>/dev/null); n=$(echo "$nd" | wc -l)
[ "$(echo "$txt" | head -n "$n")" = "$nd" ] && [ "$(echo "$txt" | wc -l)" = $((n + 15)) ] \
  && echo "$txt" | sed -n "$((n + 1))p" | grep -qx "in physical units (tip deflection l u, l = 6 m):" \
  && echo "$txt" | tail -n 15 | "$PY" -c "$OM"'
import math, sys
t = sys.stdin.read().splitlines(); nd = open(sys.argv[1]).read().splitlines()
h = {x.split()[0]: list(map(float, x.split()[1:])) for x in nd[3:8]}; hp = {x.split()[0]: list(map(float, x.split()[1:])) for x in t[3:8]}
f = [math.degrees, lambda x: math.degrees(x) * Om, lambda x: l * x, lambda x: l * x * Om]
for k in h:
    assert all(abs(hp[k][i] / f[i](h[k][i]) - 1) < 2e-3 for i in range(4))   # %.3e of both sides
a = {x.split()[0]: list(map(float, x.split()[1:])) for x in nd[11:16]}; ap = {x.split()[0]: list(map(float, x.split()[1:])) for x in t[10:15]}
assert len(a) == len(ap) == 5 and all(abs(ap[k][0] / math.degrees(a[k][0]) - 1) < 2e-3 and abs(ap[k][1] / (l * a[k][1]) - 1) < 2e-3 for k in a)' \
  <(echo "$nd") \
  && ok "budget text: the block in physical units after the rest (deg, deg/s, m, m/s); nondim the lines before it" "issue 28 item 2" \
  || bad "budget text physical" "issue 28 item 2" "$(echo "$txt" | tail -n 15 | head -3)"
# a [spacecraft] case: sweep and budget the same with and without --units nondim, no physical value
a=$("$S" sweep cases/case1.ini --vary r_v=60:120:2 --format json 2>&1; "$S" budget cases/case1.ini --format json 2>&1)
b=$("$S" sweep cases/case1.ini --vary r_v=60:120:2 --format json --units nondim 2>&1; "$S" budget cases/case1.ini --format json --units nondim 2>&1)
[ -n "$a" ] && [ "$a" = "$b" ] && ! echo "$a" | grep -q -e "_deg" -e "physical" \
  && ok "[spacecraft] case1: sweep and budget the same with and without --units nondim" "issue 28 item 2" || bad "case1 sweep budget" "issue 28 item 2" "differs"
