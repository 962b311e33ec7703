#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# issue 30.6: solve --format cheb, the corrected closed form's slow functions as
# Chebyshev coefficients (gsl_cheb).  Two routes: scripts/cheb_eval.py evaluates the
# printed coefficients by Clenshaw's recurrence, analytic by Horner on the monomial
# coefficients; they agree within the bound the printed decimals give (and, at 10
# decimals, within 1e-9: the series is the polynomial, not an approximation of it);
# a misread a_0 (GSL's c_0, not halved) is caught; without a slow form: refused.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 10
PY=/usr/bin/python3
D="$(dirname "$0")/../scripts"
for k in 1 4 6 8; do
  "$S" solve cases/case$k.ini --model derived --form improved --format cheb > "$T/c$k.tsv" 2>/dev/null
  "$S" analytic cases/case$k.ini --model derived --form improved --to slew --points 301 > "$T/a$k.tsv" 2>/dev/null
  if r=$("$PY" "$D/cheb_eval.py" "$T/c$k.tsv" "$T/a$k.tsv"); then
    ok "case$k: the printed Chebyshev coefficients (6 decimals) give analytic's psi, u within the printing bound (worst, bound: $r)" "issue 30.6"
  else bad "case$k: cheb vs analytic" "issue 30.6" "worst, bound: $r"; fi
done
# the consistent form: its fast terms (rows B_mj, D_mj) are part of the printed form (issue 27)
for k in 6 8; do
  "$S" solve cases/case$k.ini --model consistent --form improved --format cheb > "$T/cc$k.tsv" 2>/dev/null
  "$S" analytic cases/case$k.ini --model consistent --form improved --to slew --points 301 > "$T/ac$k.tsv" 2>/dev/null
  if grep -q '^B_p2' "$T/cc$k.tsv" && r=$("$PY" "$D/cheb_eval.py" "$T/cc$k.tsv" "$T/ac$k.tsv"); then
    ok "case$k consistent: the printed coefficients with the fast terms give analytic within the printing bound (worst, bound: $r)" "issue 27"
  else bad "case$k consistent: cheb vs analytic" "issue 27" "worst, bound: ${r:-no B_p2 row}"; fi
done
"$S" solve cases/case1.ini --model derived --form improved --format cheb --digits 10 > "$T/c10.tsv" 2>/dev/null
if r=$("$PY" "$D/cheb_eval.py" "$T/c10.tsv" "$T/a1.tsv") && "$PY" -c "import sys; w,b=map(float,sys.argv[1].split()); sys.exit(not (w < 1e-9 and b < 1e-8))" "$r"; then
  ok "case1 --digits 10: within 1e-9 of analytic (worst, bound: $r): the series is exact" "issue 30.6"
else bad "case1 --digits 10" "issue 30.6" "worst, bound: $r (want worst < 1e-9)"; fi
if r=$("$PY" "$D/cheb_eval.py" "$T/c1.tsv" "$T/a1.tsv" --mutant); then
  bad "a_0 read as GSL's c_0: not caught" "issue 30.6" "worst, bound: $r"
else ok "a_0 read as GSL's c_0 (twice a_0): caught (worst, bound: $r)" "issue 30.6"; fi
if cmp -s "$T/c1.tsv" <("$S" solve cases/case1.ini --model derived --form improved --format cheb 2>/dev/null) \
   && ! grep -v '^#' "$T"/c*.tsv | grep -qiw 'nan\|inf'; then
  ok "same input, same bytes; no NaN or inf" "brief"
else bad "cheb output" "brief" "not reproducible or a NaN/inf printed"; fi
expect_error "--format cheb without --form improved" "solve: --format cheb" solve cases/case1.ini --format cheb
