#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# issue 30.6: one symbol, one meaning.  scripts/notation_check.py on the sources
# passes; on a copy with a clash put in (mu for kappa in the consistent model, a
# symbol defined twice in the table, K/M back in the trace's strings, epsilon as an
# accuracy) it fails and names the file and symbol.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 5
PY=/usr/bin/python3
if r=$("$PY" scripts/notation_check.py .); then ok "the sources: $r" "issue 30.6"
else bad "notation clashes in the sources" "issue 30.6" "$(echo "$r" | head -3)"; fi
# mutant TREE EDIT WANT LABEL: the copy with EDIT applied must fail naming WANT
mutant() {
    rm -rf "$T/t"; mkdir -p "$T/t/src/studies"; cp -r report report.tex notes.tex "$T/t/"; cp src/studies/trace.c "$T/t/src/studies/"
    (cd "$T/t" && eval "$1")
    if r=$("$PY" scripts/notation_check.py "$T/t"); then bad "$3: not caught" "issue 30.6" "$r"
    elif grep -q "$2" <<<"$r"; then ok "$3: caught ($(head -1 <<<"$r" | cut -c1-90))" "issue 30.6"
    else bad "$3: caught without naming it" "issue 30.6" "$(head -1 <<<"$r")"; fi
}
mutant "sed -i 's/F_2-\\\\kappa F_1/F_2-\\\\mu F_1/' report/consistent.tex" "consistent.tex:[0-9]*: mu:" "mu for kappa in the consistent model"
mutant "sed -i 's/^\\\$r_v\\\$ & beam stiffness/\$\\\\epsilon\$ \\& an accuracy \\& ours \\\\\\\\\\n&/' report/notation.tex" "epsilon: defined twice" "epsilon defined twice in the table"
mutant "sed -i 's/det(C_K - omega^2 C_M) = 0;/det(K - omega^2 M) = 0;/' src/studies/trace.c" "trace.c:[0-9]*: K/M" "K, M for C_K, C_M in the trace"
mutant "echo 'to \$\\\\epsilon=10^{-6}\$ or better' >> report/orders.tex" "orders.tex:[0-9]*: epsilon-accuracy" "epsilon as an accuracy"
