#!/bin/bash
# once_report.sh -- the report builds from a copy of the sources, with no
# undefined reference, shows every case's closed forms, and two clean builds
# give the same bytes.  Without TeX/gnuplot it checks the LaTeX fragments
# instead and says so.
cd "$(dirname "$0")/.." || exit 1
. "$(dirname "$0")/lib.sh"
S=build/slewvop
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
if ! command -v latexmk >/dev/null || ! command -v pdflatex >/dev/null || ! command -v gnuplot >/dev/null \
   || ! command -v pdftotext >/dev/null; then
    echo "NOTE: latexmk, pdfTeX, gnuplot or pdftotext missing: checking the LaTeX fragments only, not the PDF"
    for k in 1 2 3 4 5 6 7 8; do
        "$S" solve cases/case$k.ini --format tex 2>/dev/null | grep -q '\\begin{align\*}' \
            && ok "case$k LaTeX fragment" "report fragments" || bad "case$k LaTeX fragment" "report fragments" "no align"
    done
    exit 0
fi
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
    if (cd "$T/$d" && make -j2 report >"$T/$d.log" 2>&1); then
        ok "make report in a clean copy ($d) in $(( $(date +%s) - start )) s" "issue 4 build"
    else
        bad "make report ($d)" "issue 4 build" "$(tail -5 "$T/$d.log")"; exit 0
    fi
done
log="$T/a/build/report/latex/report.log"
if grep -qE "undefined references|Reference .* undefined|Rerun to get" "$log"; then
    bad "no undefined references in the LaTeX log" "issue 4" "$(grep -E 'undefined|Rerun' "$log" | head -2)"
else
    ok "no undefined references in the LaTeX log" "issue 4"
fi
ha=$(sha256sum < "$T/a/report.pdf"); hb=$(sha256sum < "$T/b/report.pdf")
[ "$ha" = "$hb" ] && ok "two clean builds give the same PDF bytes" "issue 4 reproducibility" || bad "byte-reproducible PDF" "issue 4 reproducibility" "sha256 differ"
pdftotext "$T/a/report.pdf" "$T/r.txt"
for k in 1 2 3 4 5 6 7 8; do
    for after in 0 1; do
        line=$("$S" solve cases/case$k.ini 2>/dev/null | grep '^ψ = ' | sed -n "$((after + 1))p")
        want=$(echo "$line" | sed -E 's/^(ψ = [^)]*\)[^)]*\)).*/\1/; s/^(ψ = [^)]*sin\([^)]*\)).*/\1/; s/-/−/g')
        grep -qF -- "$want" "$T/r.txt" && ok "report shows case$k's closed form ($([ $after = 1 ] && echo after || echo during) the slew): $want" "pdftotext" \
            || bad "report shows case$k's closed form" "pdftotext" "'$want' not found"
    done
done
for s in "The method step by step" "Printed versus ours" "The errata ledger" "Paper radians and exact radians" "Reproducibility"; do
    grep -qF "$s" "$T/r.txt" && ok "report has section '$s'" "issue 4 sections" || bad "section '$s'" "issue 4 sections" "missing"
done
exit 0
