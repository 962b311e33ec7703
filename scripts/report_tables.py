#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""report_tables.py -- LaTeX fragments for report.tex from slewvop outputs.

Standard library only.  Subcommands (each writes LaTeX to stdout):
  accuracy COMPARE.json...   accuracy table of the closed forms, all cases
  check CHECK.tsv            printed-versus-ours table of one case
  checksummary CHECK.tsv...  one summary line per case and the totals
  errata ERRATA.tsv [MATH.tsv]  the errata ledger (forms as math from MATH.tsv)
  errsource ERRATA.tsv       the errata counted by source, the sentence and the one-line table
  versions                   tool versions (gcc, GSL, gnuplot, pdfTeX, latexmk)
  accline COMPARE.json       one case's accuracy sentence
  casemarks CASE.ini...      TSV "case delta_theta_deg r_v length_ratio" for the maps
  verdict CHECK.tsv...       the honest count (inputs apart, each quantity once) as LaTeX macros
  warmup WARMUP.json         the warm-up's numbers as LaTeX macros (\\wu...)
  flips PAPER.tsv EXACT.tsv  the numbers that match with 4-decimal radians only
  matrix CHECK.tsv...        summary matrix: quantity class x case, a check mark or the ledger ids
  handover SOLVE.json        Exercise 7: the hand-over at Delta theta by the exercise's formulas (\\ho...)
