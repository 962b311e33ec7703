#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""printed_eval.py -- the closed form as solve --ascii prints it, evaluated from the text alone
(issue 27 item 3: the second route to what the printed digits say; src/print/digits.c is the first).

  printed_eval.py SOLVE.txt ANALYTIC.tsv   ->  'psi REL u REL' : the largest |printed - analytic| of
  psi and of u over the theta of ANALYTIC.tsv (slewvop analytic), over the half peak-to-peak of
  analytic's psi and u there.

The text: 'During slewing:' / 'After slewing:' each followed by 'psi = ...' and 'u = ...'; the slow
form (--form improved) by 'where s = theta/T ...' and the polynomials phi_m, W_m, S_m, C_m,
alpha_p, alpha_v in s (the consistent form also F_m(s) and the polynomials B_mj, D_mj in it).  Each expression is turned into Python by a few textual rules and evaluated."""
import math
import re
import sys

MODE = re.compile(r'W_([pv])\(s\)\[S_\1\(s\) sin phi_\1\(s\) \+ C_\1\(s\) cos phi_\1\(s\)\]')


def to_py(expr):
    e = MODE.sub(lambda m: '(W%s*(S%s*math.sin(phi%s) + C%s*math.cos(phi%s)))' % ((m.group(1),) * 5), expr)
    e = e.replace('alpha_p(s)', 'ap').replace('alpha_v(s)', 'av')
    # the consistent form's fast terms: {W_m[...] + F_m(s)}
    e = e.replace('{', '(').replace('}', ')').replace('F_p(s)', 'Fp').replace('F_v(s)', 'Fv')
    e = e.replace(') sin(', ')*math.sin(')
    e = re.sub(r'(\d) sin\(', r'\1*math.sin(', e)
    e = re.sub(r'(?<![\w.])sin\(', 'math.sin(', e)
    return e


def fast(text):
    """'B_p1(s) sin phi_v(s) + D_p2(s) cos 2phi_v(s) + D_v0(s) ...' -> Python"""
    e = re.sub(r'([BD])_([pv]\d)\(s\) (sin|cos) (\d*)phi_v\(s\)',
               lambda m: '%s%s*math.%s(%s*phiv)' % (m.group(1), m.group(2), m.group(3), m.group(4) or '1'), text)
    e = re.sub(r'([BD])_([pv]\d)\(s\)', r'\1\2', e)
    return compile(e, 'fast', 'eval')


def poly(text):
    """'a + b s - c s^2 ...' -> coefficients"""
    py = re.sub(r' s\^(\d+)', r'*s**\1', text)
    py = re.sub(r' s(?![\w*])', '*s', py)
    return compile(py, 'poly', 'eval')


def parse(path):
    lines = open(path, encoding='utf-8').read().splitlines()
    phase, out, polys, T, fasts = None, {}, {}, None, {}
    for ln in lines:
        if ln.startswith('During slewing:'):
            phase = 'during'
        elif ln.startswith('After slewing:'):
            phase = 'after'
        elif phase and (ln.startswith('psi = ') or ln.startswith('u = ')):
            k, rhs = ln.split(' = ', 1)
            out[(phase, k)] = compile(to_py(rhs), k, 'eval')
        elif ln.startswith('where s = theta/'):
            T = float(ln.split('/')[1].split()[0])
        else:
            m = re.match(r'(phi|W|S|C|alpha|B|D)_([pv]\d?)\(s\) = (.*)$', ln)
            f = re.match(r'F_([pv])\(s\) = (.*)$', ln)
            if m and phase == 'during':
                polys[m.group(1) + m.group(2)] = poly(m.group(3))
            elif f and phase == 'during':
                fasts['F' + f.group(1)] = fast(f.group(2))
    return out, polys, T, fasts


def evaluate(form, theta, dtheta):
    out, polys, T, fasts = form
    phase = 'during' if theta <= dtheta else 'after'
    env = {'math': math, 'theta': theta}
    if phase == 'during' and T is not None:
        s = theta / T
        env['s'] = s
        for k, c in polys.items():
            env[k] = eval(c, {'s': s})
        env['ap'], env['av'] = env.get('alphap', 0.0), env.get('alphav', 0.0)
        for k, c in fasts.items():
            env[k] = eval(c, env)
    return eval(out[(phase, 'psi')], env), eval(out[(phase, 'u')], env)


def main():
    form = parse(sys.argv[1])
    txt = open(sys.argv[1], encoding='utf-8').read()
    dtheta = float(re.search(r'Dtheta = ([0-9.]+) rad', txt).group(1))
    rows = [list(map(float, l.split())) for l in open(sys.argv[2]) if l.strip() and not l.startswith('#')]
    # the slew end as the closed form uses it: the case's Delta theta (the header prints it to 4 decimals)
    if len(sys.argv) > 3:
        dtheta = float(sys.argv[3])
    err, lo, hi = [0.0, 0.0], [1e300, 1e300], [-1e300, -1e300]
    for r in rows:
        p, u = evaluate(form, r[0], dtheta)
        for k, (x, a) in enumerate(((p, r[1]), (u, r[3]))):
            err[k] = max(err[k], abs(x - a))
            lo[k], hi[k] = min(lo[k], a), max(hi[k], a)
    rel = [e / ((h - l) / 2) for e, l, h in zip(err, lo, hi)]
    print('psi %.6g u %.6g' % tuple(rel))


if __name__ == '__main__':
    main()
