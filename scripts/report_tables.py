#!/usr/bin/env python3
"""report_tables.py -- LaTeX fragments for report.tex from slewvop outputs.

Standard library only.  Subcommands (each writes LaTeX to stdout):
  accuracy COMPARE.json...   accuracy table of the closed forms, all cases
  check CHECK.tsv            printed-versus-ours table of one case
  checksummary CHECK.tsv...  one summary line per case and the totals
  errata ERRATA.tsv          the errata ledger
  versions                   tool versions (gcc, GSL, gnuplot, pdfTeX, latexmk)
  accline COMPARE.json       one case's accuracy sentence
  casemarks CASE.ini...      TSV "case delta_theta_deg r_v length_ratio" for the maps
"""
import json
import re
import subprocess
import sys

SPECIAL = {'\\': r'\textbackslash{}', '{': r'\{', '}': r'\}', '_': r'\_', '^': r'\^{}',
           '&': r'\&', '%': r'\%', '$': r'\$', '#': r'\#', '~': r'\textasciitilde{}'}


def esc(s):
    return ''.join(SPECIAL.get(c, c) for c in s)


def sci(x):
    m, e = ('%.2e' % x).split('e')
    return r'$%s\times10^{%d}$' % (m, int(e))


def accuracy(paths):
    out = [r'\begin{center}\small\begin{tabular}{lrrrrrrrr}\toprule',
           r' & \multicolumn{4}{c}{$\psi$ (rad)} & \multicolumn{4}{c}{$u$} \\',
           r'\cmidrule(lr){2-5}\cmidrule(lr){6-9}',
           r'case & max (51)-(52) & RMS & max (40) & rel. & max (51)-(52) & RMS & max (40) & rel. \\\midrule']
    for p in paths:
        d = json.load(open(p))
        name = re.sub(r'.*case(\d+)\.ini$', r'\1', d['case'])
        row = [name]
        for k in ('psi', 'u'):
            row += [sci(d[k]['max']), sci(d[k]['rms']), sci(d['linear'][k]['max']), '%.3f' % d[k]['relative']]
        out.append(' & '.join(row) + r' \\')
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


def accline(path):
    d = json.load(open(path))
    def part(k):
        x, l = d[k], d['linear'][k]
        return (r'max %s (during the slew %s, after %s), RMS %s; linear (40) max %s' %
                (sci(x['max']), sci(x['max_during']), sci(x['max_after']), sci(x['rms']), sci(l['max'])))
    return (r'\noindent\emph{Accuracy against the numerical solution over 1/12 orbit} (\cmd{slewvop compare}): '
            r'$\psi$: %s rad; $u$: %s.' % (part('psi'), part('u')))


def read_check(path):
    rows, summary = [], ''
    for line in open(path, encoding='utf-8'):
        line = line.rstrip('\n')
        if line.startswith('# summary'):
            summary = line[2:]
        if not line or line.startswith('#'):
            continue
        rows.append(line.split('\t'))
    return rows, summary


def check(path):
    rows, summary = read_check(path)
    out = [r'\begin{longtable}{llllr}\toprule',
           r'number & printed & ours & diff (units) & verdict \\\midrule\endhead']
    for name, printed, ours, diff, verdict in rows:
        v = r'\textbf{%s}' % esc(verdict) if verdict != 'match' else 'match'
        out.append(r'\texttt{%s} & %s & %s & %s & %s \\' % (esc(name), esc(printed), esc(ours), esc(diff), v))
    out.append(r'\bottomrule\end{longtable}')
    out.append(r'\noindent\emph{%s.}' % esc(summary))
    return '\n'.join(out)


def checksummary(paths):
    out = [r'\begin{center}\begin{tabular}{lrrrr}\toprule',
           r'case & numbers & match & explained by the ledger & unexplained \\\midrule']
    tot = [0, 0, 0, 0]
    for p in paths:
        _, s = read_check(p)
        m = re.match(r'summary (\w+): (\d+) numbers: (\d+) match, (\d+) explained by the ledger, (\d+) UNEXPLAINED', s)
        if not m:
            sys.exit('report_tables: %s: no summary line' % p)
        vals = [int(x) for x in m.groups()[1:]]
        tot = [a + b for a, b in zip(tot, vals)]
        out.append('%s & %d & %d & %d & %d \\\\' % ((m.group(1),) + tuple(vals)))
    out.append(r'\midrule all & %d & %d & %d & %d \\' % tuple(tot))
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


def errata(path):
    out = [r'\begin{small}\begin{longtable}{p{0.05\textwidth}p{0.14\textwidth}p{0.17\textwidth}p{0.17\textwidth}p{0.36\textwidth}}\toprule',
           r'id & where & printed & what we use & evidence (and test) \\\midrule\endhead']
    for line in open(path, encoding='utf-8'):
        line = line.rstrip('\n')
        if not line or line.startswith('#') or line.startswith('id\t'):
            continue
        f = line.split('\t')
        if len(f) != 8:
            sys.exit('report_tables: %s: a row without 8 columns' % path)
        ident, kind, where, covers, printed, used, evidence, test = f
        out.append(r'\textbf{%s} & %s (%s) & %s & %s & %s \emph{[%s]} \\' % (
            esc(ident), esc(where), esc(kind), esc(printed), esc(used), esc(evidence), esc(test)))
    out.append(r'\bottomrule\end{longtable}\end{small}')
    return '\n'.join(out)


def first_line(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, check=False)
        return (r.stdout or r.stderr).splitlines()[0].strip()
    except (OSError, IndexError):
        return 'not found'


def versions():
    items = [('C compiler', ['cc', '--version']), ('GSL', ['pkg-config', '--modversion', 'gsl']),
             ('gnuplot', ['gnuplot', '--version']), ('pdfTeX', ['pdftex', '--version']),
             ('latexmk', ['latexmk', '--version'])]
    out = [r'\begin{center}\small\begin{tabular}{ll}\toprule tool & version \\\midrule']
    for name, cmd in items:
        out.append(r'%s & \texttt{%s} \\' % (name, esc(first_line(cmd))))
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


def casemarks(paths):
    import configparser
    out = []
    for p in paths:
        cp = configparser.ConfigParser(inline_comment_prefixes=(';', '#'))
        cp.read(p)
        k = re.sub(r'.*case(\d+)\.ini$', r'\1', p)
        dt = cp['slew']['delta_theta'].split()
        deg = float(dt[0]) if dt[1] == 'deg' else float(dt[0]) * 180 / 3.141592653589793
        out.append('%s\t%g\t%g\t%g' % (k, deg, float(cp['spacecraft']['r_v']), float(cp['spacecraft']['length_ratio'])))
    return '\n'.join(out)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    cmd, args = argv[1], argv[2:]
    fn = {'accuracy': lambda: accuracy(args), 'check': lambda: check(args[0]),
          'checksummary': lambda: checksummary(args), 'errata': lambda: errata(args[0]),
          'versions': versions, 'casemarks': lambda: casemarks(args), 'accline': lambda: accline(args[0])}.get(cmd)
    if fn is None:
        sys.exit('report_tables: unknown subcommand %r' % cmd)
    sys.stdout.write(fn() + '\n')


if __name__ == '__main__':
    main(sys.argv)
