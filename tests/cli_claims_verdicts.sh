#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_claims_verdicts.sh -- the verdicts of the report follow from paper/claims.tsv (issue 20):
# every quoted sentence is in the paper, every row has a rule, and changing a threshold in a
# copy of the file changes the verdict.  Builds the few data files it needs (8 compares, 8 solves).
cd "$(dirname "$0")/.." || exit 1
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. tests/lib.sh
plan 48
PY=$(test -x /usr/bin/python3 && echo /usr/bin/python3 || command -v python3)
V="$PY scripts/claims_verdicts.py"
if [ -f /work/shared/paper.txt ] || [ -f "${PAPER_TXT:-}" ]; then
    P=${PAPER_TXT:-/work/shared/paper.txt}
    out=$($V quotes paper/claims.tsv "$P")
    echo "$out" | grep -q "^\([0-9]*\) of \1 quoted sentences found" && ok "every quoted sentence of paper/claims.tsv is in the paper ($out)" "issue 20 claims" \
        || bad "quoted sentences" "issue 20 claims" "$out"
else
    skip "every quoted sentence of paper/claims.tsv is in the paper" "no paper text (PAPER_TXT)"
fi
n=$(grep -v '^#' paper/claims.tsv | grep -vc '^id	')
[ "$n" -ge 30 ] && ok "paper/claims.tsv has $n claims (at least 30)" "issue 20 claims" || bad "claims count" "issue 20 claims" "$n"
miss=""; for c in 1 2 3 4 5 6 7 8; do grep -q "Case $c" paper/claims.tsv || miss="$miss $c"; done
[ -z "$miss" ] && ok "every case 1-8 has a claim of its own" "issue 20 claims" || bad "a claim of each case" "issue 20 claims" "none for case$miss"
mkdir -p "$T/data/claims"
for k in 1 2 3 4 5 6 7 8; do
    "$S" compare cases/case$k.ini --to twelfth --format json -o "$T/data/claims/cmp_paper_twelfth$k.json" 2>/dev/null
    "$S" solve cases/case$k.ini --format json -o "$T/data/solve$k.json" 2>/dev/null
