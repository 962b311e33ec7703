#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# once_report.sh -- the report (report.pdf, the reproduction article, and
# notes.pdf, its companion) builds from a copy of the sources, with no
# undefined reference, shows every case's closed forms, keeps every word in
# the page box, and two clean builds give the same bytes.  Without TeX/gnuplot it checks the LaTeX fragments
# instead and says so.
cd "$(dirname "$0")/.." || exit 1
. "$(dirname "$0")/lib.sh"
S=build/slewvop
PY=$(command -v python3 || echo /usr/bin/python3)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
if ! command -v latexmk >/dev/null || ! command -v pdflatex >/dev/null || ! command -v gnuplot >/dev/null \
   || ! command -v pdftotext >/dev/null; then
    plan 9
    skip "the PDFs (60 checks)" "latexmk, pdfTeX, gnuplot or pdftotext missing: the LaTeX fragments only"
    for k in 1 2 3 4 5 6 7 8; do
        "$S" solve cases/case$k.ini --format tex 2>/dev/null | grep -q '\\begin{align\*}' \
            && ok "case$k LaTeX fragment" "report fragments" || bad "case$k LaTeX fragment" "report fragments" "no align"
    done
    exit 0
fi
plan 60
copy() {  # the sources as a clean checkout would have them
    mkdir -p "$1"
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$1"
    else
        tar --exclude=./build --exclude=./report.pdf -cf - . | tar -xf - -C "$1"
    fi
}
for d in a b; do
    copy "$T/$d"
    start=$(date +%s)
    # its stage lines ("report: 2/4 ...") also on stdout: tests/run.sh shows the last one while it runs
    if (cd "$T/$d" && make -j2 report 2>&1 | tee "$T/$d.log" | grep --line-buffered '^report: ' | sed -u "s/^/($d) /"
        exit "${PIPESTATUS[0]}"); then
        ok "make report in a clean copy ($d) in $(( $(date +%s) - start )) s" "issue 4 build"
    else
        bad "make report ($d)" "issue 4 build" "$(tail -5 "$T/$d.log")"; exit 1
    fi
done
for d in report notes; do
    log="$T/a/build/report/latex-$d/$d.log"
    if grep -qE "undefined references|Reference .* undefined|Citation .* undefined|Rerun to get" "$log"; then
        bad "$d: no undefined references in the LaTeX log" "issue 4" "$(grep -E 'undefined|Rerun' "$log" | head -2)"
    else
        ok "$d: no undefined references in the LaTeX log" "issue 4"
    fi
    ha=$(sha256sum < "$T/a/$d.pdf"); hb=$(sha256sum < "$T/b/$d.pdf")
    [ "$ha" = "$hb" ] && ok "$d.pdf: two clean builds give the same bytes" "issue 4 reproducibility" || bad "$d.pdf byte-reproducible" "issue 4 reproducibility" "sha256 differ"
    n=$(grep -c '^Overfull' "$log")
    [ "$n" = 0 ] && ok "$d: no overfull boxes in the LaTeX log" "issue 13 layout" || bad "$d: overfull boxes" "issue 13 layout" "$n: $(grep -m2 -A1 '^Overfull' "$log" | tr '\n' ' ')"
    # issue 30: no word outside the page box, none within 5 mm of its edge (the text
    # block keeps 2 cm; a caption or a rotated table that runs off it lands there)
    pb=$("$PY" scripts/page_box.py "$T/a/$d.pdf" 5)
    last=$(echo "$pb" | tail -1)
    echo "$last" | grep -qE 'outside the page box: 0, within 5 mm of its edge: 0$' \
        && ok "$d: every word inside the page box, none within 5 mm of its edge ($last)" "issue 30 layout" \
        || bad "$d: words outside the page box" "issue 30 layout" "$last; $(echo "$pb" | head -3 | tr '\n' ' ')"
    bl=$("$PY" scripts/blank_pages.py "$T/a/$d.pdf" | tail -1)
    k=$(echo "$bl" | sed -n 's/.*not ending a part: \([0-9]*\)$/\1/p')
    [ -n "$k" ] && [ "$k" -le 3 ] && ok "$d: at most 3 pages more than 40% blank inside a part ($bl)" "issue 13 layout" || bad "$d: half-empty pages" "issue 13 layout" "$bl"
    # issue 30.7: no float between the two halves of a sentence at a page break
    fs=$("$PY" scripts/float_splits.py "$T/a/$d.pdf")
    echo "$fs" | tail -1 | grep -q ': 0 float splits$' && ok "$d: no float between the halves of a sentence ($(echo "$fs" | tail -1 | sed 's/.*: //'))" "issue 30.7 layout" \
        || bad "$d: floats split sentences" "issue 30.7 layout" "$(echo "$fs" | head -2 | tr '\n' ' ')"
