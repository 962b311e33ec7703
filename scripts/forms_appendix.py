#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""forms_appendix.py DIR -- Appendix D (report/correctedforms.tex), compact.
forms_appendix.py rebreak FORMS.tex -- Appendix B: a case's closed form
(solve --format tex from 'During slewing') re-broken for half the page width.

For k = 1..8 reads DIR/corrformK.tex and DIR/corrformK.json (`slewvop solve
cases/caseK.ini --model derived --form improved --format tex|json`) and, for
Cases 1-4, paper/caseK.printed; writes LaTeX to stdout:
  - per case the corrected closed form as the program prints it, with the
    slowly varying free modes written q_p(s) and q_v(s) (defined once in the
    appendix) and the terms re-broken for half the page width; for Cases 1-4
    beside it the paper's printed form (the transcription, theta as t);
  - one table (t:corrcoef, t:corrcoefb) of the Chebyshev coefficients of
    phi_m, W_m, S_m, C_m and of the mode shapes alpha_p(s), alpha_v(s) of every
    case, as `solve --format cheb` prints them (DIR/corrchebK.tsv): small,
    decaying numbers a reader can check (the monomial coefficients cancel),
    with the largest difference from `analytic` of those printed numbers
    (DIR/corrchebcheckK.txt, scripts/cheb_eval.py: "worst bound").
A case whose slow form did not converge (no "slow" in the JSON: the paper's
form is kept) gets its lines only and no table row.  Standard library."""
import json
import os
import re
import sys

P_TEX = r'W_p(s)\left[S_p(s)\sin\varphi_p(s) + C_p(s)\cos\varphi_p(s)\right]'
V_TEX = r'W_v(s)\left[S_v(s)\sin\varphi_v(s) + C_v(s)\cos\varphi_v(s)\right]'

def split_top(expr, seps):
    """Split expr at the separators (' + ', ' - ') outside brackets; keep the sign with each term."""
    terms, depth, cur, i = [], 0, '', 0
    while i < len(expr):
        c = expr[i]
        if c in '([{':
            depth += 1
        elif c in ')]}':
            depth -= 1
        hit = next((s for s in seps if depth == 0 and expr.startswith(s, i)), None)
        if hit and cur.strip():
            terms.append(cur.strip())
            cur = hit.strip() + ' '
            i += len(hit)
            continue
        cur += c
        i += 1
    if cur.strip():
        terms.append(cur.strip())
    return terms


def pack(lhs, terms, width, measure):
    """Lines of at most width (measure(text)) holding lhs = terms, continuation lines indented."""
    lines, cur = [], lhs + ' = ' + terms[0]
    for t in terms[1:]:
        if measure(cur + ' ' + t) > width:
            lines.append(cur)
            cur = t
        else:
            cur += ' ' + t
    lines.append(cur)
    return lines


def tex_len(s):
    """A rough printed width of math text: the characters that print."""
    s = s.replace(r'\theta', 'θ').replace(r'\sin', 'sin').replace(r'\cos', 'cos').replace(r'\,', '')
    s = re.sub(r'\\[a-zA-Z]+', 'x', s)
    return len(s.replace('{', '').replace('}', ''))


def corrected_eqs(tex):
    """{'during': [(lhs, rhs)], 'after': [(lhs, rhs)]} from solve --format tex."""
    out, part, cur = {'during': [], 'after': []}, None, None
    for line in tex.splitlines():
        if line.startswith(r'\noindent During slewing'):
            part = 'during'
        elif line.startswith(r'\noindent After slewing'):
            part = 'after'
        elif part and line.strip().startswith('&'):
            body = line.strip()[1:].rstrip('\\').strip()
            m = re.match(r'(\\psi|u) = (.*)$', body)
            if m:
                cur = [m.group(1), m.group(2)]
                out[part].append(cur)
            elif body.startswith(r'\quad') and cur is not None:
                cur[1] += ' ' + body[len(r'\quad'):].strip()
            else:
                cur = None  # s = ..., the polynomials: in the table
        elif line.startswith(r'\end{align'):
            cur = None
    for part in out:
        out[part] = [(l, r.replace(P_TEX, 'q_p(s)').replace(V_TEX, 'q_v(s)').replace(r'\theta  ', r'\theta '))
                     for l, r in out[part]]
    return out


def printed_eqs(path):
    """[(section, lhs, rhs)] of paper/caseK.printed's [during] and [after], theta as printed."""
    out, sec = [], None
    for l in open(path, encoding='utf-8'):
        if l.startswith('['):
            sec = l.strip()[1:-1]
            continue
        if sec not in ('during', 'after') or not l.strip() or l.startswith('#'):
            continue
        m = re.match(r'(psi|u) = (.*)$', l.strip())
        if m:
            out.append([sec, m.group(1), m.group(2)])
        else:
            out[-1][2] += ' ' + l.strip()
    return out


