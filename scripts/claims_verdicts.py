#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""claims_verdicts.py -- the paper's claims as data, turned into verdicts.

paper/claims.tsv holds, one row per claim: where the paper makes it, the quoted
sentence, the command that measures it, an expression that reads the measured
number from the report's data, the threshold(s) and the rule.  This script
evaluates every expression, applies the rule and writes the verdicts; no
verdict word is written by hand anywhere in the report.

The rule (columns rule, holds, limits):
  rule le:  value <= holds            -> holds
            value <= limits           -> holds within stated limits (the column stated_limits says which)
            otherwise                 -> fails
  rule ge:  the same with >=.
  limits '-': no middle band.
Sensitivity: each verdict again with both thresholds halved and doubled (the
columns at x1/2 and x2 of the table); the claims whose verdict changes there
are named in \\ClaimsFlips.

Usage:
  claims_verdicts.py tsv  CLAIMS.tsv DATA          id, value, verdict, verdict at x1/2, at x2 per claim (for tests)
  claims_verdicts.py tex  CLAIMS.tsv DATA          LaTeX: \\clverdict{ID}, \\clvalue{ID}, the tally
                                                    macros, \\ClaimsAbstract, \\ClaimsVerdictList, \\ClaimsTable
  claims_verdicts.py quotes CLAIMS.tsv PAPER.txt   every quoted sentence is in the paper (exit 1 if not)