"""
import json
import re
import subprocess
import sys

SPECIAL = {'\\': r'\textbackslash{}', '{': r'\{', '}': r'\}', '_': r'\_', '^': r'\^{}',
           '&': r'\&', '%': r'\%', '$': r'\$', '#': r'\#', '~': r'\textasciitilde{}',
           '<': r'\textless{}', '>': r'\textgreater{}'}  # OT1 roman has no < >: they print as ¡ ¿


def esc(s):
    return ''.join(SPECIAL.get(c, c) for c in s)


def sci(x):
    m, e = ('%.2e' % x).split('e')
    return r'$%s\times10^{%d}$' % (m, int(e))


def accuracy(paths):
    out = [r'\begin{center}\footnotesize\setlength{\tabcolsep}{4pt}\begin{tabular}{lrrrrrrrr}\toprule',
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


FIELD_WORDS = {'amp': 'amplitude', 'slope': 'slope', 'freq': 'frequency', 'phase': 'phase', 'coef': 'coefficient',
               'product': 'product', 'const': 'constant', 'omitted': 'the term'}


def mnum(x):
    """A printed number in math mode, as printed, with a true minus sign."""
    return x.replace('-', '-') if x.startswith('-') else x


def term_text(nums):
    """The printed term, rebuilt from its printed numbers {field: printed string}."""
    if 'omitted' in nums:
        return r'\text{(missing)}'
    if 'const' in nums:
        return mnum(nums['const'])
    out = ''
    if 'slope' in nums:
        amp = nums.get('amp', '')
        grp = r'(%s\theta %s %s)' % (nums['slope'], '-' if amp.startswith('-') else '+', amp.lstrip('-'))
        out = (mnum(nums['coef']) if 'coef' in nums else '') + grp
    else:
        out = mnum(nums.get('product') or nums.get('amp') or nums.get('coef') or '')
    if 'freq' in nums:
        ph = nums.get('phase')
        arg = nums['freq'] + r'\theta' + ('' if ph is None else (' - ' + ph[1:] if ph.startswith('-') else ' + ' + ph))
        out += r'\sin(%s)' % arg
    return out


def check(path):
    """Two columns (multicols) of small tables, one per printed term: the
    term, then each of its numbers (issue 20: half the pages of one longtable)."""
    rows, summary = read_check(path)
    terms = {}
    for r in rows:
        part = r[0].split('.')
        if r[0].startswith('header.'):
            continue
        key = '.'.join(part[:3]) if len(part) == 4 else '.'.join(part[:2])
        field = part[3] if len(part) == 4 else part[2]
        terms.setdefault(key, {})[field] = r[1]
    k = re.sub(r'.*?(\d+)\.tsv$', r'\1', path)
    cols = (r'@{}p{1.95cm}>{\raggedleft\arraybackslash}p{1.25cm}>{\raggedleft\arraybackslash}p{1.5cm}'
            r'>{\raggedleft\arraybackslash}p{1.1cm}@{\hspace{6pt}}l@{}')
    out = [r'\begin{center}\begin{minipage}{\textwidth}\captionof{table}[Case %s: every printed number]{Case %s: every '
           "number printed in the paper's Section~6 under" r' the term it belongs to, ours beside it '
           r'(\cmd{build/slewvop check cases/case%s.ini paper/case%s.printed}).}\label{t:check%s}\end{minipage}\end{center}'
           % (k, k, k, k, k),
           r'\begin{multicols}{2}\raggedcolumns\scriptsize\setlength{\tabcolsep}{3pt}\renewcommand{\arraystretch}{0.86}'
           r'\setlength{\parskip}{0pt}']
    groups, last, inputs = [], None, []
    for name, printed, ours, diff, verdict in rows:
        v = r'\textbf{%s}' % esc(verdict) if verdict != 'match' else 'match'
        part = name.split('.')
        if part[0] == 'header':  # the case's printed inputs: one line above the columns
            inputs.append(r'%s $%s$\,/\,$%s$ ($%s$%s)' % (esc(part[1]), printed, ours, diff,
                                                        '' if verdict == 'match' else ', ' + v))
            continue
        else:
            key = '.'.join(part[:3]) if len(part) == 4 else '.'.join(part[:2])
            field = part[3] if len(part) == 4 else part[2]
            word = FIELD_WORDS.get(field, esc(field))
            line = r'\psi' if part[1] == 'psi' else 'u'
            label = r'%s{:}\ %s' % (line, term_text(terms[key]))
            if part[0] == 'after':
                label = r'\text{after, }' + label
        if key != last:
            groups.append([r'\multicolumn{5}{@{}l@{}}{$%s$} \\' % label])
        last = key
        num = lambda x: ('$%s$' % x.replace('-', '-')) if re.match(r'^-?[\d.]+$', x) else esc(x)
        groups[-1].append(r'\hspace{0.8em}%s & %s & %s & %s & %s \\' % (word, num(printed), num(ours), num(diff), v))
    if inputs:  # before the columns
        allm = all(r[4] == 'match' for r in rows if r[0].startswith('header.'))
        out.insert(1, r'\noindent{\scriptsize\emph{Inputs}, printed\,/\,ours (diff%s): %s.}\par' % (
            '; all match' if allm else ', and the verdict where not a match', '; '.join(inputs)))
    # at most 5 rows a box, so that the columns break finely (a little space
    # above each term); the column heads in the first
    boxes = [(i == 0, g[i:i + 5]) for g in groups for i in range(0, len(g), 5)]
    for n, (first, b) in enumerate(boxes):
        out.append((r'\vspace{2pt}' if first and n else '') + r'\noindent\begin{tabular}{%s}' % cols)
        if n == 0:
            out.append(r'\toprule number & printed & ours & diff & verdict \\\midrule')
        out += b
        out.append(r'\end{tabular}\par')
    out.append(r'\noindent\rule{\linewidth}{0.4pt}\end{multicols}')
    out.append(r'\noindent\emph{%s.}' % esc(summary))
    return '\n'.join(out)


def flips(paper_path, exact_path):
    """The numbers that match with the paper's 4-decimal radians and not with
    exact radians: each quantity once, its printed value and both of ours."""
    pr, _ = read_check(paper_path)
    ex, _ = read_check(exact_path)
    exd = {r[0]: r for r in ex}
    seen, rows = set(), []
    for r in pr:
        e = exd.get(r[0])
        if r[4] != 'match' or not e or e[4] == 'match' or r[0].startswith('header.'):
            continue
        q = quantity(r[0])
        if q in seen:
            continue
        seen.add(q)
        part = r[0].split('.')
        rows.append((part, r[1], r[2], e[2], e[3]))
    out = ['%% generated by scripts/report_tables.py flips %s %s' % (paper_path, exact_path),
           r'\def\flipN{%d}' % len(rows),
           r'\def\flipTable{\begin{tabular}{llrrrr}\toprule',
           r'term & number & printed & 4-decimal radians & exact radians & diff (units) \\\midrule']
    for part, printed, ours, exact, diff in rows:
        mode = part[2]
        what = {'p': 'pitch mode', 'v': 'vibration mode', 'const': 'constant'}.get(mode, r'forcing $i=%s$' % mode[1:] if mode.startswith('f') else esc(mode))
        field = FIELD_WORDS.get(part[3], esc(part[3])) if len(part) == 4 else ''
        out.append(r'%s%s & %s & $%s$ & $%s$ & $%s$ & $%s$ \\' % ('after: ' if part[0] == 'after' else '', what, field, printed, ours, exact, diff))
    out.append(r'\bottomrule\end{tabular}}')
    return '\n'.join(out)


# check's summary line: N numbers, M match, E explained (IDs), O open (IDs)[, K UNEXPLAINED]
SUMMARY = (r'summary (\w+): (\d+) numbers: (\d+) match, (\d+) explained(?: \(([^)]*)\))?, (\d+) open(?: \(([^)]*)\))?'
           r'(?:, (\d+) UNEXPLAINED)?$')


def checksummary(paths):
    """Per case: numbers, matches, explained (misprint, OCR suspect, constant:
    with the ids), open (the U rows, with the ids), unexplained."""
    out = [r'\begin{center}\begin{tabular}{lrrp{4.2cm}p{3.6cm}r}\toprule',
           r'case & numbers & match & explained (ledger ids) & open (ledger ids) & unexplained \\\midrule']
    tot = [0, 0, 0, 0, 0]
    for p in paths:
        _, s = read_check(p)
        m = re.match(SUMMARY, s)
        if not m:
            sys.exit('report_tables: %s: no summary line' % p)
        tag, n, match, expl, eids, opn, oids, unexpl = m.groups()
        vals = [int(n), int(match), int(expl), int(opn), int(unexpl or 0)]
        tot = [a + b for a, b in zip(tot, vals)]
        out.append('%s & %d & %d & %d%s & %d%s & %d \\\\' % (
            tag, vals[0], vals[1], vals[2], ' (%s)' % esc(eids) if eids else '',
            vals[3], ' (%s)' % esc(oids) if oids else '', vals[4]))
    out.append(r'\midrule all & %d & %d & %d & %d & %d \\' % tuple(tot))
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


# ASCII names of the ledger's text and their LaTeX (whole words only)
TOKENS = {
    'psi0*': r'\psi_0^*', 'psi0': r'\psi_0', "psi~'": r"\tilde\psi'", 'psi~': r'\tilde\psi', "psi'": r"\psi'", 'psi': r'\psi',
    'omega_p*': r'\omega^*_p', 'omega_v*': r'\omega^*_v', 'omega_p': r'\omega_p', 'omega_v': r'\omega_v', 'omega': r'\omega',
    "gamma'_p": r"\gamma'_p", "gamma'_v": r"\gamma'_v", 'gamma_p(0)': r'\gamma_p(0)', 'gamma_v(0)': r'\gamma_v(0)',
    'gamma_p': r'\gamma_p', 'gamma_v': r'\gamma_v', 'gamma7': r'\gamma_7', 'gamma6': r'\gamma_6', 'gamma*': r'\gamma^*',
    'alpha_p': r'\alpha_p', 'alpha_v': r'\alpha_v', 'alpha0': r'\alpha_0', "alpha''": r"\alpha''", "alpha'": r"\alpha'", 'alpha': r'\alpha',
    "A'_p": r"A'_p", "A'_v": r"A'_v", 'A_p(0)': r'A_p(0)', 'A_v(0)': r'A_v(0)', 'A_p': r'A_p', 'A_v': r'A_v', 'A*': r'A^*',
    'Dtheta': r'\Delta\theta', 'Dalpha': r'\Delta\alpha', 'Delta': r'\Delta', 'theta': r'\theta', 'pi': r'\pi',
    'eps_l': r'\epsilon_l', 'eps3': r'\epsilon_3', 'eps': r'\epsilon', 'beta1': r'\beta_1', 'beta2': r'\beta_2', 'r_v': r'r_v',
    'C11': 'C_{11}', 'C12': 'C_{12}', 'C13': 'C_{13}', 'C14': 'C_{14}', 'C21': 'C_{21}', 'C22': 'C_{22}', 'C23': 'C_{23}', 'C24': 'C_{24}',
    'A14': 'A_{14}', 'A15': 'A_{15}', 'A16': 'A_{16}', 'A24': 'A_{24}', 'A25': 'A_{25}', 'A26': 'A_{26}',
    'F3': 'F_3', 'G3': 'G_3', 'M12': r'\mathcal M_{12}', 'M21': r'\mathcal M_{21}',
    '^2': '^2', '<': '<', '>': '>', 'omega5': r'\omega_5', 'omega9': r'\omega_9',
}
_TOK = re.compile('|'.join(re.escape(k) for k in sorted(TOKENS, key=len, reverse=True)))
_NUM = re.compile(r'-\d+(?:\.\d+)?(?:e[-+]?\d+)?|\d+\.\d+(?:e[-+]?\d+)?|\d+e[-+]?\d+')  # not plain integers
# references to notes outside the repository, replaced by what they stand for
OUTSIDE = [(re.compile(r',? ?paper-notes,? rule 5'), ", the paper's own assumption before (46)"),
           (re.compile(r'report section 5'), 'Section 8')]


def tex_number(m):
    x = m
    mant, _, exp = x.partition('e')
    mant = mant.replace('-', '{-}') if mant.startswith('-') else mant
    return '$%s\\times10^{%d}$' % (mant, int(exp)) if exp else '$%s$' % mant


def prose(text):
    """Ledger text as LaTeX: its ASCII names as symbols, numbers with true minus
    signs and x10^n, the rest escaped."""
    for rx, rep in OUTSIDE:
        text = rx.sub(rep, text)
    out, i = [], 0
    while i < len(text):
        prev = text[i - 1] if i else ' '
        m = _TOK.match(text, i)
        if m and not prev.isalpha():
            end = m.end()
            if not (m.group()[-1].isalnum() and end < len(text) and text[end].isalnum()):
                out.append('$%s$' % TOKENS[m.group()])
                i = end
                continue
        n = _NUM.match(text, i)
        if n and not (prev.isalnum() or prev in '._'):
            out.append(tex_number(n.group()))
            i = n.end()
            continue
        out.append(esc(text[i]))
        i += 1
    s = ''.join(out).replace('$$', '')
    return re.sub(r'\$(\s*[=+/]\s*)\$', r'\1', s)  # "$a$ = $b$" -> "$a = b$"


def errata_math(path):
    rows = {}
    try:
        for line in open(path, encoding='utf-8'):
            if line.startswith('#') or not line.strip():
                continue
            f = line.rstrip('\n').split('\t')
            rows[f[0]] = (f[1], f[2])
    except OSError:
        pass
    return rows


def u1_table(printed, evidence):
    """U1's evidence as a table: printed, ours, (47) integrated, and the pitch error
    with either set of rates, Cases 1-4 (numbers from the ledger row)."""
    def four(label, text):
        m = re.search(re.escape(label) + r'\s*=\s*([-\d.]+), ([-\d.]+), ([-\d.]+), ([-\d.]+)', text)
        return list(m.groups()) if m else None
    rows = [("$A'_p$ printed", four("A'_p", printed)), ("$A'_p$ ours, (50)", four("A'_p", evidence)),
            ("$A'_p$, (47) integrated over the slew", four("A'_p", evidence.split('no averaging')[-1]) if 'no averaging' in evidence else None),
            ("$\\omega_p+\\gamma'_p$ printed", four("omega_p+gamma'_p", printed)),
            ("$\\omega_p+\\gamma'_p$ ours", four("omega_p+gamma'_p", evidence))]
    m = re.search(r'all four cases \(([-\de.]+), ([-\de.]+), ([-\de.]+), ([-\de.]+) rad; with the printed [^)]*? ([-\de.]+), ([-\de.]+), ([-\de.]+), ([-\de.]+)\)', evidence)
    if m:
        rows.append(('pitch error during the slew, our rates (rad)', list(m.groups()[:4])))
        rows.append(('pitch error during the slew, printed rates (rad)', list(m.groups()[4:])))
    if any(r[1] is None for r in rows):
        return None
    gain = [r'\csname uonegain%d\endcsname' % k for k in (1, 2, 3, 4)]
    out = [r'\begin{center}\small\begin{tabular}{lrrrr}\toprule & Case 1 & Case 2 & Case 3 & Case 4 \\\midrule']
    for label, vals in rows:
        out.append(label + ' & ' + ' & '.join(tex_number(v) for v in vals) + r' \\')
    out.append(r'our rates\' pitch error smaller by (\%, measured) & ' + ' & '.join(gain) + r' \\')
    out.append(r'\bottomrule\end{tabular}\end{center}')
    return '\n'.join(out)


def errata(path, mathpath=None):
    math = errata_math(mathpath) if mathpath else {}
    kinds = {'equation': 'equation erratum', 'misprint': 'misprinted number', 'open': 'open question'}
    out = []
    for f in errata_rows(path):
        ident, kind, where, covers, printed, used, evidence, test, source, reason = f
        out.append(r'\paragraph{%s} %s, %s; source: %s.' % (esc(ident), prose(where), kinds.get(kind, esc(kind)), esc(source)))
        if ident in math:
            p, u = math[ident]
            out.append(r'\begin{align*}\text{printed:}\quad&%s\\\text{used:}\quad&%s\end{align*}' % (p, u))
        else:
            out.append(r'\emph{Printed:} %s.  \emph{Used:} %s.' % (prose(printed), prose(used)))
        table = u1_table(printed, evidence) if ident == 'U1' else None
        out.append(r'\emph{Evidence:} %s.' % prose(evidence).rstrip('.'))
        if table:
            out.append(r'In numbers: Table~\ref{t:u1}.')
        out.append(r'\emph{Test:} \texttt{%s}.' % esc(test))
        if table:  # the float after the paragraph, never between the words of a sentence
            out.append('\n' + r'\begin{table}[htbp]\centering' + table.replace(r'\begin{center}', '').replace(r'\end{center}', '') +
                       r'\caption[U1: the during-slew rates]{U1: the during-slew rates, printed and ours, and what each set gives against '
                       r'the numerical solution (the last row: \cmd{scripts/report\_tables.py u1win}).  Regenerate: '
                       r'\cmd{build/tests/test\_errata} (row U1).}\label{t:u1}\end{table}')
    return '\n'.join(out)


SOURCES = ('paper', 'ocr-suspect', 'undecidable', 'open')
GROUPS = (('E', 'printed equations that need a correction'), ('N', 'misprinted numbers'),
          ('A', 'constant of the authors\' program'), ('U', 'open questions'),
          ('D', 'statements of the model that its derivation corrects'))


def errata_rows(path):
    rows = []
    for line in open(path, encoding='utf-8'):
        line = line.rstrip('\n')
        if not line or line.startswith('#') or line.startswith('id\t'):
            continue
        f = line.split('\t')
        if len(f) != 10 or f[8] not in SOURCES or not f[9].strip():
            sys.exit('report_tables: %s: row %s: 10 columns, a source of %s and its reason' % (path, f[0], '|'.join(SOURCES)))
        rows.append(f)
    return rows


def errsource(path):
    """The errata counted by source (paper | ocr-suspect | undecidable | open), for
    the abstract and the verdict, and the one-line table of the article."""
    rows = errata_rows(path)
    name = {'paper': 'Paper', 'ocr-suspect': 'Ocr', 'undecidable': 'Undecidable', 'open': 'Open'}
    out = ['% generated by scripts/report_tables.py errsource from paper/errata.tsv: do not edit']
    out.append(r'\providecommand{\ErrSrcN}{%d}' % len(rows))
    for s in SOURCES:
        out.append(r'\providecommand{\ErrSrc%s}{%d}' % (name[s], sum(1 for r in rows if r[8] == s)))
    count = {}
    for g, _ in GROUPS:
        grp = [r for r in rows if r[0].startswith(g)]
        count[g] = (len(grp), {s: sum(1 for r in grp if r[8] == s) for s in SOURCES},
                    {s: [r[0] for r in grp if r[8] == s] for s in SOURCES})
        for s in SOURCES:
            out.append(r'\providecommand{\ErrSrc%s%s}{%d}' % (g, name[s], count[g][1][s]))
        out.append(r'\providecommand{\ErrSrc%sN}{%d}' % (g, len(grp)))
    def three(g):
        n, c, ids = count[g]
        part = []
        if c['paper']:
            part.append('%d the paper\'s (%s)' % (c['paper'], ', '.join(ids['paper'])))
        if c['ocr-suspect']:
            part.append('%d likely confusions of the OCR transcription (%s)' % (c['ocr-suspect'], ', '.join(ids['ocr-suspect'])))
        if c['undecidable']:
            part.append('%d undecidable from a text copy (%s)' % (c['undecidable'], ', '.join(ids['undecidable'])))
        return ', '.join(part[:-1]) + ' and ' + part[-1] if len(part) > 1 else part[0]
    sent = ('Of the %d printed equations that need a correction before they give the printed numbers, %s; '
            'of the %d printed numbers that are wrong, %s.' % (count['E'][0], three('E'), count['N'][0], three('N')))
    out.append(r'\providecommand{\ErrSrcSentence}{%s}' % sent)
    t = [r'\providecommand{\ErrSrcTable}{\begin{center}\footnotesize\setlength{\tabcolsep}{3pt}',
         r'\begin{longtable}{@{}>{\raggedright}p{0.7cm}>{\raggedright}p{4.3cm}>{\raggedright}p{1.7cm}>{\raggedright\arraybackslash}p{9.6cm}@{}}',
         r'\caption[The errata ledger by source]{The errata ledger, one line a row: where, the source of the difference '
         r'(\emph{paper}: an identity or a recomputation decides it whatever the glyphs; \emph{ocr-suspect}: a confusion '
         r'of the transcription explains it; \emph{undecidable}: a text copy cannot tell; \emph{open}), and why '
         r'(\texttt{paper/errata.tsv}, columns \texttt{source}, \texttt{source\_reason}; each row in full in '
         r'Appendix~\ref{a:errata}).}\label{t:errsource}\\\toprule',
         r'id & where & source & why \\\midrule\endfirsthead',
         r'\toprule id & where & source & why \\\midrule\endhead',
         r'\bottomrule\endfoot']
    for r in rows:
        t.append(r'%s & %s & %s & %s\\' % (esc(r[0]), prose(r[2]), r[8], prose(r[9])))
    t.append(r'\end{longtable}\end{center}}')
    out += t
    return '\n'.join(out) + '\n'


def first_line(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, check=False)
        return (r.stdout or r.stderr).splitlines()[0].strip()
    except (OSError, IndexError):
        return 'not found'


def versions():
    items = [('C compiler', ['cc', '--version']), ('GSL', ['pkg-config', '--modversion', 'gsl']),
             ('gnuplot', ['gnuplot', '--version']), ('pdfTeX', ['pdftex', '--version']),
             ('latexmk', ['latexmk', '--version']), ('Python', [sys.executable, '--version'])]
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


SHARED = ('slope', 'amp', 'freq', 'phase')  # p/v fields printed in both the psi and the u line


def quantity(name):
    """The quantity a printed number stands for: the psi and u lines print the
    same free-mode amplitude, slope, frequency and phase, and the same forcing
    frequency and phase; a forced amplitude, a mode ratio or a constant is its
    line's own."""
    part = name.split('.')
    if len(part) == 4 and part[0] in ('during', 'after'):
        sec, line, term, field = part
        if (term in ('p', 'v') and field in SHARED) or (term.startswith('f') and field in ('freq', 'phase')):
            return '%s.%s.%s' % (sec, term, field)
    return name


