#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""claims_response.py -- the response amplitudes that some claims of paper/claims.tsv measure (issue 30.4).

  claims_response.py slew SLEWVOP DIR
      Case 1 (cases/case1.ini, at rest) and four variants of it that change one
      or two slew or beam values (the case files are written to DIR): the slew
      of Case 7 (delta_alpha 45 deg), of Case 8 (delta_theta 5 deg), the beam
      twice as stiff (r_v 120) and both.  Each is integrated, (12)-(15), to
      1/12 orbit (`integrate --to twelfth --points 4001`); prints TSV, one row
      per variant: '# name delta_alpha delta_theta r_v psi_slew u_slew u_twelfth',
      the slew in the case file's radians, psi_slew and u_slew the peak |psi|,
      |u| of the numerical response during the slew (theta <= delta_theta),
      u_twelfth the peak |u| to 1/12 orbit.  Claims K3, K5 (amplitudes scale as
      delta_alpha/delta_theta, delta_alpha/delta_theta^2) and K11 (a soft beam
      is easily affected) read these numbers: from rest, the response is the
      response to the slew.

  claims_response.py drift DATA
      After the slew: the secular drift of the osculating free amplitudes of
      the numerical solution (what A'_p*, A'_v* of (50) stand for; the paper
      says they vanish).  For Cases 1-8 it reads DATA/data/solveK.json (the
      after-slew constants of (52): centre psi0 + A13, A23; mode ratios
      alpha_p, alpha_v; frequencies omega + gamma') and
      DATA/data/claims/model_paperK.tsv (integrate --to orbit: theta psi dpsi u
      du); splits the numerical state after delta_theta into the two modes of
      (52), q_p = ((psi - pc) - alpha_p (u - uc))/(1 - alpha_p alpha_v) and q_v
      likewise, takes A(theta) = sqrt(q^2 + (q'/omega)^2) and fits a straight
      line by least squares.  Prints TSV '# case mode drift range mean':
      drift = slope x (after-slew span) / mean A (the relative change a
      constant rate would make over the rest of the orbit), range = (max - min)
      / mean A (the osculating amplitude's wobble, which averages out).

Standard library only."""
import json
import math
import os
import re
import subprocess
import sys

# name, the case values changed from Case 1's (the case file's units)
VARIANTS = (
    ('case1', ()),
    ('slew7', (('delta_alpha', '45 deg'),)),
    ('slew8', (('delta_theta', '5 deg'),)),
    ('stiff', (('r_v', '120'),)),
    ('slew8stiff', (('delta_theta', '5 deg'), ('r_v', '120'))),
)


def fail(msg):
    sys.exit('claims_response.py: ' + msg)


def run(sv, args):
    r = subprocess.run([sv] + args, capture_output=True, text=True)
    if r.returncode:
        fail('%s %s: %s' % (sv, ' '.join(args), r.stderr.strip()))
    return r.stdout


def rows_of(text):
    return [[float(x) for x in line.split()] for line in text.splitlines() if line.strip() and not line.startswith('#')]


def variant(text, changes):
    for key, val in changes:
        text, n = re.subn(r'^(%s\s*=\s*)[^;\n]*?(\s*(;.*)?)$' % re.escape(key), r'\g<1>%s\g<2>' % val, text, flags=re.M)
        if n != 1:
            fail('cases/case1.ini: %s: %d lines, expected 1' % (key, n))
    return text


def slew(sv, out):
    os.makedirs(out, exist_ok=True)
    base = open('cases/case1.ini', encoding='utf-8').read()
    print('# name delta_alpha delta_theta r_v psi_slew u_slew u_twelfth')
    for name, changes in VARIANTS:
        path = os.path.join(out, name + '.ini')
        with open(path, 'w', encoding='utf-8') as f:
            f.write(variant(base, changes))
        inp = json.loads(run(sv, ['solve', path, '--format', 'json']))['inputs']
        for key in ('psi', 'dpsi', 'u', 'du'):
            if inp[key] != 0:
                fail('%s: %s = %g: the variants start at rest' % (path, key, inp[key]))
        num = rows_of(run(sv, ['integrate', path, '--to', 'twelfth', '--points', '4001']))
        T = inp['delta_theta']
        during = [r for r in num if r[0] <= T]
        print('%s\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g' % (
            name, inp['delta_alpha'], T, inp['r_v'], max(abs(r[1]) for r in during),
            max(abs(r[3]) for r in during), max(abs(r[3]) for r in num)))


def drift(data):
    print('# case mode drift range mean')
    for k in range(1, 9):
        with open(os.path.join(data, 'data', 'solve%d.json' % k)) as f:
            d = json.load(f)
        a, T = d['after'], d['inputs']['delta_theta']
        with open(os.path.join(data, 'data', 'claims', 'model_paper%d.tsv' % k)) as f:
            num = [r for r in rows_of(f.read()) if r[0] > T]
        pc, uc, ap, av = a['psi0'] + a['A13'], a['A23'], a['alpha_p'], a['alpha_v']
        det = 1.0 - ap * av
        for mode, w in (('p', a['omega_p'] + a['dgamma_p']), ('v', a['omega_v'] + a['dgamma_v'])):
            amp = []
            for th, psi, dpsi, u, du in num:
                if mode == 'p':
                    q, dq = ((psi - pc) - ap * (u - uc)) / det, (dpsi - ap * du) / det
                else:
                    q, dq = ((u - uc) - av * (psi - pc)) / det, (du - av * dpsi) / det
                amp.append(math.hypot(q, dq / w))
            th = [r[0] for r in num]
            n = len(th)
            mt, ma = sum(th) / n, sum(amp) / n
            slope = sum((t - mt) * (x - ma) for t, x in zip(th, amp)) / sum((t - mt) ** 2 for t in th)
            print('%d\t%s\t%.6e\t%.6e\t%.6e' % (k, mode, slope * (th[-1] - th[0]) / ma, (max(amp) - min(amp)) / ma, ma))


def main(argv):
    if len(argv) == 4 and argv[1] == 'slew':
        slew(argv[2], argv[3])
    elif len(argv) == 3 and argv[1] == 'drift':
        drift(argv[2])
    else:
        sys.exit(__doc__)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
