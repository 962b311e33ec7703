#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""cheb_eval.py CHEB.tsv ANALYTIC.tsv [--mutant] -- the corrected closed form
evaluated from `solve --format cheb` (the printed Chebyshev coefficients, by
Clenshaw's recurrence here) against `analytic` (slewvop's Horner on the monomial
coefficients) over the slew.  Prints "worst BOUND" and exits 0 when
max |psi, u difference| <= BOUND, the first-order effect of the printing: every
printed number off by at most half a unit of its last decimal, each dropped
trailing coefficient below that, so a function of n <= 14 coefficients is off
by at most 14 half-units; BOUND sums |d psi / d f| times that over the
functions f (and over the constants and forced terms).  The consistent
form's fast terms B_mj, D_mj (rows of the same names) are added to q_m.  --mutant reads a_0 as
GSL's c_0 (not halved): the check must then fail.  Standard library."""
import math
import sys

NC = 14  # SV_SLOW_NC: at most this many coefficients per function


def read(path, mutant):
    F, forced, dec, T = {}, [], None, None
    for line in open(path):
        if line.startswith('#'):
            if 'decimals' in line:
                dec = int(line.split('gsl_cheb, ')[1].split()[0])
            if 'Dtheta = ' in line:
                T = float(line.split('Dtheta = ')[1].rstrip(':\n'))
            continue
        f = line.rstrip('\n').split('\t')
        if f[0] == 'const':
            F['c_psi'], F['c_u'] = float(f[1]), float(f[2])
        elif f[0] == 'forced':
            forced.append([float(x) for x in f[2:6]])
        else:
            a = [float(x) for x in f[1:]]
            if mutant:
                a[0] *= 2
            F[f[0]] = a
    return F, forced, dec, T


def clenshaw(a, x):
    """sum a_k T_k(x) and its x-derivative is not needed: the value only."""
    b1 = b2 = 0.0
    for c in reversed(a[1:]):
        b1, b2 = 2 * x * b1 - b2 + c, b1
    return x * b1 - b2 + a[0]


def main(argv):
    F, forced, dec, T = read(argv[1], '--mutant' in argv)
    h = 0.5 * 10.0 ** -dec  # half a unit of the last printed decimal
    ef = NC * h               # a function's largest printing error (|T_k| <= 1)
    worst = worst_bound = 0.0
    ratio = 0.0
    for line in open(argv[2]):
        if line.startswith('#'):
            continue
        r = [float(x) for x in line.split()]
        th = r[0]
        x = 2 * th / T - 1
        v = {k: clenshaw(a, x) for k, a in F.items() if isinstance(a, list)}
        q, dq = {}, {}
        for m in 'pv':
            W, S, C, ph = v['W_' + m], v['S_' + m], v['C_' + m], v['phi_' + m]
            sn, cs = math.sin(ph), math.cos(ph)
            q[m] = W * (S * sn + C * cs)
            # |dq/d each of W, S, C, phi| times ef
            dq[m] = ef * (abs(S * sn + C * cs) + abs(W * sn) + abs(W * cs) + abs(W * (S * cs - C * sn)))
            # the consistent form's fast terms: q_m + sum_j B_mj sin(j phi_v) + D_mj cos(j phi_v)
            for k in v:
                if k[:2] in ('B_', 'D_') and k[2] == m:
                    j = int(k[3:])
                    a = j * v['phi_v']
                    f = math.sin(a) if k[0] == 'B' else math.cos(a)
                    q[m] += v[k] * f
                    dq[m] += ef * (1 + j * abs(v[k]))
        ap, av = v['alpha_p'], v['alpha_v']
        fp = sum(A1 * math.sin(w * th + g) for w, g, A1, A2 in forced)
        fu = sum(A2 * math.sin(w * th + g) for w, g, A1, A2 in forced)
        bp = bu = h  # the constant
        for w, g, A1, A2 in forced:
            bp += h + abs(A1) * h * (abs(th) + 1)
            bu += h + abs(A2) * h * (abs(th) + 1)
        psi = F['c_psi'] + q['p'] + ap * q['v'] + fp
        u = F['c_u'] + av * q['p'] + q['v'] + fu
        bp += dq['p'] + abs(ap) * dq['v'] + ef * abs(q['v'])
        bu += dq['v'] + abs(av) * dq['p'] + ef * abs(q['p'])
        for d, b in ((abs(psi - r[1]), bp), (abs(u - r[3]), bu)):
            if d / b > ratio:
                ratio, worst, worst_bound = d / b, d, b
    print('%.3g %.3g' % (worst, worst_bound))
    return 0 if ratio <= 1 else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