def quantities(path):
    """{quantity: [verdicts of its printings]} of one check TSV, inputs (header.*) apart."""
    rows, _ = read_check(path)
    q = {}
    for r in rows:
        if not r[0].startswith('header.'):
            q.setdefault(quantity(r[0]), []).append(r[4])
    return q


def classify(verdicts):
    """match: every printing matches; misprint: some printing is a misprint row (N),
    the rest match; open: an open row (U) explains a printing."""
    if all(v == 'match' for v in verdicts):
        return 'match'
    if all(v == 'match' or v.startswith('N') for v in verdicts):
        return 'misprint'
    return 'open'


def count_line(path):
    """check's own honest count ("# count caseN: ... N computed numbers counted
    once ..., M match"), or None when the check output has none."""
    for line in open(path, encoding='utf-8'):
        m = re.match(r'# count \w+: (\d+) printed inputs.*?; (\d+) computed numbers counted once.*?, (\d+) match', line)
        if m:
            return tuple(int(x) for x in m.groups())
    return None


def verdict(paths):
    """LaTeX macros for the verdict: inputs apart, each number once (check's own
    count when it gives one, else the quantity rule of this script).  Paths after
    '--' are the same cases checked with the authors' constants."""
    if '--' in paths:
        k = paths.index('--')
        paths, authors = paths[:k], paths[k + 1:]
    else:
        authors = []
    printed = inputs = once = match = 0
    ids = {}
    for p in paths:
        rows, _ = read_check(p)
        printed += len(rows)
        inputs += sum(1 for r in rows if r[0].startswith('header.'))
        for r in rows:
            if r[4] != 'match':
                ids[r[4]] = ids.get(r[4], 0) + 1
        c = count_line(p)
        if c:
            once += c[1]
            match += c[2]
        else:
            q = quantities(p)
            once += len(q)
            match += sum(1 for v in q.values() if classify(v) == 'match')
    amatch = 0
    for p in authors:
        c = count_line(p)
        if c:
            amatch += c[2]
        else:
            amatch += sum(1 for v in quantities(p).values() if classify(v) == 'match')
    order = sorted(ids, key=lambda x: (x[0], int(re.sub(r'\D', '', x) or 0)))
    out = ['%% generated by scripts/report_tables.py verdict from %s' % ' '.join(paths + authors),
           r'\def\vPrinted{%d}\def\vInputs{%d}\def\vQuantities{%d}\def\vMatch{%d}\def\vExplained{%d}' % (
               printed, inputs, once, match, once - match),
           r'\def\vAuthorsMatch{%s}\def\vCases{%d}' % (amatch if authors else '?', len(paths)),
           r'\def\vPct{%d}\def\vAuthorsPct{%s}' % (round(100 * match / once), round(100 * amatch / once) if authors else '?'),
           r'\def\vIds{%s}' % ', '.join('%s (%d)' % (i, ids[i]) for i in order)]
    return '\n'.join(out)


