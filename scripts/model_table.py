#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""model_table.py -- what the derived equations change, in numbers (issue 11 section 4).

Standard library only; every number comes from slewvop itself:
  frequencies CASE --model M --format json   after-slew linear omega_p*, omega_v*
  integrate CASE --model M --to END          the numerical responses
  compare CASE --model M --format json       a closed form against numerics

Usage: model_table.py SLEWVOP json CASE.ini...   all numbers as JSON
       model_table.py SLEWVOP tex CASE.ini...    LaTeX tables and macros for report/model.tex

Differences between two models' numerical responses are max |x_a - x_b| over
the span (1/12 orbit: 2001 points; one orbit: 8001) divided by the response of
the reference model (half its peak-to-peak), as `compare` measures the closed
form.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

MODELS = ('paper', 'derived', 'full')
SPANS = (('twelfth', 2001), ('orbit', 8001))


# a command on a case file runs once per process: scripts/consistent_study.py cases
# --models-tex builds this table in the same process and asks for the same
# derived and full integrations and frequencies (slewvop: same input, same bytes)
_ONCE = {}


def run(sv, *args, once=False):
    """slewvop's stdout; once: remember it (never for a temporary file, whose name may come again)"""
    key = (sv,) + args
    if once and key in _ONCE:
        return _ONCE[key]
    r = subprocess.run([sv] + list(args), capture_output=True, text=True, check=False)
    if r.returncode != 0:
        sys.exit('model_table: slewvop %s failed: %s' % (' '.join(args), r.stderr.strip()))
    if once:
        _ONCE[key] = r.stdout
    return r.stdout


def parse_series(out):
    """(psi, u) of each sample of integrate's TSV (# theta psi dpsi u du ...; u the first mode)"""
    rows = []
    for line in out.splitlines():
        if line.startswith('#'):
            continue
        f = line.split('\t')
        rows.append((float(f[1]), float(f[3])))
    return rows


_SERIES = {}


def series(sv, case, model, end, points):
    """integrate's (psi, u) of a case file, run and parsed once per process (see run; the list is shared: read only)"""
    key = (sv, case, model, end, points)
    if key not in _SERIES:
        _SERIES[key] = parse_series(run(sv, 'integrate', case, '--model', model, '--to', end, '--points', str(points)))
    return _SERIES[key]


def rel_diff(a, b, cap=None):
    """max |a - b| over half the peak-to-peak of b, for psi and u; with cap, a
    difference above cap is cap (scripts/consistent_study.py).  Where b is
    constant the ratio has no scale: 0 if a equals b there, else an error (never
    a silent 0 for a series that differs)."""
    out = []
    for k in (0, 1):
        xb = [r[k] for r in b]
        amp = (max(xb) - min(xb)) / 2
        d = max(abs(p[k] - q[k]) for p, q in zip(a, b))
        if amp > 0:
            d /= amp
            out.append(d if cap is None else min(cap, d))
        elif d == 0:
            out.append(0.0)
        else:
            raise ValueError('rel_diff: the reference %s is constant and the other series differs from it by %g'
                             % (('psi', 'u')[k], d))
    return out


def one_case(sv, case):
    d = {'case': case}
    title = ''
    for line in open(case, encoding='utf-8'):
        m = re.match(r'\s*title\s*=\s*(.*?)\s*$', line)
        if m:
            title = m.group(1)
    d['title'] = title
    for m in MODELS:
        f = json.loads(run(sv, 'frequencies', case, '--model', m, '--format', 'json', once=True))
        d['freq_' + m] = (f['omega_p'], f['omega_v'])
        # the same linearisation with the gyroscopic C dropped (issue 16 item 2)
        d['noc_' + m] = (f['without_c']['omega_p'], f['without_c']['omega_v'])
        d['damp_' + m] = f['damping']
    # the vibration frequency at the start angle: the same case with delta_alpha = 0
    text = open(case, encoding='utf-8').read()
    fd, tmp = tempfile.mkstemp(suffix='.ini')
    with os.fdopen(fd, 'w', encoding='utf-8') as f:
        f.write(re.sub(r'(?m)^delta_alpha\s*=.*$', 'delta_alpha = 0 deg', text))
    try:
        for m in ('paper', 'derived'):
            f0 = json.loads(run(sv, 'frequencies', tmp, '--model', m, '--format', 'json'))
            d['sweep_' + m] = f0['omega_v'] - d['freq_' + m][1]
    finally:
        os.unlink(tmp)
    for end, n in SPANS:
        s = {m: series(sv, case, m, end, n) for m in MODELS}
        d['pd_' + end] = rel_diff(s['paper'], s['derived'])
        d['df_' + end] = rel_diff(s['derived'], s['full'])
        for model, tag in (('paper', 'cf_paper'), ('derived', 'cf_derived')):
            c = json.loads(run(sv, 'compare', case, '--model', model, '--to', end, '--points', str(n),
                               '--format', 'json'))
            d[tag + '_' + end] = (c['psi']['relative'], c['u']['relative'])
    return d