done
# K5 (issue 30.4) is measured on the numerical response from rest of Case 1 and its variants
"$PY" scripts/claims_response.py slew "$S" "$T/resp" > "$T/data/claims/response.tsv" || bad "claims_response.py slew" "issue 30.4" "$(head -3 "$T/data/claims/response.tsv")"
ids=R1,R2,C2,C8a,C8b,C8d,K2,K5
$V --only $ids tsv paper/claims.tsv "$T" > "$T/v.tsv" || bad "claims_verdicts.py runs" "issue 20" "$(cat "$T/v.tsv")"
want() {  # want ID VERDICT [FILE]
    got=$(awk -F'\t' -v i="$1" '$1 == i {print $3}' "${3:-$T/v.tsv}")
    val=$(awk -F'\t' -v i="$1" '$1 == i {print $2}' "${3:-$T/v.tsv}")
    [ "$got" = "$2" ] && ok "claim $1: $got (measured $val)" "issue 20 verdicts" || bad "claim $1" "issue 20 verdicts" "got '$got' (value $val), want '$2'"
}
# expected from the numbers: R1 Case 6's pitch error 0.23 of the response (> 5 %); R2 u within
# 2 % (0.0085); C8a Case 8's slew is as fast as Case 4's (both 30 deg in 5 deg); C8b 0.042 <= 5 %
want R1 fails; want R2 holds; want C2 holds; want C8a fails; want C8b holds; want C8d holds
want K2 "holds within stated limits"
# K5 (issue 30.4: on the response, no longer on D25 of (31), proportional by construction): halving
# delta_theta (Case 8's slew, near the beam's resonance) multiplies the peak |u| during the slew by
# 5.47 where delta_alpha/delta_theta^2 says 4: |5.47/4 - 1| = 0.37 > 0.2
want K5 fails
# issue 30: the sensitivity -- each verdict with both thresholds halved (column 4) and doubled (5).
# From the numbers: C8b 0.042 holds at 0.05, within limits at 0.025/0.05, holds at 0.1; R1 0.229
# fails at 0.02/0.05 and at 0.04/0.1; R2 0.0085 holds at 0.02, 0.01 and 0.04
sens() {  # sens ID HALF DOUBLE
    got=$(awk -F'\t' -v i="$1" '$1 == i {print $4 "|" $5}' "$T/v.tsv")
    [ "$got" = "$2|$3" ] && ok "claim $1 at x1/2 and x2 of its thresholds: $2, $3" "issue 30.4 sensitivity" || bad "claim $1 sensitivity" "issue 30.4 sensitivity" "got '$got', want '$2|$3'"
}
sens C8b "holds within stated limits" holds; sens R1 fails fails; sens R2 holds holds
# a threshold changed in a copy: the verdict changes with it, and only there
awk -F'\t' 'BEGIN {OFS="\t"} $1 == "R1" {$9 = "0.3"} $1 == "C8b" {$9 = "0.01"; $10 = "0.02"} {print}' paper/claims.tsv > "$T/c2.tsv"
$V --only $ids tsv "$T/c2.tsv" "$T" > "$T/v2.tsv"
want R1 holds "$T/v2.tsv"; want C8b fails "$T/v2.tsv"; want R2 holds "$T/v2.tsv"
awk -F'\t' 'BEGIN {OFS="\t"} $1 == "C8b" {$9 = "0.01"; $10 = "0.05"} {print}' paper/claims.tsv > "$T/c3.tsv"
$V --only $ids tsv "$T/c3.tsv" "$T" > "$T/v3.tsv"
want C8b "holds within stated limits" "$T/v3.tsv"
# the generated LaTeX names the verdicts, and a row without its rule is refused
$V --only $ids tex paper/claims.tsv "$T" > "$T/v.tex"
grep -q '\\@namedef{clv@V@R1}{fails}' "$T/v.tex" && grep -q 'ClaimsFail}{3}' "$T/v.tex" \
    && ok "the LaTeX fragment carries the verdicts and the tally (3 of 8 fail: R1, C8a, K5)" "issue 20" || bad "LaTeX verdicts" "issue 20" "$(grep -c namedef "$T/v.tex")"
grep -q 'ClaimsFlips}{.*5 of the 8 verdicts stay; at half its thresholds 2 claims change verdict (C8b: holds $\\to$ limits, K2: limits $\\to$ holds); at twice its thresholds 2 claims change verdict (K2: limits $\\to$ fails, K5: fails $\\to$ limits)' "$T/v.tex" \
    && grep -q '^C8b & .* & \\textbf{limits}; holds\\\\$' "$T/v.tex" \
    && ok "the LaTeX names the claims that flip (C8b, K2 at half; K2, K5 at twice) and the table's sensitivity column marks it" "issue 30.4 sensitivity" || bad "flips in LaTeX" "issue 30.4" "$(grep -o 'ClaimsFlips}{.*' "$T/v.tex" | cut -c1-300)"
awk -F'\t' 'BEGIN {OFS="\t"} $1 == "R2" {$8 = "about"} {print}' paper/claims.tsv > "$T/c4.tsv"
msg=$($V tsv "$T/c4.tsv" "$T" 2>&1); rc=$?
[ $rc -ne 0 ] && echo "$msg" | grep -q "rule: 'about' is not le or ge" && ok "a claim without a valid rule is refused ($msg)" "issue 20" || bad "bad rule" "issue 20" "rc=$rc $msg"
# issue 30: the kind column (result | data: a sentence that states the case data, counted apart)
awk -F'\t' 'BEGIN {OFS="\t"} $1 == "R2" {$13 = "finding"} {print}' paper/claims.tsv > "$T/c5.tsv"
msg=$($V tsv "$T/c5.tsv" "$T" 2>&1); rc=$?
nd=$(awk -F'\t' '!/^#/ && $13 == "data"' paper/claims.tsv | wc -l)
[ $rc -ne 0 ] && echo "$msg" | grep -q "kind: 'finding' is not result, data or ours" && [ "$nd" -ge 6 ] && grep -q 'ClaimsHoldData}{' "$T/v.tex" \
    && ok "claims of kind data ($nd) counted apart (\\ClaimsHoldData); a kind other than result or data is refused" "issue 30.4" || bad "kind column" "issue 30.4" "rc=$rc $msg, $nd data rows"