CLASSES = [  # (label, test on the quantity name)
    (r'forcing frequencies $\omega_i$ (30)', lambda q: q.startswith('during.f') and q.endswith('.freq')),
    (r'forcing phases $\gamma_i$ (30)', lambda q: q.startswith('during.f') and q.endswith('.phase')),
    (r'forced amplitudes $A_{1i}$, $A_{2i}$ (44)--(45)', lambda q: '.f' in q and (q.endswith('.amp') or q.endswith('.omitted'))),
    (r'static offsets, $A^*_{13}$, $A^*_{23}$ (53)', lambda q: q.endswith('.const')),
    (r'mode ratios $\alpha_p$, $\alpha_v$ (43)', lambda q: q.startswith('during') and (q.endswith('.coef') or q.endswith('.product'))),
    (r'initial amplitudes $A_p(0)$, $A_v(0)$', lambda q: q in ('during.p.amp', 'during.v.amp')),
    (r'initial phases $\gamma_p(0)$, $\gamma_v(0)$', lambda q: q in ('during.p.phase', 'during.v.phase')),
    (r"amplitude rates $A'_p$, $A'_v$ (50)", lambda q: q.endswith('.slope')),
    (r"pitch frequency $\omega_p+\gamma'_p$ (50)", lambda q: q == 'during.p.freq'),
    (r"vibration frequency $\omega_v+\gamma'_v$ (50)", lambda q: q == 'during.v.freq'),
    (r'after: pitch frequency $\omega^*_p+\gamma^{\prime*}_p$', lambda q: q == 'after.p.freq'),
    (r'after: vibration frequency $\omega^*_v+\gamma^{\prime*}_v$', lambda q: q == 'after.v.freq'),
    (r'after: amplitudes $A^*_p$, $A^*_v$, $\alpha^*_pA^*_v$', lambda q: q.startswith('after') and (q.endswith('.amp') or q.endswith('.product'))),
    (r'after: phases $\gamma^*_p$, $\gamma^*_v$', lambda q: q.startswith('after') and q.endswith('.phase')),
]