done
log="$T/a/build/report/latex-report/report.log"
pdftotext "$T/a/report.pdf" "$T/r.txt"; pdftotext "$T/a/notes.pdf" "$T/n.txt"
for k in 1 2 3 4 5 6 7 8; do
    for after in 0 1; do
        line=$("$S" solve cases/case$k.ini 2>/dev/null | grep '^ψ = ' | sed -n "$((after + 1))p")
        want=$(echo "$line" | sed -E 's/^(ψ = [^)]*\)[^)]*\)).*/\1/; s/^(ψ = [^)]*sin\([^)]*\)).*/\1/; s/-/−/g')
        grep -qF -- "$want" "$T/r.txt" && ok "report shows case$k's closed form ($([ $after = 1 ] && echo after || echo during) the slew): $want" "pdftotext" \
            || bad "report shows case$k's closed form" "pdftotext" "'$want' not found"
    done
done
# issue 13: metadata, bibliography, layout, the verdict, the warm-up figure
info=$(pdfinfo "$T/a/report.pdf" 2>/dev/null)
for k in Title Author Subject Keywords; do
    echo "$info" | grep -qE "^$k: +[^ ]" && ok "PDF metadata: $k" "issue 13 metadata" || bad "PDF metadata $k" "issue 13 metadata" "empty"
done
grep -qF "References" "$T/r.txt" && grep -qF "Butenin" "$T/r.txt" && grep -qF "GNU Scientific Library" "$T/r.txt" \
    && grep -qF "Dormand" "$T/r.txt" && grep -qF "gnuplot: an" "$T/r.txt" \
    && ok "bibliography: the paper, Butenin, GSL, Dormand-Prince, gnuplot" "issue 13" || bad "bibliography" "issue 13" "missing entries"
cat "$T/r.txt" "$T/n.txt" | grep -q '¡' && bad "no '¡' (a < in OT1 roman)" "issue 13" "found" || ok "no '¡' in the PDF text (< typeset as math)" "issue 13"
# issue 30: the article's form -- the box (the original, the code's commit, the date), the honest count
head -40 "$T/r.txt" | tr '\n' ' ' | grep -q "A reproduction of.*Code:.*commit.*Date:" \
    && ok "the article's box names the original, the code's commit and the date" "issue 30 form" || bad "the article's box" "issue 30 form" "$(head -12 "$T/r.txt" | tr '\n' ' ')"
tr '\n' ' ' < "$T/r.txt" | grep -qE 'computed numbers +remain' && grep -qx 'Discussion' "$T/r.txt" \
    && ok "the article counts each computed number once and ends in a Discussion" "issue 30 form" || bad "count, discussion" "issue 30 form" "missing"
grep -qF "The warm-up" "$T/n.txt" && [ -s "$T/a/build/report/fig/warmup.pdf" ] \
    && ok "the warm-up figure (slewvop warmup) is in the companion" "issue 13" || bad "warm-up figure" "issue 13" "missing"
# issue 20: the claims table is generated from paper/claims.tsv, one row per claim, every verdict one of three
nc=$(grep -v '^#' paper/claims.tsv | grep -vc '^id	')
nv=$(grep -c 'namedef{clv@V@' "$T/a/build/report/tex/claimsverdicts.tex")
bad3=$(grep 'namedef{clv@V@' "$T/a/build/report/tex/claimsverdicts.tex" | grep -vE '\{(holds|holds within stated limits|fails)\}$')
tr '\n' ' ' < "$T/r.txt" | grep -q "The paper.s claims, each with its measured number" && [ "$nc" = "$nv" ] && [ -z "$bad3" ] \
    && ok "the claims table: $nv of $nc claims with a verdict (holds / holds within stated limits / fails)" "issue 20 claims" \
    || bad "claims table" "issue 20 claims" "claims $nc, verdicts $nv, odd: $bad3"
for s in "Introduction" "Methods" "Results" "Discussion" "References" "Printed versus ours" "The errata ledger" "Paper radians and exact radians"; do
    grep -q "^[0-9.]* *$s" "$T/r.txt" || [ "$s" = References ] && grep -qF "$s" "$T/r.txt" \
        && ok "the article has section '$s'" "issue 30 sections" || bad "article section '$s'" "issue 30 sections" "missing"
done
for s in "Notation" "The method step by step" "Exercises" "Answers to the exercises" "Reproducibility"; do
    grep -qF "$s" "$T/n.txt" && ok "the companion has section '$s'" "issue 30 sections" || bad "companion section '$s'" "issue 30 sections" "missing"
