#!/bin/bash
# cli_warmup.sh SLEWVOP -- the warm-up command: help, formats, errors, determinism.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
PY=$(command -v python3 || echo /usr/bin/python3)
"$S" warmup --help > "$T/h"; rc=$?
[ $rc = 0 ] && grep -q '^usage: slewvop warmup' "$T/h" && ok "warmup --help" "issue 13" || bad "warmup --help" "issue 13" "rc=$rc"
"$S" warmup > "$T/a.tsv"; "$S" warmup > "$T/b.tsv"
n=$(grep -vc '^#' "$T/a.tsv")
head -1 "$T/a.tsv" | grep -q '^# theta x_numerical x_generating x_method x_averaged envelope_method envelope_averaged$' && [ "$n" = 801 ] \
    && ok "warmup tsv: header and 801 rows" "issue 13" || bad "warmup tsv" "issue 13" "$n rows, $(head -1 "$T/a.tsv")"
cmp -s "$T/a.tsv" "$T/b.tsv" && ok "warmup: same input, same bytes" "determinism" || bad "warmup determinism" "determinism" "differ"
"$S" warmup --format json --points 201 > "$T/w.json"
if "$PY" - "$T/w.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
r = d["rates"]
assert abs(r["da"] - r["da_closed"]) < 1e-12 and abs(r["dgamma"] - r["dgamma_closed"]) < 1e-12, r
assert [w["periods"] for w in d["windows"]] == [0.04, 0.25, 0.5, 1]
m = d["max_error"]
assert m["averaged"] < m["method"] < m["generating"], m
PYEOF
then ok "warmup json: rates = closed form; averaging beats the (51)-form, which beats the generating solution" "issue 13"
else bad "warmup json" "issue 13" "python check failed"; fi
expect_error "warmup --format paper" "warmup: --format" warmup --format paper
expect_error "warmup --to -1" "warmup: --to: '-1' is not a number" warmup --to -1
expect_error "warmup with a case file" "warmup: unexpected argument" warmup cases/case1.ini
"$S" warmup --to 1 --points 2 | tail -1 | grep -q '^1	' && ok "warmup --to 1 ends at theta = 1" "issue 13" || bad "warmup --to" "issue 13" "$("$S" warmup --to 1 --points 2 | tail -1)"