def matrix(paths):
    cases = [quantities(p) for p in paths]
    names = [re.sub(r'.*check(\d+)\.tsv$', r'\1', p) for p in paths]
    out = [r'\begin{tabular}{@{}l' + 'c' * len(paths) + '@{}}\\toprule',
           'quantity (equation) & ' + ' & '.join('Case %s' % n for n in names) + r' \\\midrule']
    seen = set()
    for label, test in CLASSES:
        cells = []
        for q in cases:
            vs = [v for k, vv in q.items() if test(k) for v in vv]
            seen.update(k for k in q if test(k))
            if not vs:
                cells.append('--')
            elif all(v == 'match' for v in vs):
                cells.append(r'\checkmark')
            else:
                ids = sorted(set(v for v in vs if v != 'match'))
                cells.append(', '.join(ids) + ('' if 'match' not in vs else r' (\checkmark\,%d/%d)' % (vs.count('match'), len(vs))))
        out.append(label + ' & ' + ' & '.join(cells) + r' \\')
    missing = set(k for q in cases for k in q) - seen
    if missing:
        sys.exit('report_tables: matrix: no class for %s' % ', '.join(sorted(missing)))
    out.append(r'\bottomrule\end{tabular}')
    return '\n'.join(out)


def num(x, digits=3):
    """A number for running text: true minus, x10^n for small or large values."""
    if x == 0:
        return '0'
    if 1e-3 <= abs(x) < 1e4:
        s = '%.*g' % (digits, x)
    else:
        m, e = ('%.*e' % (digits - 1, x)).split('e')
        s = r'%s\times10^{%d}' % (m, int(e))
    return s.replace('-', '{-}') if s.startswith('-') else s