def math_block(eqs, width):
    """An aligned block (inside a minipage) of the equations of both parts."""
    L = []
    for part, title in (('during', 'during the slew'), ('after', 'after it')):
        if not eqs[part]:
            continue
        L.append(r'\textit{%s:}\vspace{-0.8ex}' % title)
        L.append(r'\begin{align*}')
        rows = []
        for lhs, rhs in eqs[part]:
            lines = pack(lhs, split_top(rhs, (' + ', ' - ')), width, tex_len)
            rows.append('%s &= %s' % (lhs, lines[0][len(lhs) + 3:]))
            rows += ['&\\quad %s' % x for x in lines[1:]]
        L.append('\\\\\n'.join(rows))
        L.append(r'\end{align*}')
    return '\n'.join(L)


def verbatim_block(eqs, width):
    L = [r'\begin{verbatim}']
    for part, title in (('during', 'during the slew:'), ('after', 'after it:')):
        L.append(title)
        for sec, lhs, rhs in eqs:
            if sec != part:
                continue
            lines = pack(lhs, split_top(rhs.replace('θ', 't'), (' + ', ' - ')), width, len)
            L.append(lines[0])
            L += ['  ' + x for x in lines[1:]]
    L.append(r'\end{verbatim}')
    return '\n'.join(L)


CHEB_ROWS = [('phi_p', r'\varphi_p'), ('W_p', r'W_p'), ('S_p', r'S_p'), ('C_p', r'C_p'),
             ('phi_v', r'\varphi_v'), ('W_v', r'W_v'), ('S_v', r'S_v'), ('C_v', r'C_v'),
             ('alpha_p', r'\alpha_p'), ('alpha_v', r'\alpha_v')]


def read_cheb(path):
    """{function: [a_k as printed]} and the decimals of `solve --format cheb`."""
    rows, dec = {}, None
    for line in open(path, encoding='utf-8'):
        if line.startswith('#'):
            if 'gsl_cheb, ' in line:
                dec = int(line.split('gsl_cheb, ')[1].split()[0])
            continue
        f = line.rstrip('\n').split('\t')
        if f[0] not in ('const', 'forced'):
            rows[f[0]] = f[1:]
    return rows, dec


def cell(x):
    """A printed coefficient in math mode, its minus a minus sign."""
    return '$%s$' % x


def sci(x):
    m, e = ('%.1e' % x).split('e')
    return r'$%s\times10^{%d}$' % (m, int(e))


