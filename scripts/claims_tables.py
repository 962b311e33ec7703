#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""claims_tables.py -- the fragments of report/claims.tex (issue 12).

Standard library only.  Subcommands (each writes LaTeX to stdout):
  budget BUDGET.json...            the error-budget table, Cases 1-8
  improved DIR                     the improved-form accuracy table: DIR/cmp_{paper,improved}_{twelfth,orbit}N.json
  measures DIR                     \\ClaimsMeasTable (Table t:clmeas): the numbers claims K3, K5, K11
                                   (DIR/response.tsv), P1, P2 (DIR/printed.tsv) and C8c
                                   (DIR/growth8.tsv, DIR/cmp_paper_{twelfth,orbit}8.json) are measured on
  numbers DIR                      \\newcommand macros with every number the claims text quotes;
                                   DIR holds the files of the Makefile rules (budget, cmp_*, sweep_*,
                                   random.tsv, trunc*.tsv, model_*.tsv)
"""
import glob
import json
import os
import re
import sys

CASES = range(1, 9)


def sci(x):
    if x == 0:
        return '$0$'
    m, e = ('%.1e' % x).split('e')
    return r'$%s\times10^{%d}$' % (m, int(e))


def fix(x, d=3):
    return ('%.' + str(d) + 'f') % x


def load(path):
    with open(path) as f:
        return json.load(f)


def budget(paths):
    out = [r'\begin{center}\footnotesize\setlength{\tabcolsep}{2.5pt}\resizebox{\textwidth}{!}{\begin{tabular}{lrrrrrrrrrrr}\toprule',
           r' & \multicolumn{5}{c}{$\psi^\prime$ error at $\Delta\theta$} & $u$ err. & '
           r'\multicolumn{5}{c}{after-slew max $|\psi|$ error, one orbit}\\'
           r'\cmidrule(lr){2-6}\cmidrule(lr){8-12}',
           r'case & (51) & (40) & fg & $\alpha$(29) & full & (51) & from (51) & exact & ratio & improved & impr.\ exact\\\midrule']
    for p in paths:
        d = load(p)
        h, a = d['handover'], d['after']
        n = re.search(r'(\d+)', os.path.basename(p)).group(1)
        ratio = a['closed']['psi'] / a['exact']['psi'] if a['exact']['psi'] > 0 else 0
        out.append('%s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s\\\\' % (
            n, sci(h['paper']['dpsi']), sci(h['linear']['dpsi']), sci(h['fg']['dpsi']), sci(h['alpha29']['dpsi']),
            sci(h['full']['dpsi']), sci(h['paper']['u']), sci(a['closed']['psi']), sci(a['exact']['psi']),
            fix(ratio, 1), sci(a['improved']['psi']), sci(a['improved_exact']['psi'])))
    out.append(r'\bottomrule\end{tabular}}\end{center}')
    return '\n'.join(out)


def cmp(dirname, form, span, k):
    return load(os.path.join(dirname, 'cmp_%s_%s%d.json' % (form, span, k)))


def improved(dirname):
    out = [r'\begin{center}\small\begin{tabular}{lrrrrrrrr}\toprule',
           r' & \multicolumn{4}{c}{1/12 orbit} & \multicolumn{4}{c}{one orbit}\\'
           r'\cmidrule(lr){2-5}\cmidrule(lr){6-9}',
           r' & \multicolumn{2}{c}{$\psi$ rel.} & \multicolumn{2}{c}{$u$ rel.} & '
           r'\multicolumn{2}{c}{$\psi$ rel.} & \multicolumn{2}{c}{$u$ rel.}\\',
           r'case & paper & improved & paper & improved & paper & improved & paper & improved\\\midrule']
    for k in CASES:
        row = [str(k)]
        for span in ('twelfth', 'orbit'):
            p, i = cmp(dirname, 'paper', span, k), cmp(dirname, 'improved', span, k)
            for q in ('psi', 'u'):
                a, b = p[q]['relative'], i[q]['relative']
                row += [fix(a, 4), (r'\textbf{%s}' if b < a else '%s') % fix(b, 4)]
        out.append(' & '.join(row) + r'\\')
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


def read_tsv(path):
    rows = []
    with open(path) as f:
        head = None
        for line in f:
            if line.startswith('#'):
                head = line[1:].split()
                continue
            rows.append(dict(zip(head, line.split())))
    return rows


def peak(path, col):
    rows = read_tsv(path)
    return max(abs(float(r[col])) for r in rows)


def maxdiff(pa, pb, col):
    a, b = read_tsv(pa), read_tsv(pb)
    d = max(abs(float(x[col]) - float(y[col])) for x, y in zip(a, b))
    vals = [float(x[col]) for x in a]
    return d, 0.5 * (max(vals) - min(vals))


def share(rows, key, bound):
    ok = [r for r in rows if r['status'] == 'ok']
    return sum(1 for r in ok if float(r[key]) > bound), len(ok)


def numbers(d):
    m = {}

    def put(name, val):
        m[name] = val
    # "virtually coincided": the paper's form, psi and u relative error
    for span in ('twelfth', 'orbit'):
        worst = max(CASES, key=lambda k: cmp(d, 'paper', span, k)['psi']['relative'])
        put('clPaperWorst' + span.capitalize(), fix(cmp(d, 'paper', span, worst)['psi']['relative'], 3))
        put('clPaperWorstCase' + span.capitalize(), str(worst))
        worsti = max(CASES, key=lambda k: cmp(d, 'improved', span, k)['psi']['relative'])
        put('clImprovedWorst' + span.capitalize(), fix(cmp(d, 'improved', span, worsti)['psi']['relative'], 3))
        put('clImprovedWorstCase' + span.capitalize(), str(worsti))
        put('clPaperAboveFive' + span.capitalize(),
            str(sum(1 for k in CASES if cmp(d, 'paper', span, k)['psi']['relative'] > 0.05)))
        put('clImprovedAboveFive' + span.capitalize(),
            str(sum(1 for k in CASES if cmp(d, 'improved', span, k)['psi']['relative'] > 0.05)))
        put('clNotWorse' + span.capitalize(), str(sum(
            1 for k in CASES if cmp(d, 'improved', span, k)['psi']['relative'] <= cmp(d, 'paper', span, k)['psi']['relative'] * (1 + 1e-9)
            and cmp(d, 'improved', span, k)['u']['relative'] <= cmp(d, 'paper', span, k)['u']['relative'] * (1 + 1e-9))))
    put('clEightUTwelfth', fix(cmp(d, 'paper', 'twelfth', 8)['u']['relative'], 4))
    put('clEightUOrbit', fix(cmp(d, 'paper', 'orbit', 8)['u']['relative'], 4))
    put('clUWorstOrbit', fix(max(cmp(d, 'paper', 'orbit', k)['u']['relative'] for k in CASES), 4))
    # (52) corrects psi but spoils u: cases where the after-slew u error of (51)->(52) exceeds (40)'s
    spoil = [k for k in CASES if cmp(d, 'paper', 'orbit', k)['u']['max_after'] > cmp(d, 'paper', 'orbit', k)['linear']['u']['max_after']]
    put('clUSpoiled', str(len(spoil)))
    spoili = [k for k in CASES if cmp(d, 'improved', 'orbit', k)['u']['max_after'] > cmp(d, 'improved', 'orbit', k)['linear']['u']['max_after']]
    put('clUSpoiledImproved', str(len(spoili)))
    # the budget
    b = {k: load(os.path.join(d, 'budget%d.json' % k)) for k in CASES}
    dp = [abs(b[k]['handover']['paper']['dpsi']) for k in CASES]
    put('clHandoverMin', sci(min(dp)))
    put('clHandoverMax', sci(max(dp)))
    full = [abs(b[k]['handover']['full']['dpsi']) for k in CASES]
    put('clHandoverFullMax', sci(max(full)))
    lead = [2, 3, 4, 6, 7]
    rs = [b[k]['after']['closed']['psi'] / b[k]['after']['exact']['psi'] for k in lead]
    put('clExactCutMin', fix(min(rs), 0))
    put('clExactCutMax', fix(max(rs), 0))
    put('clSixClosed', sci(b[6]['after']['closed']['psi']))
    put('clSixExact', sci(b[6]['after']['exact']['psi']))
    put('clRateMax', fix(max(abs(b[k]['rates']['dgamma_p_dtheta']) for k in CASES), 3))
    put('clAmpRateMax', fix(max(abs(b[k]['rates']['dA_p_rel']) for k in CASES), 3))
    put('clShareMin', fix(min(b[k]['pitch_share'] for k in CASES), 3))
    put('clShareMax', fix(max(b[k]['pitch_share'] for k in CASES), 3))
    put('clVibMin', fix(min(b[k]['vib_periods'] for k in CASES), 2))
    put('clVibMax', fix(max(b[k]['vib_periods'] for k in CASES), 2))
    put('clFgSame', fix(max(abs(b[k]['handover']['fg']['dpsi'] - b[k]['handover']['paper']['dpsi']) /
                             abs(b[k]['handover']['paper']['dpsi']) for k in CASES) * 100, 0))
    put('clAlphaShare', fix(min(abs(b[k]['handover']['alpha29']['dpsi'] - b[k]['handover']['full']['dpsi']) /
                                 max(abs(b[k]['handover']['paper']['dpsi']), 1e-300) for k in (2, 3, 4, 6, 7)) * 100, 0))
    put('clGyroMin', sci(min(abs(b[k]['gyro']['dpsi']) for k in CASES)))
    put('clGyroMax', sci(max(abs(b[k]['gyro']['dpsi']) for k in CASES)))
    put('clOneExactPsi', sci(b[1]['after']['exact']['psi']))
    put('clOneClosedPsi', sci(b[1]['after']['closed']['psi']))
    put('clUPaperOne', sci(abs(b[1]['handover']['paper']['u'])))
    put('clULinearOne', sci(abs(b[1]['handover']['linear']['u'])))
    put('clUFgOne', sci(abs(b[1]['handover']['fg']['u'])))
    put('clUFullOne', sci(abs(b[1]['handover']['full']['u'])))
    # validity maps
    for name in ('rv', 'el'):
        rows = read_tsv(os.path.join(d, 'sweep_%s.tsv' % name))
        rowsi = read_tsv(os.path.join(d, 'sweep_%s_improved.tsv' % name))
        for bound, tag in ((0.05, 'Five'), (0.10, 'Ten')):
            n, tot = share(rows, 'psi_rel', bound)
            ni, toti = share(rowsi, 'psi_rel', bound)
            put('clMap%s%s' % (name.capitalize(), tag), fix(100.0 * n / tot, 0))
            put('clMap%s%sImproved' % (name.capitalize(), tag), fix(100.0 * ni / toti, 0))
        okp = {(r[list(r)[0]], r[list(r)[1]]): float(r['psi_rel']) for r in rows if r['status'] == 'ok'}
        oki = {(r[list(r)[0]], r[list(r)[1]]): float(r['psi_rel']) for r in rowsi if r['status'] == 'ok'}
        both = [kk for kk in okp if kk in oki]
        put('clMap%sBetter' % name.capitalize(), fix(100.0 * sum(1 for kk in both if oki[kk] < okp[kk]) / len(both), 0))
        put('clMap%sPoints' % name.capitalize(), str(len(both)))
    # random spacecraft over one orbit
    rr = [r for r in read_tsv(os.path.join(d, 'random.tsv')) if r['status'] == 'ok']
    put('clRandomN', str(len(rr)))
    put('clRandomPsiBetter', str(sum(1 for r in rr if float(r['improved_psi_rel']) < float(r['paper_psi_rel']))))
    put('clRandomUNotWorse', str(sum(1 for r in rr if float(r['improved_u_rel']) <= float(r['paper_u_rel']) * (1 + 1e-9))))
    put('clRandomPaperAbove', str(sum(1 for r in rr if float(r['paper_psi_rel']) > 0.06)))
    put('clRandomImprovedAbove', str(sum(1 for r in rr if float(r['improved_psi_rel']) > 0.06)))
    put('clRandomAboveWarned', str(sum(1 for r in rr if float(r['improved_psi_rel']) > 0.06 and int(r['warnings']) > 0)))
    put('clRandomWarned', str(sum(1 for r in rr if int(r['warnings']) > 0)))
    med = lambda xs: sorted(xs)[len(xs) // 2]
    put('clRandomPaperMedian', fix(med([float(r['paper_psi_rel']) for r in rr]), 3))
    put('clRandomImprovedMedian', fix(med([float(r['improved_psi_rel']) for r in rr]), 3))
    # one-mode truncation: --model full --modes 2 over 1/12 orbit
    ratios = [peak(os.path.join(d, 'trunc%d.tsv' % k), 'u2') / peak(os.path.join(d, 'trunc%d.tsv' % k), 'u1') for k in CASES]
    put('clTruncMax', sci(max(ratios)))
    put('clTruncMaxCase', str(1 + ratios.index(max(ratios))))
    put('clTruncMin', sci(min(ratios)))
    # linear beam: the peak |u| (tip deflection over l) per case
    us = [peak(os.path.join(d, 'model_paper%d.tsv' % k), 'u') for k in CASES]
    put('clUPeak', fix(max(us), 2))
    put('clUPeakCase', str(1 + us.index(max(us))))
    put('clUAboveTenth', str(sum(1 for x in us if x > 0.1)))
    # the stated model: paper (12)-(15) against the derived equations, one orbit
    rel = []
    for k in CASES:
        dd, amp = maxdiff(os.path.join(d, 'model_paper%d.tsv' % k), os.path.join(d, 'model_derived%d.tsv' % k), 'psi')
        rel.append(dd / amp)
    put('clModelPsiMax', fix(max(rel), 2))
    put('clModelPsiMaxCase', str(1 + rel.index(max(rel))))
    put('clModelPsiMin', fix(min(rel), 3))
    # small beam mass: the paper's form over 1/12 orbit along epsilon
    er = [r for r in read_tsv(os.path.join(d, 'sweep_eps.tsv')) if r['status'] == 'ok']
    key = list(er[0])[0]
    eri = {r[key]: float(r['psi_rel']) for r in read_tsv(os.path.join(d, 'sweep_eps_improved.tsv')) if r['status'] == 'ok'}
    put('clEpsListImproved', ', '.join('%s (%s)' % (('%.3g' % float(k)), fix(v, 3)) for k, v in eri.items()))
    put('clEpsList', ', '.join('%s (%s)' % (('%.3g' % float(r[key])), fix(float(r['psi_rel']), 3)) for r in er))
    return '\n'.join('\\newcommand{\\%s}{%s}' % (k, v) for k, v in m.items()) + '\n'


VARIANT_TEXT = {'case1': 'Case 1', 'slew7': "with Case 7's slew", 'slew8': "with Case 8's slew",
                'stiff': 'with a stiffer beam', 'slew8stiff': 'with both'}


def measures(d):
    """one table, three panels: (a) the responses from rest of Case 1 and its variants (claims K3, K5,
    K11), (b) the printed forms of Cases 1-4 against (12)-(15) (P1, P2), (c) Case 8's pitch error
    growing with time (C8c)"""
    deg = lambda x: '%.0f' % (x * 180 / 3.141592653589793)
    a = [r'\begin{tabular}[t]{@{}lrrrrrr@{}}\multicolumn{7}{@{}l}{(a) responses from rest (K3, K5, K11)}\\\toprule',
         r'from rest & $\Delta\alpha$ & $\Delta\theta$ & $r_v$ & $|\psi|_{\rm slew}$ & $|u|_{\rm slew}$ & $|u|_{1/12}$\\\midrule']
    for r in read_tsv(os.path.join(d, 'response.tsv')):
        a.append(r'%s & $%s^\circ$ & $%s^\circ$ & %.0f & %s & %s & %s\\' % (
            VARIANT_TEXT.get(r['name'], r['name']), deg(float(r['delta_alpha'])), deg(float(r['delta_theta'])), float(r['r_v']),
            fix(float(r['psi_slew']), 4), fix(float(r['u_slew']), 4), fix(float(r['u_twelfth']), 4)))
    a.append(r'\bottomrule\end{tabular}')
    b = [r'\begin{tabular}[t]{@{}lrrrrr@{}}\multicolumn{6}{@{}l}{(b) Cases 1--4 against (12)--(15) (P1, P2)}\\\toprule',
         r' & \multicolumn{2}{c}{printed, 1/12} & \multicolumn{2}{c}{printed, orbit} & ours\\'
         r'\cmidrule(lr){2-3}\cmidrule(lr){4-5}\cmidrule(l){6-6}',
         r'case & $\psi$ & $u$ & $\psi$ & $u$ & $\psi$, 1/12\\\midrule']
    pr = read_tsv(os.path.join(d, 'printed.tsv'))
    for k in ('1', '2', '3', '4'):
        t = next(r for r in pr if r['case'] == k and r['span'] == 'twelfth')
        o = next(r for r in pr if r['case'] == k and r['span'] == 'orbit')
        b.append(r'%s & %s & %s & %s & %s & %s\\' % (k, fix(float(t['psi_rel']), 3), fix(float(t['u_rel']), 3),
                                                     fix(float(o['psi_rel']), 3), fix(float(o['u_rel']), 3),
                                                     fix(float(t['ours_psi_rel']), 3)))
    b.append(r'\bottomrule\end{tabular}')
    rows = [[float(x) for x in (r['theta'], r['psi_num'], r['psi_ana'])] for r in read_tsv(os.path.join(d, 'growth8.tsv'))]
    two_pi = 2 * 3.141592653589793
    tw, orb = cmp(d, 'paper', 'twelfth', 8)['psi']['max'], cmp(d, 'paper', 'orbit', 8)['psi']['max']
    # the spans' errors: 1/12 and one orbit from compare's JSON (C8c's numbers), between them from its TSV
    errs = [tw] + [max(abs(p - n) for t, n, p in rows if t <= f * two_pi * (1 + 1e-12)) for f in (1 / 6, 1 / 4, 1 / 2)] + [orb]
    c = [r'\begin{tabular}[t]{@{}lrrrrr@{}}\multicolumn{6}{@{}l}{(c) Case 8, pitch error from $\theta=0$ to (C8c)}\\\toprule',
         r'orbit & 1/12 & 1/6 & 1/4 & 1/2 & 1\\\midrule',
         r'max $|\Delta\psi|$ & ' + ' & '.join(fix(e, 4) for e in errs) + r'\\',
         r'ratio & ' + ' & '.join(fix(e / tw, 2) for e in errs) + r'\\',
         r'\bottomrule\end{tabular}']
    return (r'\providecommand{\ClaimsMeasTable}{\begin{table}[tbp]\centering\footnotesize\setlength{\tabcolsep}{3pt}'
            + '\n' + r'\begin{minipage}[t]{0.5\textwidth}' + '\n'.join(a) + r'\end{minipage}\hfill'
            + '\n' + r'\begin{minipage}[t]{0.47\textwidth}\raggedleft' + '\n'.join(b) + '\n\n\\smallskip\n' + '\n'.join(c)
            + r'\end{minipage}' + '\n' + r'\caption[What claims K3, K5, K11, P1, P2 and C8c measure]{What some claims of '
            r'Table~\ref{t:claims} measure.  (a)~The peak numerical $|\psi|$, $|u|$ during the slew and $|u|$ to '
            r'1/12 orbit, from rest, of Case~1 and of Case~1 with one slew or beam value changed: K3 and K5 '
            r'compare the ratios with those of $\Delta\alpha/\Delta\theta$ and $\Delta\alpha/\Delta\theta^2$, K11 '
            r'the soft beam with the stiff one.  (b)~The relative error of the paper\textquoteright s printed forms, '
            r'evaluated as printed, against the numerical solution of (12)--(15), and of our closed form.  '
            r'(c)~The largest pitch error of our closed form in Case~8 over spans growing from $\theta=0$, and '
            r'its ratio to that over 1/12 orbit; the last ratio is C8c.  Generated by '
            r'\texttt{scripts/claims\_tables.py measures}.}\label{t:clmeas}\end{table}}' + '\n')


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    cmd = argv[1]
    if cmd == 'budget':
        print(budget(argv[2:]))
    elif cmd == 'improved':
        print(improved(argv[2]))
    elif cmd == 'measures':
        sys.stdout.write(measures(argv[2]))
    elif cmd == 'numbers':
        sys.stdout.write(numbers(argv[2]))
    else:
        sys.exit(__doc__)


if __name__ == '__main__':
    main(sys.argv)