# no hand-written verdict word on the paper's claims in the report's text
hits=$(grep -nE '(does not hold|holds with a caveat)' report/verdict.tex report/claims.tex report/abstract.tex)
[ -z "$hits" ] && ok "no hand-written verdict word in the verdict, claims and abstract text" "issue 20" || bad "hand-written verdicts" "issue 20" "$hits"
# issue 26.11: a malformed claims file is refused in one line (exit 1), so that
# make report (which runs claims_verdicts.py tex) fails on it: a duplicate id
# (before: the report said C6 fails while its tally counted C6 holding), a nan
# threshold (before: "fails"), a word (before: a traceback), --only an unknown id
# (before: exit 0)
refused() {  # refused LABEL WANT ARGS...
    local label=$1 want=$2; shift 2
    $V "$@" > "$T/so" 2> "$T/se"; local rc=$?
    [ $rc = 1 ] && [ "$(wc -l < "$T/se")" = 1 ] && grep -q "^claims_verdicts: .*$want" "$T/se" && [ ! -s "$T/so" ] \
        && ok "$label: one line, exit 1" "issue 26.11" || bad "$label" "issue 26.11" "rc $rc: $(head -3 "$T/se")"
}
awk -F'\t' '!/^#/ && $1 == "C6" {print} {print}' paper/claims.tsv > "$T/dup.tsv"
refused "a duplicate claim id" "id: C6 given twice (first at line" --only $ids tsv "$T/dup.tsv" "$T"
awk -F'\t' 'BEGIN {OFS = "\t"} !/^#/ && $1 == "R2" {$9 = "nan"} {print}' paper/claims.tsv > "$T/nan.tsv"
refused "a nan threshold" "holds: 'nan' is not a finite number" --only $ids tsv "$T/nan.tsv" "$T"
awk -F'\t' 'BEGIN {OFS = "\t"} !/^#/ && $1 == "R2" {$9 = "five"} {print}' paper/claims.tsv > "$T/word.tsv"
refused "a non-numeric threshold" "holds: 'five' is not a finite number" --only $ids tsv "$T/word.tsv" "$T"
refused "--only an unknown id" "--only: ZZ9: no such claim" --only R2,ZZ9 tsv paper/claims.tsv "$T"

# ---- issue 30.4: the measures revisited and the new claims.  The data of each, built here from
# the commands the Makefile runs: responses from rest (K3, K5, K11), the after-slew drift of the
# osculating amplitudes (S3), the printed forms of Cases 1-4 against (12)-(15) (P1, P2), random
# spacecraft within the box of the eight cases (Z2), the error budget (H1)
for k in 1 2 3 4 5 6 7 8; do
    "$S" integrate cases/case$k.ini --to orbit --points 2001 -o "$T/data/claims/model_paper$k.tsv"
    "$S" budget cases/case$k.ini --to orbit --format json -o "$T/data/claims/budget$k.json" 2>/dev/null
done
for k in 1 2 3 4; do
    "$S" compare cases/case$k.ini --format tsv --points 1201 -o "$T/data/case$k.tsv" 2>/dev/null
    "$S" compare cases/case$k.ini --format tsv --to orbit --points 4001 -o "$T/data/orbit$k.tsv" 2>/dev/null
    "$S" compare cases/case$k.ini --format json --to orbit -o "$T/data/claims/cmp_paper_orbit$k.json" 2>/dev/null