Options (before the subcommand's arguments): --only ID,ID,...  evaluate these rows only.

DATA is build/report: the expressions read data/*.json, data/claims/*, tex/*.tex.
Standard library only."""
import json
import math
import os
import re
import sys

COLUMNS = ['id', 'where', 'claim', 'quote', 'measure', 'value', 'unit', 'rule', 'holds', 'limits', 'stated_limits', 'abstract',
           'kind']
VERDICTS = ('holds', 'holds within stated limits', 'fails')
KINDS = ('result', 'data', 'ours')   # a finding of the paper; a statement of the case data; a finding of ours


def read_claims(path):
    rows = []
    with open(path, encoding='utf-8') as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip('\n')
            if not line.strip() or line.startswith('#'):
                continue
            cells = line.split('\t')
            if cells[0] == 'id':
                if cells != COLUMNS:
                    sys.exit('claims_verdicts: %s:%d: header: expected %s' % (path, n, ' '.join(COLUMNS)))
                continue
            if len(cells) != len(COLUMNS):
                sys.exit('claims_verdicts: %s:%d: %d columns, expected %d' % (path, n, len(cells), len(COLUMNS)))
            r = dict(zip(COLUMNS, cells))
            r['line'] = n
            if r['kind'] not in KINDS:
                sys.exit('claims_verdicts: %s:%d: kind: %r is not result, data or ours' % (path, n, r['kind']))
            if r['rule'] not in ('le', 'ge'):
                sys.exit('claims_verdicts: %s:%d: rule: %r is not le or ge' % (path, n, r['rule']))
            # issue 26.11: one row per id, finite numeric thresholds (a nan made every
            # comparison false: "fails"; a word, a traceback)
            first = next((o['line'] for o in rows if o['id'] == r['id']), None)
            if first is not None:
                sys.exit('claims_verdicts: %s:%d: id: %s given twice (first at line %d)' % (path, n, r['id'], first))
            for col in ('holds', 'limits'):
                if col == 'limits' and r[col] == '-':
                    continue
                try:
                    t = float(r[col])
                except ValueError:
                    t = None
                if t is None or not math.isfinite(t):
                    sys.exit('claims_verdicts: %s:%d: %s: %r is not a finite number%s'
                             % (path, n, col, r[col], " or '-'" if col == 'limits' else ''))
            rows.append(r)
    return rows


class Data:
    """the functions the value expressions may call; each reads one file of DATA."""

    def __init__(self, root):
        self.root = root
        self.cache = {}

    def path(self, rel):
        return os.path.join(self.root, rel)

    def json(self, rel):
        if rel not in self.cache:
            with open(self.path(rel)) as f:
                self.cache[rel] = json.load(f)
        return self.cache[rel]

    def text(self, rel):
        if rel not in self.cache:
            with open(self.path(rel), encoding='utf-8') as f:
                self.cache[rel] = f.read()
        return self.cache[rel]

    def tsv(self, rel):
        """rows of a TSV whose last '#' line names the columns."""
        key = ('tsv', rel)
        if key not in self.cache:
            head, rows = None, []
            for line in self.text(rel).splitlines():
                if line.startswith('#'):
                    head = line[1:].split()
                    continue
                rows.append(dict(zip(head, line.split('\t') if '\t' in line else line.split())))
            self.cache[key] = rows
        return self.cache[key]

    def env(self):
        def get(d, keypath):
            for k in keypath.split('.'):
                d = d[int(k)] if isinstance(d, list) else d[k]
            return d

        def J(rel, keypath):
            return float(get(self.json(rel), keypath))

        def rel(form, span, q, k):                      # compare's relative error (claims data)
            return J('data/claims/cmp_%s_%s%d.json' % (form, span, k), q + '.relative')

        def cmpv(form, span, k, keypath):
            return J('data/claims/cmp_%s_%s%d.json' % (form, span, k), keypath)

        def solve(k, keypath):
            return J('data/solve%d.json' % k, keypath)

        def forcing(k, i, key):                         # a row of the forcing table (30)-(31), (44)-(45)
            for row in self.json('data/solve%d.json' % k)['during']['forcing']:
                if row['i'] == i:
                    return float(row[key])
            raise KeyError('forcing %d of case %d' % (i, k))

        def budget(k, keypath):
            return J('data/claims/budget%d.json' % k, keypath)

        def macro(relfile, name):                       # the first number of \newcommand{\NAME}{...}
            m = re.search(r'\\newcommand\{\\%s\}\{([^\n]*)\}\s*$' % re.escape(name), self.text(relfile), re.M)
            if not m:
                raise KeyError('%s: no macro \\%s' % (relfile, name))
            v = m.group(1)
            s = re.search(r'(-?[0-9.]+)\\times10\^\{(-?\d+)\}', v)
            if s:
                return float(s.group(1)) * 10.0 ** int(s.group(2))
            return float(re.search(r'-?[0-9.]+(?:[eE][+-]?\d+)?', v).group(0))

        def rx(relfile, pattern):                       # the first group of a regular expression
            m = re.search(pattern, self.text(relfile))
            if not m:
                raise KeyError('%s: no match for %r' % (relfile, pattern))
            return float(m.group(1))

        def share(relfile, pred):                       # percent of the 'ok' rows of a TSV for which pred holds
            rows = [r for r in self.tsv(relfile) if r.get('status', 'ok') == 'ok']
            return 100.0 * sum(1 for r in rows if pred(r)) / len(rows)

        def col(relfile, name, lo=-math.inf, key='theta'):   # a column of a TSV, rows with key > lo
            return [float(r[name]) for r in self.tsv(relfile) if float(r[key]) > lo]

        def differ(a, b, skip=()):                      # case inputs that differ between two cases
            ia, ib = self.json('data/solve%d.json' % a)['inputs'], self.json('data/solve%d.json' % b)['inputs']
            keys = ('epsilon', 'length_ratio', 'r_v', 'J01', 'J02', 'J03', 'alpha0', 'delta_alpha',
                    'delta_theta', 'psi', 'dpsi', 'u', 'du')
            return sum(1 for k in keys if k not in skip and abs(float(ia[k]) - float(ib[k])) > 1e-12)

        def cells(relfile, name):                       # a column of a TSV, every row
            return [float(r[name]) for r in self.tsv(relfile)]

        def pick(relfile, column, **key):               # COLUMN of the one row whose columns equal KEY
            hits = [r for r in self.tsv(relfile) if all(r.get(c) == str(v) for c, v in key.items())]
            if len(hits) != 1:
                raise KeyError('%s: %d rows with %s' % (relfile, len(hits), key))
            return float(hits[0][column])

        def resp(name, col):                            # scripts/claims_response.py slew: a variant's number
            return pick('data/claims/response.tsv', col, name=name)

        def rate(name, p):                              # that variant's delta_alpha / delta_theta^p
            return resp(name, 'delta_alpha') / resp(name, 'delta_theta') ** p

        def slewrate(k):                                # a case's delta_alpha / delta_theta
            return solve(k, 'inputs.delta_alpha') / solve(k, 'inputs.delta_theta')

        def cases(a, b):
            return range(a, b + 1)

        def deg(x):
            return x * 180.0 / math.pi

        return {'J': J, 'rel': rel, 'cmpv': cmpv, 'solve': solve, 'forcing': forcing, 'budget': budget,
                'macro': macro, 'rx': rx, 'share': share, 'col': col, 'differ': differ, 'cases': cases,
                'cells': cells, 'pick': pick, 'resp': resp, 'rate': rate, 'slewrate': slewrate,
                'deg': deg, 'abs': abs, 'max': max, 'min': min, 'float': float, 'sum': sum, 'len': len,
                'pi': math.pi, 'range': range}


def evaluate(rows, root):
    env = Data(root).env()
    for r in rows:
        try:
            v = float(eval(r['value'], dict(env, __builtins__={})))
        except Exception as e:  # a missing file or key names the claim
            sys.exit('claims_verdicts: claim %s (line %d): value: %s: %s' % (r['id'], r['line'], type(e).__name__, e))
        if not math.isfinite(v):
            sys.exit('claims_verdicts: claim %s: value is not finite' % r['id'])
        r['v'] = v
        r['verdict'] = verdict(r, v)
        r['half'] = verdict(r, v, 0.5)
        r['double'] = verdict(r, v, 2.0)
    return rows


def verdict(r, v, scale=1.0):
    """the verdict of value v, the thresholds multiplied by scale (the sensitivity)."""
    better = (lambda a, t: a <= t) if r['rule'] == 'le' else (lambda a, t: a >= t)
    if better(v, scale * float(r['holds'])):
        return VERDICTS[0]
    if r['limits'] != '-' and better(v, scale * float(r['limits'])):
        return VERDICTS[1]
    return VERDICTS[2]


SHORT = {VERDICTS[0]: 'holds', VERDICTS[1]: 'limits', VERDICTS[2]: 'fails'}


def flips(rows):
    """The sentence that names the claims whose verdict changes at half or twice the thresholds."""
    parts = []
    for key, label in (('half', 'half'), ('double', 'twice')):
        ch = [r for r in rows if r[key] != r['verdict']]
        if ch:
            parts.append('at %s its thresholds %d claim%s change%s verdict (%s)' % (
                label, len(ch), '' if len(ch) == 1 else 's', 's' if len(ch) == 1 else '',
                ', '.join('%s: %s $\\to$ %s' % (r['id'], SHORT[r['verdict']], SHORT[r[key]]) for r in ch)))
        else:
            parts.append('at %s its thresholds no claim changes verdict' % label)
    stable = sum(1 for r in rows if r['half'] == r['verdict'] == r['double'])
    return ('\\paragraph{How much the verdicts hang on the thresholds.}  With every threshold halved and '
            'doubled (the last column of Table~\\ref{t:claims}), %d of the %d verdicts stay; %s.' % (
                stable, len(rows), '; '.join(parts)))


def num(v):
    """a number as the text prints it: 3 significant digits, no exponent below 1e-3 or above 1e5."""
    if v == 0:
        return '0'
    if abs(v) >= 1e5 or abs(v) < 1e-3:
        m, e = ('%.2e' % v).split('e')
        return r'%s\times10^{%d}' % (m, int(e))
    if abs(v - round(v)) < 1e-9 and abs(v) < 1e5:
        return '%d' % round(v)
    return '%.3g' % v


def tex_escape(s):
    out = s.replace('\\', r'\textbackslash{}')
    for a, b in (('&', r'\&'), ('%', r'\%'), ('#', r'\#'), ('_', r'\_'), ('{', r'\{'), ('}', r'\}'),
                 ('~', r'\textasciitilde{}'), ('^', r'\textasciicircum{}')):
        out = out.replace(a, b)
    return out.replace(r'\textbackslash\{\}', r'\textbackslash{}')


def quote_tex(q):
    """the paper's sentence: its $...$ math kept, the rest escaped (the transcription's few symbols as math)."""
    out = []
    for p in re.split(r'(\$[^$]*\$)', q):
        if len(p) > 1 and p.startswith('$') and p.endswith('$'):
            out.append(p)
            continue
        p = tex_escape(p)
        for a, b in (('ϵ\\_l', '$\\epsilon_l$'), ('ϵ', '$\\epsilon$'), ('°', '$^\\circ$'), ('Δ', '$\\Delta$')):
            p = p.replace(a, b)
        out.append(p)
    return ''.join(out)


def cmd_tex(s):
    return r'\cmd{%s}' % tex_escape(s).replace('--', '-{}-')


def rule_text(r):
    op = r'\le' if r['rule'] == 'le' else r'\ge'
    t = r'$%s%s$' % (op, num(float(r['holds'])))
    if r['limits'] != '-':
        t += r'; within limits $%s%s$' % (op, num(float(r['limits'])))
    return t


def valunit(r):
    """the number and what it is: '$56$\\,\\% of ...' or '$0.229$: largest ...'."""
    if r['unit'].startswith('\\%'):
        return '$%s$\\,%s' % (num(r['v']), r['unit'])
    return '$%s$: %s' % (num(r['v']), r['unit'])


def verdict_tex(r):
    v = r['verdict']
    if v == VERDICTS[1]:
        return r'\emph{holds within stated limits} (%s)' % r['stated_limits']
    return r'\emph{%s}' % v


def tex(rows):
    out = ['% generated by scripts/claims_verdicts.py from paper/claims.tsv: do not edit',
           r'\makeatletter']
    for r in rows:
        out.append(r'\@namedef{clv@V@%s}{%s}' % (r['id'], r['verdict']))
        out.append(r'\@namedef{clv@N@%s}{\ensuremath{%s}}' % (r['id'], num(r['v'])))
    out.append(r'\makeatother')
    out.append(r'\providecommand{\clverdict}[1]{\csname clv@V@#1\endcsname}')
    out.append(r'\providecommand{\clvalue}[1]{\csname clv@N@#1\endcsname}')
    paper = [r for r in rows if r['kind'] != 'ours']   # the paper's claims; ours counted apart
    ours = [r for r in rows if r['kind'] == 'ours']
    tally = {v: [r for r in paper if r['verdict'] == v] for v in VERDICTS}
    out.append(r'\providecommand{\ClaimsN}{%d}' % len(paper))
    out.append(r'\providecommand{\ClaimsHold}{%d}' % len(tally[VERDICTS[0]]))
    out.append(r'\providecommand{\ClaimsLimits}{%d}' % len(tally[VERDICTS[1]]))
    out.append(r'\providecommand{\ClaimsFail}{%d}' % len(tally[VERDICTS[2]]))
    # the abstract: the tally and the claims marked for it, each with its verdict and number
    key = [r for r in paper if r['abstract'] != '-']
    sent = ['%s (%s): \\emph{%s}' % (r['claim'], r['abstract'].replace('{v}', '$' + num(r['v']) + '$'), r['verdict'])
            for r in key]
    hold_data = sum(1 for r in tally[VERDICTS[0]] if r['kind'] == 'data')
    out.append(r'\providecommand{\ClaimsDataN}{%d}' % sum(1 for r in rows if r['kind'] == 'data'))
    out.append(r'\providecommand{\ClaimsOursN}{%d}' % len(ours))
    ours_sent = ''
    if ours:   # our findings on the paper's sentences, counted apart: each with its number and verdict
        ours_sent = '  %s of ours, counted apart: %s.' % (
            'A finding' if len(ours) == 1 else 'Findings',
            '; '.join('%s, %s%s: \\emph{%s}' % (r['id'], r['claim'], ' (%s)' % r['abstract'].replace('{v}', '$' + num(r['v']) + '$')
                                                if r['abstract'] != '-' else ' ($%s$)' % num(r['v']), r['verdict']) for r in ours))
    out.append(r'\providecommand{\ClaimsOursSentence}{%s}' % ours_sent.strip())
    out.append(r'\providecommand{\ClaimsHoldData}{%d}' % hold_data)
    out.append("\\providecommand{\\ClaimsAbstract}{Of the paper's %d claims we measure (each sentence of its "
               "results and conclusions that states a fact, and the model statements they rest on), %d hold "
               "(%d of them statements of the case data), "
               "%d hold within stated limits and %d fail, by thresholds kept with the claims in "
               "\\texttt{paper/claims.tsv}.  " % (len(paper), len(tally[VERDICTS[0]]), hold_data, len(tally[VERDICTS[1]]),
                                                  len(tally[VERDICTS[2]]))
               + 'In particular: ' + '; '.join(sent) + '.' + ours_sent + '}')
    # the verdict section: what fails and what holds only within limits, one line each
    # the verdict section: what fails and what holds only within limits, ids and numbers (the table says the rest)
    groups = []
    for v, label in ((VERDICTS[2], 'fail'), (VERDICTS[1], 'hold within stated limits')):
        ids = ['%s%s ($%s$)' % (r['id'], ' (ours)' if r['kind'] == 'ours' else '', num(r['v'])) for r in rows if r['verdict'] == v]
        if ids:
            groups.append(r'\emph{%s}: %s' % (label, ', '.join(ids)))
    out.append(r'\providecommand{\ClaimsVerdictList}{%s.}' % '; '.join(groups))
    holds = ', '.join(r['id'] for r in tally[VERDICTS[0]])
    out.append(r'\providecommand{\ClaimsHoldList}{%s}' % holds)
    out.append(r'\providecommand{\ClaimsFlips}{%s}' % flips(rows))
    out.append(r'\providecommand{\ClaimsFlipN}{%d}' % sum(1 for r in rows if r['half'] != r['verdict'] or r['double'] != r['verdict']))
    # the claims section: the whole table
    t = [r'\providecommand{\ClaimsTable}{\begin{center}\scriptsize\setlength{\tabcolsep}{3pt}',
         r'\begin{longtable}{@{}>{\raggedright}p{0.6cm}>{\raggedright}p{5.7cm}>{\raggedright}p{5.1cm}>{\raggedright}p{3.2cm}>{\raggedright\arraybackslash}p{1.3cm}@{}}',
         "\\caption[The paper's claims and their verdicts]{The paper's claims, each with its measured number, threshold and verdict, "
         "and the verdicts with both thresholds halved and doubled "
         "(generated from \\texttt{paper/claims.tsv} by \\texttt{scripts/claims\\_verdicts.py}).}\\label{t:claims}\\\\\\toprule",
         r'id & the paper (where; quoted) & our number (the command that measures it) & threshold, verdict & at $\times\frac12$; $\times2$\\\midrule\endfirsthead',
         r'\toprule id & the paper (where; quoted) & our number (the command) & threshold, verdict & at $\times\frac12$; $\times2$\\\midrule\endhead',
         r'\bottomrule\endfoot']
    said = {}   # a sentence quoted once: later rows that measure it again name the first
    sens_of = lambda r, k: (r'\textbf{%s}' if r[k] != r['verdict'] else '%s') % SHORT[r[k]]
    for r in rows:
        if r['kind'] == 'data':
            continue
        sens = lambda k: (r'\textbf{%s}' if r[k] != r['verdict'] else '%s') % SHORT[r[k]]
        q = said.setdefault(r['quote'], r['id'])
        quote = "``%s''" % quote_tex(r['quote']) if q == r['id'] else 'the sentence of %s' % q
        t.append(r'%s & %s: %s & %s (%s) & %s: %s & %s; %s\\' % (
            r['id'], r['where'], quote, valunit(r), cmd_tex(r['measure']),
            rule_text(r), verdict_tex(r), sens('half'), sens('double')))
    t.append(r'\end{longtable}\end{center}}')
    out += t
    # the statements of the case data, apart: the sentence in short (quoted in paper/claims.tsv)
    t = [r'\providecommand{\ClaimsDataTable}{\begin{table}[tbp]\centering\scriptsize\setlength{\tabcolsep}{3pt}',
         r'\begin{tabular}{@{}>{\raggedright}p{0.6cm}>{\raggedright}p{5.7cm}>{\raggedright}p{6.1cm}>{\raggedright}p{2.2cm}>{\raggedright\arraybackslash}p{1.3cm}@{}}\toprule',
         r'id & the case the sentence describes (where) & our number & threshold, verdict & at $\times\frac12$; $\times2$\\\midrule']
    for r in rows:
        if r['kind'] == 'data':
            t.append(r'%s & %s (%s) & %s & %s: %s & %s; %s\\' % (
                r['id'], r['claim'], r['where'], valunit(r), rule_text(r), verdict_tex(r), sens_of(r, 'half'), sens_of(r, 'double')))
    t.append(r'\bottomrule\end{tabular}' + "\\caption[The statements of the case data]{The paper's statements of the case "
             "data, checked against the case files and counted apart from its findings; the sentences are quoted in "
             "\\texttt{paper/claims.tsv} (generated by \\texttt{scripts/claims\\_verdicts.py}).}\\label{t:claimsdata}\\end{table}}")
    out += t
    return '\n'.join(out) + '\n'


def quotes(rows, paper):
    norm = lambda s: re.sub(r'\s+', ' ', s).strip()
    text = norm(open(paper, encoding='utf-8').read())
    bad = [r['id'] for r in rows if norm(r['quote']) not in text]
    for i in bad:
        print('claims_verdicts: claim %s: quoted sentence not found in %s' % (i, paper))
    print('%d of %d quoted sentences found in %s' % (len(rows) - len(bad), len(rows), paper))
    return 1 if bad else 0


def main(argv):
    only = None
    if len(argv) > 2 and argv[1] == '--only':
        only = set(argv[2].split(','))
        argv = argv[:1] + argv[3:]
    if len(argv) != 4 or argv[1] not in ('tsv', 'tex', 'quotes'):
        sys.exit(__doc__)
    rows = read_claims(argv[2])
    if only is not None:
        unknown = sorted(only - {r['id'] for r in rows})
        if unknown:
            sys.exit('claims_verdicts: --only: %s: no such claim in %s' % (', '.join(unknown), argv[2]))
        rows = [r for r in rows if r['id'] in only]
    if argv[1] == 'quotes':
        return quotes(rows, argv[3])
    evaluate(rows, argv[3])
    if argv[1] == 'tsv':
        print('# id\tvalue\tverdict\tverdict_half\tverdict_double')
        for r in rows:
            print('%s\t%.6g\t%s\t%s\t%s' % (r['id'], r['v'], r['verdict'], r['half'], r['double']))
    else:
        sys.stdout.write(tex(rows))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