def table(chebs, checks):
    """The Chebyshev coefficients, as the program prints them, in two sideways
    tables (Cases 1-4, 5-8) at 8 pt."""
    deg = max(len(r[k]) for r, _ in chebs.values() for k, _ in CHEB_ROWS if k in r)
    dec = next(iter(chebs.values()))[1]
    items = sorted(chebs.items())
    worst, bound = sci(max(w for w, b in checks)), sci(max(b for w, b in checks))
    L = []
    for part, chunk in enumerate((items[:4], items[4:])):
        if not chunk:
            continue
        first, last = chunk[0][0], chunk[-1][0]
        L += [r'\begin{sidewaystable}\centering\scriptsize\setlength{\tabcolsep}{2.2pt}',
              r'\caption[The corrected closed forms: Chebyshev coefficients, Cases %d--%d]{' % (first, last) +
              r'The corrected closed forms of Appendix~\ref{a:corrected}, Cases %d--%d: the slow functions as ' % (first, last) +
              r'Chebyshev series, $f(s)=\sum_k a_kT_k(2s-1)$, $s=\theta/\Delta\theta$, $T_k(x)=\cos(k\arccos x)$: '
              r'the phase $\varphi_m$, the amplitude $W_m$ and the forced parts $S_m$, $C_m$ of the slowly varying free '
              r'modes $m=p,v$ and their shapes $\alpha_p$, $\alpha_v$ (Section~\ref{s:slowfreq}), as '
              r'\cmd{slewvop solve cases/caseN.ini -{}-model derived -{}-form improved -{}-format cheb} prints them '
              r'(GSL\textquotesingle s \cmd{gsl\_cheb}, %d decimals, each row to its last coefficient that does not round to zero). ' % dec +
              r'See the coefficients fall off to a few units of the last decimal.  With the constants and forced terms '
              r'at the same decimals (the last lines of that output) they give $\psi$, $u$ over the slew within %s of \cmd{analytic} '
              r'in every case (the bound their rounding allows: %s; \cmd{scripts/cheb\_eval.py}, \cmd{tests/cli\_cheb.sh}).}' % (worst, bound)
              + (r'\label{t:corrcoef}' if part == 0 else r'\label{t:corrcoefb}'),
              r'\begin{tabular}{ll' + 'r' * deg + '}\\toprule',
              'case & & ' + ' & '.join('$a_{%d}$' % k for k in range(deg)) + r' \\\midrule']
        for n, (k, (rows, _)) in enumerate(chunk):
            if n:
                L.append(r'\addlinespace[3pt]')
            for j, (key, sym) in enumerate(CHEB_ROWS):
                c = rows.get(key, [])
                L.append(('%d' % k if j == 0 else '') + ' & $%s$ & ' % sym + ' & '.join(cell(x) for x in c)
                         + ' & ' * (deg - len(c)) + r' \\')
        L += [r'\bottomrule\end{tabular}', r'\end{sidewaystable}']
    return '\n'.join(L)


def main(argv):
    if argv[1] == 'rebreak':  # Appendix B: one case's (51)/(52) for half the page width
        print(math_block(corrected_eqs(open(argv[2], encoding="utf-8").read()), 60))
        return 0
    d = argv[1]
    out = ['% generated by scripts/forms_appendix.py from solve --model derived --form improved '
           '--format tex|json (Cases 1-8) and paper/caseN.printed (Cases 1-4)']
    chebs, checks, cells = {}, [], []
    for k in range(1, 9):
        tex = open(os.path.join(d, 'corrform%d.tex' % k), encoding='utf-8').read()
        js = json.load(open(os.path.join(d, 'corrform%d.json' % k)))
        slow = js['during'].get('slow')
        if slow:
            chebs[k] = read_cheb(os.path.join(d, 'corrcheb%d.tsv' % k))
            checks.append([float(x) for x in open(os.path.join(d, 'corrchebcheck%d.txt' % k)).read().split()])
        T = js['inputs']['delta_theta']
        head = r'\textbf{Case %d}, corrected%s ($\Delta\theta=%s$):' % (
            k, '' if slow else r' (iteration not converged: the paper\'s form)', '%.4g' % T)
        cells.append((k, head, math_block(corrected_eqs(tex), 60)))
    L = []
    for k, head, block in cells:
        if k <= 4:
            pr = printed_eqs('paper/case%d.printed' % k)
            L.append(r'\noindent\begin{minipage}[t]{0.48\textwidth}\scriptsize\raggedright\tightdisplays')
            L.append(r'\textbf{Case %d}, as printed (\cmd{paper/case%d.printed}):' % (k, k))
            L.append(verbatim_block(pr, 48))
            L.append(r'\end{minipage}\hfill\begin{minipage}[t]{0.50\textwidth}\scriptsize\raggedright\tightdisplays')
            L.append(head)
            L.append(block)
            L.append(r'\end{minipage}\par\smallskip')
    pairs = [c for c in cells if c[0] > 4]
    for i in range(0, len(pairs), 2):
        for j, (k, head, block) in enumerate(pairs[i:i + 2]):
            L.append((r'\noindent' if j == 0 else r'\hfill') +
                     r'\begin{minipage}[t]{0.49\textwidth}\scriptsize\raggedright\tightdisplays')
            L.append(head)
            L.append(block)
            L.append(r'\end{minipage}')
        L.append(r'\par\smallskip')
    out.append('\n'.join(L))
    if chebs:
        out.append(table(chebs, checks))
    print('\n'.join(out))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