done
"$PY" scripts/claims_response.py drift "$T" > "$T/data/claims/drift.tsv"
"$PY" scripts/claims_printed.py "$T" > "$T/data/claims/printed.tsv" || bad "claims_printed.py" "issue 30.4" "$(cat "$T/data/claims/printed.tsv")"
"$PY" scripts/claims_random.py "$S" 200 12 "$T/box" --box > "$T/data/claims/random_box.tsv"
ids2=K3,K11,K12,S3,P1,P2,Z2,H1
$V --only $ids2 tsv paper/claims.tsv "$T" > "$T/w.tsv" || bad "claims_verdicts.py, the new measures" "issue 30.4" "$(cat "$T/w.tsv")"
# expected from the numbers: K3 the pitch peak during the slew grows 1.49 times where
# delta_alpha/delta_theta doubles (Case 8's slew): 0.25 > 0.2; K11 the soft beam's peak |u| 5.6 times
# the stiff one's (>= 2); K12 |A15/A14| = 0.103 in Cases 3, 4 (>= 0.1); S3 the largest drift 8e-4
# (<= 0.01); P1 Case 1's printed pitch 0.26 of the response off (12)-(15) over 1/12 orbit, P2 0.16 over
# the orbit; Z2 39 of 200 in the box bad (19.5 %: above 10, within 25); H1 96 % (>= 90)
W="$T/w.tsv"
want K3 fails "$W"; want K11 holds "$W"; want K12 holds "$W"; want S3 holds "$W"; want P1 fails "$W"
want P2 fails "$W"; want Z2 "holds within stated limits" "$W"; want H1 holds "$W"
sensw() {  # sensw ID HALF DOUBLE
    got=$(awk -F'\t' -v i="$1" '$1 == i {print $4 "|" $5}' "$W")
    [ "$got" = "$2|$3" ] && ok "claim $1 at x1/2 and x2 of its thresholds: $2, $3" "issue 30.4 sensitivity" || bad "claim $1 sensitivity" "issue 30.4 sensitivity" "got '$got', want '$2|$3'"
}
sensw Z2 fails holds; sensw K12 holds "holds within stated limits"; sensw H1 holds fails
# a threshold moved across the measured number flips the verdict
awk -F'\t' 'BEGIN {OFS="\t"} $1 == "K3" {$9 = "0.3"} $1 == "Z2" {$9 = "20"} $1 == "H1" {$9 = "97"} $1 == "P1" {$9 = "0.3"} $1 == "S3" {$9 = "0.0005"} $1 == "K11" {$9 = "6"} {print}' paper/claims.tsv > "$T/c6.tsv"
$V --only $ids2 tsv "$T/c6.tsv" "$T" > "$T/w6.tsv"
want K3 holds "$T/w6.tsv"; want Z2 holds "$T/w6.tsv"; want H1 "holds within stated limits" "$T/w6.tsv"; want P1 holds "$T/w6.tsv"
want S3 "holds within stated limits" "$T/w6.tsv"; want K11 "holds within stated limits" "$T/w6.tsv"
# second routes: the variant with Case 8's slew written here by sed, integrated to the slew only,
# gives the peak |u| of response.tsv (another grid: within 1 %); the printed Case 1 after-slew pitch at
# theta = 0.5 by awk from the printed line, -0.0798 + 0.0190 sin(1.4431 t + 1.0589) - 0.0021 sin(66.0603 t - 7.3535)
sed 's/^delta_theta = .*/delta_theta = 5 deg/' cases/case1.ini > "$T/slew8.ini"
p8=$("$S" integrate "$T/slew8.ini" --to slew --points 3001 | awk '!/^#/ {a = $4 < 0 ? -$4 : $4; if (a > m) m = a} END {printf "%.6f", m}')
r8=$(awk '$1 == "slew8" {print $6}' "$T/data/claims/response.tsv")
awk -v a="$p8" -v b="$r8" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 0.01 * b)}' \
    && ok "Case 1 with Case 8's slew: peak |u| during the slew $r8 (response.tsv) = $p8 (sed + integrate --to slew)" "issue 30.4 second route" \
    || bad "response.tsv against integrate" "issue 30.4" "$r8 vs $p8"