def warmupex(path):
    """\\wx... macros: the warm-up's derivation exercise (another oscillator, `slewvop
    warmup --omega ... --format json`): the problem, A(0), gamma(0) and the rates by
    quadrature beside the closed form the reader derives."""
    d = json.load(open(path))
    p, r = d['problem'], d['rates']
    out = ['%% generated by scripts/report_tables.py warmupex from %s' % path]
    mac = {'Omega': p['omega'], 'Eps': p['eps'], 'Mu': p['mu'], 'Beta': p['beta'], 'Xo': p['x0'], 'Vo': p['v0'],
           'Ao': d['a0'], 'Go': d['gamma0'], 'Da': r['da'], 'Dg': r['dgamma'], 'DaClosed': r['da_closed'],
           'DgClosed': r['dgamma_closed']}
    for k, v in mac.items():
        out.append(r'\def\wx%s{%s}' % (k, num(v, 6)))
    rel = max(abs(r['da'] - r['da_closed']) / abs(r['da_closed']), abs(r['dgamma'] - r['dgamma_closed']) / abs(r['dgamma_closed']))
    out.append(r'\def\wxRel{%s}' % num(rel, 2))
    return '\n'.join(out)


def warmup(path):
    d = json.load(open(path))
    r, w, m = d['rates'], d['windows'], d['max_error']
    out = ['%% generated by scripts/report_tables.py warmup from %s' % path]
    mac = {'Eps': d['problem']['eps'], 'Mu': d['problem']['mu'], 'Beta': d['problem']['beta'],
           'Small': d['small_parameter'], 'Da': r['da'], 'Dg': r['dgamma'],
           'ErrGen': m['generating'], 'ErrMethod': m['method'], 'ErrFirst': m['method_first_period'],
           'ErrAvg': m['averaged']}
    for k, v in mac.items():
        out.append(r'\def\wu%s{%s}' % (k, num(v, 4)))
    names = ['A', 'B', 'C', 'D']
    for i, x in enumerate(w):
        out.append(r'\def\wuWin%s{%s}\def\wuWinDa%s{%s}\def\wuWinDg%s{%s}' % (
            names[i], num(x['periods'], 3), names[i], num(x['da'], 3), names[i], num(x['dgamma'], 3)))
    return '\n'.join(out)


