#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_params.sh SLEWVOP -- `params` and [physical] case files (issue 11 section 5).
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 14
PY=$(command -v python3 || echo /usr/bin/python3)
"$S" params --help | grep -q "usage: slewvop params" && ok "params --help" "brief" || bad "params --help" "brief" "no usage"
"$S" --help | grep -q "^  params CASE.ini" && ok "params in the command list" "brief" || bad "params list" "brief" "missing"
out=$("$S" params cases/physical.ini)
echo "$out" | grep -q "tip deflection = l u = 6 m x u" && ok "params: what u means (tip deflection = l u)" "issue 11 section 5" || bad "params u" "issue 11" "$out"
echo "$out" | grep -q "period 5676.97" && ok "params: orbit period at 500 km" "Kepler" || bad "params period" "issue 11" "$out"
echo "$out" | grep -q "^  epsilon = m1/m0              0.02$" && ok "params: epsilon = m1/m0" "definition after (13)" || bad "params eps" "issue 11" "$out"
"$S" params cases/physical.ini --format json > "$T/p.json"
if "$PY" - "$T/p.json" <<'PYEOF'
import json, math, sys
d = json.load(open(sys.argv[1]))
n, p, o = d["nondimensional"], d["physical"], d["orbit"]
assert abs(n["epsilon"] - p["m1"] / p["m0"]) < 1e-15
assert abs(n["length_ratio"] - p["beam_length"] / p["hinge_offset"]) < 1e-15
assert abs(n["J03"] - p["J03"] / (p["m0"] * p["hinge_offset"] ** 2)) < 1e-15
R = p["R_earth"] + 1e3 * p["altitude"]
Om = math.sqrt(p["mu"] / R ** 3)
w1 = d["beam"]["lambda1"] ** 2 * math.sqrt(p["EI"] / (p["m1"] / p["beam_length"] * p["beam_length"] ** 4))
assert abs(n["r_v"] / (w1 / Om) - 1) < 1e-12, (n["r_v"], w1 / Om)
assert abs(o["period"] - 2 * math.pi / Om) < 1e-9
assert abs(math.cos(d["beam"]["lambda1"]) * math.cosh(d["beam"]["lambda1"]) + 1) < 1e-12
assert d["beam"]["tip_deflection_per_u"] == p["beam_length"]
PYEOF
then ok "params --format json: epsilon, eps_l, J~03, r_v, period recomputed from the physical values" "issue 11 section 5"
else bad "params json" "issue 11 section 5" "python check failed"; fi
"$S" params cases/case1.ini --format json | "$PY" -c 'import json,sys; d=json.load(sys.stdin); assert d["physical"] is None and d["nondimensional"]["r_v"] == 60' \
  && ok "params of a [spacecraft] case: physical null" "issue 11" || bad "params case1 json" "issue 11" "failed"
# a [physical] case solves like its nondimensional twin (r_v put in by hand)
rv=$("$S" params cases/physical.ini --format json | "$PY" -c 'import json,sys; print("%.17g" % json.load(sys.stdin)["nondimensional"]["r_v"])')
sed "s/^r_v = 60 .*/r_v = $rv/; s/^title = .*/title = A spacecraft in physical units: Case 1's slew at 500 km/" cases/case1.ini > "$T/twin.ini"
"$S" solve cases/physical.ini --format json --units nondim > "$T/a.json" 2>/dev/null; "$S" solve "$T/twin.ini" --format json > "$T/b.json" 2>/dev/null
if "$PY" - "$T/a.json" "$T/b.json" <<'PYEOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
def walk(x, y, path=""):
    if isinstance(x, dict):
        for k in x: walk(x[k], y[k], path + "." + k)
    elif isinstance(x, list):
        for i, (p, q) in enumerate(zip(x, y)): walk(p, q, path + "[%d]" % i)
    elif isinstance(x, float):
        assert abs(x - y) <= 1e-12 * (1 + abs(y)), (path, x, y)
walk(a, b)
PYEOF
then ok "solve of the [physical] case equals its [spacecraft] twin" "issue 11 section 5 data flow"
else bad "physical twin" "issue 11" "solutions differ"; fi
# errors: one line, no output
sed 's/^m1 = 20 kg/m1 = -20 kg/' cases/physical.ini > "$T/neg.ini"
expect_error "negative mass" "$T/neg.ini:5: m1: mass -20 kg is not positive" params "$T/neg.ini"
expect_error "negative mass (solve)" "$T/neg.ini:5: m1: mass -20 kg is not positive" solve "$T/neg.ini"
sed 's/^EI = .*/EI = 0 N m^2/' cases/physical.ini > "$T/ei.ini"
expect_error "EI = 0" "$T/ei.ini:11: EI: 0 N m^2 is not positive" params "$T/ei.ini"
sed 's/^altitude = .*/altitude = -100 km/' cases/physical.ini > "$T/alt.ini"
expect_error "below the surface" "$T/alt.ini:12: altitude: -100 km is not above the Earth's surface" integrate "$T/alt.ini"
expect_error "params --format" "params: --format: 'tex' is not text or json" params cases/physical.ini --format tex
# determinism
"$S" params cases/physical.ini > "$T/1"; "$S" params cases/physical.ini > "$T/2"
cmp -s "$T/1" "$T/2" && ok "params: same input, same bytes" "brief" || bad "params determinism" "brief" "differ"