want1=$(awk 'BEGIN {t = 0.5; printf "%.9f", -0.0798 + 0.0190 * sin(1.4431 * t + 1.0589) - 0.0021 * sin(66.0603 * t - 7.3535)}')
got1=$(cd scripts && "$PY" -c 'from corrected_section import read_printed; print("%.9f" % read_printed("../paper/case1.printed")("after", "psi", 0.5))')
[ "$want1" = "$got1" ] && ok "the printed Case 1 after-slew pitch at theta 0.5 evaluated as printed: $got1 (awk: $want1)" "issue 30.4 second route" \
    || bad "printed form evaluated" "issue 30.4" "$got1 vs $want1"
# C8c's numbers in a table (Table t:clmeas c): Case 8's pitch error over spans growing from 0, the
# last ratio the claim's own number (both from compare's JSON over 1/12 orbit and one orbit)
"$S" compare cases/case8.ini --format json --to orbit -o "$T/data/claims/cmp_paper_orbit8.json" 2>/dev/null
"$S" compare cases/case8.ini --format tsv --to orbit -o "$T/data/claims/growth8.tsv" 2>/dev/null
"$PY" scripts/claims_tables.py measures "$T/data/claims" > "$T/meas.tex"
$V --only C8c tsv paper/claims.tsv "$T" > "$T/c8c.tsv"
c8=$(awk -F'\t' '$1 == "C8c" {printf "%.2f", $2}' "$T/c8c.tsv")
last=$(grep '^ratio & ' "$T/meas.tex" | sed 's/\\\\$//' | awk -F' & ' '{print $NF}')
[ -n "$c8" ] && [ "$last" = "$c8" ] && grep -q 'label{t:clmeas}' "$T/meas.tex" \
    && ok "C8c's numbers in Table t:clmeas: the last ratio $last is the claim's number ($c8)" "issue 30.4 C8c" \
    || bad "C8c in the table" "issue 30.4" "table '$last', claim '$c8'"
# S3's measure on (52) itself (analytic: constant amplitudes by construction): the split into the two
# modes gives the closed form's A*_p, A*_v (solve JSON) at every point, no drift, no wobble
mkdir -p "$T/an/data/claims"
for k in 1 2 3 4 5 6 7 8; do
    "$S" analytic cases/case$k.ini --to orbit --points 2001 -o "$T/an/data/claims/model_paper$k.tsv" 2>/dev/null
    cp "$T/data/solve$k.json" "$T/an/data/"
done
"$PY" scripts/claims_response.py drift "$T/an" > "$T/an/drift.tsv"
ap=$("$PY" -c 'import json,sys; d=json.load(open(sys.argv[1]))["after"]; print("%.6e %.6e" % (d["A_p"], d["A_v"]))' "$T/data/solve8.json")
awk -v ap="$ap" 'BEGIN {split(ap, a, " ")} !/^#/ {d = $3 < 0 ? -$3 : $3; if (d > m) m = d; if ($4 > w) w = $4}
    $1 == 8 && $2 == "p" {p = $5} $1 == 8 && $2 == "v" {v = $5}
    END {ep = (p - a[1]) / a[1]; ev = (v - a[2]) / a[2]; if (ep < 0) ep = -ep; if (ev < 0) ev = -ev
         exit !(NR == 17 && m < 1e-9 && w < 1e-9 && ep < 1e-5 && ev < 1e-5)}' "$T/an/drift.tsv" \
    && ok "S3's amplitude split on (52) itself: no drift, no wobble (< 1e-9), Case 8's A*_p, A*_v ($ap) recovered" "issue 30.4 second route" \
    || bad "S3 on (52)" "issue 30.4" "$(head -5 "$T/an/drift.tsv" | tr '\n' ' ') vs $ap"