def u1win(path):
    """\\uonewin: by how much the closed form with our during-slew rates (50) beats the one
    with the printed A'_p, omega_p+gamma'_p (ledger row U1), from the output of
    build/tests/test_errata: the largest during-slew pitch error against the numerical
    solution (401 points), ours X and printed Y, Cases 1-4; the gain is (Y - X)/Y."""
    got = {}
    for line in open(path, encoding='utf-8'):
        m = re.match(r'(PASS|FAIL) U1 case(\d): max \|psi error\| during the slew.*observed ([-\d.e+]+) < bound ([-\d.e+]+)', line)
        if m:
            got[int(m.group(2))] = (float(m.group(3)), float(m.group(4)))
    if sorted(got) != [1, 2, 3, 4]:
        sys.exit('report_tables: %s: no U1 pitch errors of Cases 1-4' % path)
    gain = [(got[k][1] - got[k][0]) / got[k][1] for k in (1, 2, 3, 4)]
    wins = sum(g > 0 for g in gain)
    pct = ['%.1f' % (100 * g) if abs(g) < 0.1 else '%.0f' % (100 * g) for g in gain]
    where = 'all four cases' if wins == 4 else '%d of the four cases' % wins
    out = [r'% generated by scripts/report_tables.py u1win from build/tests/test_errata (row U1)',
           r'\def\uonewin{the smaller during-slew pitch error in %s, by %s\,\%%, %s\,\%%, %s\,\%% and %s\,\%% '
           r'of the error with the printed rates (Cases 1--4)}' % tuple([where] + pct)]
    for k in (1, 2, 3, 4):
        out.append(r'\expandafter\def\csname uonegain%d\endcsname{%s}' % (k, pct[k - 1]))
    return '\n'.join(out)