def f4(x):
    return '%.4f' % x


def f3(x):
    return '%.3f' % x


def tex(rows):
    out = ['% generated by scripts/model_table.py from slewvop frequencies/integrate/compare']
    case_name = {1: 'one', 2: 'two', 3: 'three', 4: 'four', 5: 'five', 6: 'six', 7: 'seven', 8: 'eight'}
    for i, d in enumerate(rows, 1):
        p, dv, fu = d['freq_paper'], d['freq_derived'], d['freq_full']
        n = case_name.get(i, str(i))
        out.append(r'\newcommand{\mtwv%spaper}{%s}' % (n, f3(p[1])))
        out.append(r'\newcommand{\mtwv%sderived}{%s}' % (n, f3(dv[1])))
        out.append(r'\newcommand{\mtwv%sfull}{%s}' % (n, f3(fu[1])))
        out.append(r'\newcommand{\mtdwv%s}{%.2f}' % (n, abs(100 * (dv[1] / p[1] - 1))))
    # ranges over the cases, in per cent, for the text
    def pc(x):
        return '%.0f' % (100 * x) if 100 * x >= 9.5 else '%.1f' % (100 * x)

    def rng(name, vals):
        out.append(r'\newcommand{\%smin}{%s}\newcommand{\%smax}{%s}' % (name, pc(min(vals)), name, pc(max(vals))))

    rng('mtpdpsi', [d['pd_twelfth'][0] for d in rows])
    rng('mtpdu', [d['pd_twelfth'][1] for d in rows])
    rng('mtpdorbu', [d['pd_orbit'][1] for d in rows])
    rng('mtdfall', [max(d['df_twelfth']) for d in rows])
    rng('mtcfdpsi', [d['cf_derived_twelfth'][0] for d in rows])
    rng('mtcfdu', [d['cf_derived_twelfth'][1] for d in rows])
    rng('mtcfpu', [d['cf_paper_twelfth'][1] for d in rows])
    out.append(r'\newcommand{\mtdwvfullone}{%.3f}' % (rows[0]['freq_full'][1] - rows[0]['freq_derived'][1]))
    for i, n in ((1, 'one'), (6, 'six')):
        if len(rows) >= i:
            out.append(r'\newcommand{\mtsweep%spaper}{%.2f}\newcommand{\mtsweep%sderived}{%.2f}' % (
                n, abs(rows[i - 1]['sweep_paper']), n, abs(rows[i - 1]['sweep_derived'])))
    # table 1: frequencies
    out.append(r'\begin{table}[ht]\centering\small')
    out.append(r'\caption[After-slew linear frequencies of the three models]{After-slew linear frequencies of the three models (each linearised about its own'
               r' static equilibrium at $\alpha_f$, \texttt{slewvop frequencies}).}\label{t:modelfreq}')
    out.append(r'\begin{tabular}{r rrr rrr r}\toprule')
    out.append(r'& \multicolumn{3}{c}{$\omega_p^*$} & \multicolumn{3}{c}{$\omega_v^*$} & $\Delta\omega_v^*$ \\')
    out.append(r'case & paper & derived & full & paper & derived & full & derived/paper \\\midrule')
    for i, d in enumerate(rows, 1):
        p, dv, fu = d['freq_paper'], d['freq_derived'], d['freq_full']
        out.append(r'%d & %s & %s & %s & %s & %s & %s & %+.2f\,\%% \\' % (
            i, f4(p[0]), f4(dv[0]), f4(fu[0]), f3(p[1]), f3(dv[1]), f3(fu[1]), 100 * (dv[1] / p[1] - 1)))
    out.append(r'\bottomrule\end{tabular}\end{table}')
    # table 2: responses
    out.append(r'\begin{table}[ht]\centering\small')
    out.append(r'\caption[How far the numerical responses of the models differ]{How far the numerical responses of the models differ: max $|x_a-x_b|$ over the'
               r' span relative to the response of $b$ (half its peak-to-peak), for $x=\psi$ and $u$.}'
               r'\label{t:modelresp}')
    out.append(r'\begin{tabular}{r rrrr rrrr}\toprule')
    out.append(r'& \multicolumn{4}{c}{paper vs derived} & \multicolumn{4}{c}{derived vs full} \\')
    out.append(r'& \multicolumn{2}{c}{1/12 orbit} & \multicolumn{2}{c}{orbit} & \multicolumn{2}{c}{1/12 orbit}'
               r' & \multicolumn{2}{c}{orbit} \\')
    out.append(r'case & $\psi$ & $u$ & $\psi$ & $u$ & $\psi$ & $u$ & $\psi$ & $u$ \\\midrule')
    for i, d in enumerate(rows, 1):
        v = d['pd_twelfth'] + d['pd_orbit'] + d['df_twelfth'] + d['df_orbit']
        out.append(('%d' % i) + ''.join(' & ' + f3(x) for x in v) + r' \\')
    out.append(r'\bottomrule\end{tabular}\end{table}')
    # table: how much the gyroscopic C moves the frequencies (issue 16 item 2)
    shifts = [abs(d['freq_' + m][k] / d['noc_' + m][k] - 1) for d in rows for m in MODELS for k in (0, 1)]
    out.append(r'\newcommand{\mtcshiftmax}{%.1f}' % (1e6 * max(shifts)))
    out.append(r'\newcommand{\mtdampmax}{%.0e}' % max(d['damp_' + m] for d in rows for m in MODELS))
    out.append(r'\begin{table}[ht]\centering\small')
    out.append(r'\caption[How much the gyroscopic terms $C$ move the after-slew frequencies]{How much the gyroscopic terms $C$ move the after-slew frequencies: $\omega$ of the'
               r' first-order system with $C$ (\texttt{frequencies}) over $\omega$ of $\det(\mathbf K-\omega^2\mathbf M)=0$'
               r' (\texttt{without\_c}), minus one, in units of $10^{-6}$.}\label{t:modelc}')
    out.append(r'\begin{tabular}{r rrr rrr}\toprule')
    out.append(r'& \multicolumn{3}{c}{$\omega_p^*$} & \multicolumn{3}{c}{$\omega_v^*$} \\')
    out.append(r'case & paper & derived & full & paper & derived & full \\\midrule')
    for i, d in enumerate(rows, 1):
        v = [1e6 * (d['freq_' + m][k] / d['noc_' + m][k] - 1) for k in (0, 1) for m in MODELS]
        out.append(('%d' % i) + ''.join(' & %+.2f' % x for x in v) + r' \\')
    out.append(r'\bottomrule\end{tabular}\end{table}')
    # table 3: closed forms
    out.append(r'\begin{table}[ht]\centering\small')
    out.append(r"\caption[The closed form (51)/(52) against the numerics of its own model]{The closed form (51)/(52) against the numerics of its own model: relative max error"
               r" (\texttt{compare}), the paper's closed form on (12)--(15) and the corrected closed form"
               r" (\texttt{--model derived}) on the derived equations.}\label{t:modelcf}")
    out.append(r'\begin{tabular}{r rrrr rrrr}\toprule')
    out.append(r'& \multicolumn{4}{c}{paper on paper} & \multicolumn{4}{c}{derived on derived} \\')
    out.append(r'& \multicolumn{2}{c}{1/12 orbit} & \multicolumn{2}{c}{orbit} & \multicolumn{2}{c}{1/12 orbit}'
               r' & \multicolumn{2}{c}{orbit} \\')
    out.append(r'case & $\psi$ & $u$ & $\psi$ & $u$ & $\psi$ & $u$ & $\psi$ & $u$ \\\midrule')
    for i, d in enumerate(rows, 1):
        v = list(d['cf_paper_twelfth']) + list(d['cf_paper_orbit']) + list(d['cf_derived_twelfth']) + \
            list(d['cf_derived_orbit'])
        out.append(('%d' % i) + ''.join(' & ' + f3(x) for x in v) + r' \\')
    out.append(r'\bottomrule\end{tabular}\end{table}')
    return '\n'.join(out) + '\n'


def main():
    if len(sys.argv) < 4 or sys.argv[2] not in ('json', 'tex'):
        sys.exit(__doc__)
    sv, mode, cases = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = [one_case(sv, c) for c in cases]
    if mode == 'json':
        print(json.dumps(rows, indent=1))
    else:
        sys.stdout.write(tex(rows))


if __name__ == '__main__':
    main()