done
# issue 20: the figure rules that can be checked.  Sampling density of the case figures
# (the paper's Figs. 3-10): every `stride`-th point of figures/case.gp drawn, at least 20 dots
# per period of the fastest free mode (omega_v during the slew, omega*_v + gamma'*_v after)
A="$T/a/build/report"
stride=$(sed -n 's/^stride = \([0-9]*\)$/\1/p' figures/case.gp)
dens=$("$PY" - "$A/data" "${stride:-0}" <<'PYEOF'
import json, math, sys
d, stride = sys.argv[1], int(sys.argv[2])
worst = None
for k in range(1, 9):
    rows = [l.split('\t') for l in open('%s/case%d.tsv' % (d, k)) if not l.startswith('#')]
    span = float(rows[-1][0]) - float(rows[0][0])
    s = json.load(open('%s/solve%d.json' % (d, k)))
    w = max(s['during']['omega_v'] + s['during']['dgamma_v'], s['after']['omega_v'] + s['after']['dgamma_v'])
    per = (len(rows) / stride) / (span * w / (2 * math.pi)) if stride > 0 else 0
    worst = per if worst is None or per < worst[0] else worst
    worst = worst if isinstance(worst, tuple) else (worst, k)
print('%.1f %d' % worst)
PYEOF
)
set -- $dens
[ -n "$1" ] && awk -v p="$1" 'BEGIN{exit !(p >= 20)}' \
    && ok "case figures: at least 20 numerical dots per vibration period (fewest: $1, Case $2; stride $stride)" "issue 20 figures" \
    || bad "case figures: sampling density" "issue 20 figures" "dots per vibration period: ${1:-none} (Case ${2:-?}), stride ${stride:-?}"
# axis labels: each case panel has psi (rad), u and theta (deg); each error panel psi and u; every data figure a y label
nl=0; for f in "$A"/fig/cases*.tex; do
    [ "$(grep -c 'strut{}\$\\psi\$ (rad)}' "$f")" = 2 ] && [ "$(grep -c 'strut{}\$u\$ (tip deflection\$/l\$)}' "$f")" = 2 ] \
        && [ "$(grep -c 'strut{}\$\\theta\$ (deg)}' "$f")" = 2 ] || { nl=$((nl + 1)); echo "  $f: missing axis labels"; }
done
[ "$(grep -c 'strut{}\$\\psi\$ error}' "$A/fig/errors.tex")" = 8 ] && [ "$(grep -c 'strut{}\$u\$ error}' "$A/fig/errors.tex")" = 8 ] || nl=$((nl + 1))
for f in "$A"/fig/*.tex; do
    case "$f" in */spacecraft.tex) continue;; esac   # a drawing, not a plot
    grep -q 'rotatebox' "$f" || { nl=$((nl + 1)); echo "  $f: no y-axis label"; }
done
[ "$nl" = 0 ] && ok "figures: axis labels (case panels psi, u, theta; error panels psi, u; every plot a y label)" "issue 20 figures" \
    || bad "figure axis labels" "issue 20 figures" "$nl figures without them"
if grep -l 'times}*10^{0}' "$A"/fig/*.tex >/dev/null 2>&1; then
    bad "no x10^0 tick labels" "issue 20 figures" "$(grep -l 'times}*10^{0}' "$A"/fig/*.tex | tr '\n' ' ')"
else
    ok "no x10^0 tick labels in any figure" "issue 20 figures"
fi
# every table numbered: no tabular outside a table, sidewaystable or longtable with a caption
nt=$(cat "$T/r.txt" "$T/n.txt" | grep -c 'Table [0-9]*:')
[ "$nt" -ge 20 ] && ok "tables numbered: $nt captions 'Table N:' in the two PDFs" "issue 20 floats" \
    || bad "tables numbered" "issue 20 floats" "$nt captions"
# issue 30: the length -- the article at most 25 pages, at most 15 before its
# appendices (the page of Appendix A's label); the companion at most 50
np=$(pdfinfo "$T/a/report.pdf" 2>/dev/null | sed -n 's/^Pages: *//p')
[ -n "$np" ] && [ "$np" -le 25 ] && ok "report.pdf has $np pages (at most 25)" "issue 30 length" \
    || bad "article length" "issue 30 length" "${np:-no} pages, more than 25"
pa=$(sed -n 's/^\\newlabel{a:check}{{A}{\([0-9]*\)}.*/\1/p' "$T/a/build/report/latex-report/report.aux")
[ -n "$pa" ] && [ "$pa" -le 16 ] && ok "$((pa - 1)) pages of the article before its appendices (Appendix A starts on page $pa; at most 15 before)" "issue 30 length" \
    || bad "pages before the appendices" "issue 30 length" "Appendix A on page ${pa:-?}"
nn=$(pdfinfo "$T/a/notes.pdf" 2>/dev/null | sed -n 's/^Pages: *//p')
[ -n "$nn" ] && [ "$nn" -le 50 ] && ok "notes.pdf has $nn pages (at most 50)" "issue 30 length" \
    || bad "companion length" "issue 30 length" "${nn:-no} pages, more than 50"