def handover(path):
    """Exercise 7's numbers, from the program: the state of (51) at Delta theta
    (solve --format json, after.start), split into the after-slew modes, and the
    amplitudes and phases of (52) by the exercise's formulas, beside the ones the
    program prints (after.A_p, gamma_p, A_v, gamma_v): a second route."""
    import math
    d = json.load(open(path))
    a, dt = d['after'], d['inputs']['delta_theta']
    psi, dpsi, u, du = a['start']
    ap, av = a['alpha_p'], a['alpha_v']
    det = 1 - ap * av
    x, y = psi - a['psi0'] - a['A13'], u - a['A23']
    p, v = (x - ap * y) / det, (-av * x + y) / det
    dp, dv = (dpsi - ap * du) / det, (-av * dpsi + du) / det
    out, diff = [r'% generated by scripts/report_tables.py handover from solve --format json (Exercise 7)'], 0.0
    for m, q, dq in (('p', p, dp), ('v', v, dv)):
        w, dg = a['omega_' + m], a['dgamma_' + m]
        A = math.hypot(q, dq / w)
        g = math.atan2(q, dq / w) - (w + dg) * dt
        turns = round((g - a['gamma_' + m]) / (2 * math.pi))
        g -= 2 * math.pi * turns
        diff = max(diff, abs(A - a['A_' + m]), abs(g - a['gamma_' + m]))
        for name, val in (('A', A), ('G', g), ('Q', q), ('DQ', dq), ('W', w)):
            out.append(r'\def\ho%s%s{%s}' % (name, m, num(val, 6)))
        out.append(r'\def\hoTurns%s{%d}' % (m, -turns))
        out.append(r'\def\hoProg%s{%s}' % (m, r'A^*_%s=%s,\ \gamma^*_%s=%s' % (m, num(a['A_' + m], 6), m, num(a['gamma_' + m], 6))))
    for name, val in (('Psi', psi), ('DPsi', dpsi), ('U', u), ('DU', du), ('Cpsi', a['psi0'] + a['A13']), ('Cu', a['A23']),
                      ('Alp', ap), ('Alv', av)):
        out.append(r'\def\ho%s{%s}' % (name, num(val, 6)))
    out.append(r'\def\hoDiff{%s}' % (sci(diff).strip('$') if diff > 0 else '0'))
    return '\n'.join(out)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    cmd, args = argv[1], argv[2:]
    fn = {'accuracy': lambda: accuracy(args), 'check': lambda: check(args[0]),
          'checksummary': lambda: checksummary(args), 'errata': lambda: errata(args[0], args[1] if len(args) > 1 else None), 'errsource': lambda: errsource(args[0]),
          'versions': versions, 'casemarks': lambda: casemarks(args), 'accline': lambda: accline(args[0]),
          'verdict': lambda: verdict(args), 'matrix': lambda: matrix(args),
          'warmup': lambda: warmup(args[0]), 'warmupex': lambda: warmupex(args[0]), 'u1win': lambda: u1win(args[0]),
          'flips': lambda: flips(args[0], args[1]), 'handover': lambda: handover(args[0])}.get(cmd)
    if fn is None:
        sys.exit('report_tables: unknown subcommand %r' % cmd)
    sys.stdout.write(fn() + '\n')


if __name__ == '__main__':
    main(sys.argv)
