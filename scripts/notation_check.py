#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""notation_check.py [ROOT] -- one symbol, one meaning (issue 30.6).

Reads the notation table (report/notation.tex: the longtable's rows, symbol &
meaning & where) and the report's TeX sources (report.tex, notes.tex,
report/*.tex, comments removed) and fails (exit 1, one line per finding,
"notation: FILE:LINE: SYMBOL: reason"):
  - a symbol the table defines in two rows (two meanings);
  - a use in math mode of a symbol of report/notation_rules.tsv outside the
    files where its one meaning lives (the known clashes: epsilon as an
    accuracy, mu, lambda, W, P/Q/V, k for kappa, ...);
  - in the trace's strings (src/studies/trace.c), K and M for C_K, C_M.
Prints "notation: N symbols in the table, M uses checked, 0 clashes" when
clean.  Standard library."""
import glob
import os
import re
import sys

MATH = re.compile(r'\$\$(.+?)\$\$|\$(.+?)\$|\\\[(.+?)\\\]|\\\((.+?)\\\)|'
                  r'\\begin\{(equation|align|gather|multline|gathered)\*?\}(.+?)\\end\{\5\*?\}', re.S)


TEXTARG = re.compile(r'\\(cl[A-Za-z]*|text[a-z]*|mathrm|operatorname|ref|eqref|label|cmd|tag|R)\{[^{}]*\}')


def strip_comments(text):
    return '\n'.join(re.sub(r'(?<!\\)%.*', '', l) for l in text.split('\n'))


def math_spans(text):
    """(offset, math text) of every math region."""
    for m in MATH.finditer(text):
        g = next(i for i in (1, 2, 3, 4, 6) if m.group(i) is not None)
        yield m.start(g), m.group(g)


def table_symbols(path):
    """[(line, symbol)] of the table's first column, split at top-level , and ;"""
    out = []
    text = strip_comments(open(path, encoding='utf-8').read())
    body = text[text.index(r'\endhead'):text.index(r'\end{longtable}')] if r'\endhead' in text else ''
    start = text.index(body) if body else 0
    for m in re.finditer(r'^(.*?)&(.*?)&(.*?)\\\\\s*$', body, re.M):
        cell = m.group(1).strip()
        if cell.startswith(r'\multicolumn') or not cell:
            continue
        line = text.count('\n', 0, start + m.start()) + 1
        for sym in re.findall(r'\$(.+?)\$', cell):
            depth, cur, parts = 0, '', []
            for c in sym:
                depth += c in '{(' and 1 or (c in '})' and -1 or 0)
                if c in ',;' and depth == 0:
                    parts.append(cur)
                    cur = ''
                else:
                    cur += c
            parts.append(cur)
            for p in parts:
                p = re.sub(r'\s+', '', p).replace(r'\,', '')
                if p and not re.fullmatch(r'm=p,?v?|i=3\\ldots9|\\ldots', p):
                    out.append((line, p))
    return out


def main(argv):
    root = argv[1] if len(argv) > 1 else '.'
    bad = []
    syms = table_symbols(os.path.join(root, 'report/notation.tex'))
    first = {}
    for line, s in syms:
        if s in first:
            bad.append('report/notation.tex:%d: %s: defined twice (line %d too)' % (line, s, first[s]))
        else:
            first[s] = line
    rules = []
    for l in open(os.path.join(root, 'report/notation_rules.tsv'), encoding='utf-8'):
        if l.startswith('#') or l.startswith('name\t') or not l.strip():
            continue
        name, rx, files, meaning = l.rstrip('\n').split('\t')
        rules.append((name, re.compile(rx), set() if files == '-' else set(files.split(',')), meaning))
    srcs = [os.path.join(root, p) for p in ('report.tex', 'notes.tex')] + sorted(glob.glob(os.path.join(root, 'report/*.tex')))
    uses = 0
    for path in srcs:
        text = strip_comments(open(path, encoding='utf-8').read())
        base = os.path.basename(path)
        rel = os.path.relpath(path, root)
        for off, m in math_spans(text):
            # the arguments of text-like macros (claim ids in \clvalue{P1}, \text{...}, labels) are no
            # symbols: blanked, same length (the offsets stay)
            m = TEXTARG.sub(lambda x: ' ' * len(x.group(0)), m)
            for name, rx, files, meaning in rules:
                for hit in rx.finditer(m):
                    uses += 1
                    if base not in files:
                        line = text.count('\n', 0, off + hit.start()) + 1
                        bad.append('%s:%d: %s: outside its files (%s)' % (rel, line, name, meaning))
    trace = os.path.join(root, 'src/studies/trace.c')
    if os.path.exists(trace):
        for n, l in enumerate(open(trace, encoding='utf-8'), 1):
            for s in re.findall(r'"(?:[^"\\]|\\.)*"', l):
                if re.search(r'(?<![_A-Za-z])K - omega|omega(_[a-z])?\^2 M\b|\(K-\\\\omega|\^2M\)', s):
                    bad.append('src/studies/trace.c:%d: K/M: the trace writes C_K, C_M (K, M are the linearised model\'s)' % n)
    for b in bad:
        print('notation: ' + b)
    if not bad:
        print('notation: %d symbols in the table, %d uses checked, 0 clashes' % (len(syms), uses))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
