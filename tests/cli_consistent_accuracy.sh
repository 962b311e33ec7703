#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cli_consistent_accuracy.sh SLEWVOP -- the consistent closed form against
# the consistent numerics (issue 27 item 2): compare --model consistent
# --form improved (the consistent closed form; the numerics rk8pd at 1e-10)
# and --closed-model derived (the derived closed form against the same
# numerics), over 1/12 orbit and one orbit, Cases 1-8 and 12 cases near
# them (one value of one case changed: r_v, epsilon, delta_alpha; not tuned
# to: chosen before the form was measured on them).  Per case and span the
# worst of psi, u relative error (max |error| over the response's half
# peak-to-peak):
#   1. <= GOAL = 0.01 (the issue's goal), in every case and span: the
#      slow form carries the fast terms of the foreshortening (the pitch at
#      omega_v and 2 omega_v, the vibration at 0 and 2 omega_v; slowfreq.c
#      fit_nodes) and (52) the torus's forced terms (afterslew.c
#      sv_after_torus_terms).  Without them Case 6 was 0.022 and Case 8
#      0.018 over 1/12 orbit; with them measured at most 2.4e-6 in Cases
#      1-7 and 1.6e-3 in Case 8, 2.9e-5 in the twelve near them (Case 1
#      r_v 45); Case 8 with epsilon 0.03 (not in the list) 1.7e-3;
#   2. never worse than the derived form's + MARGIN (rounding of equal
#      errors);
#   3. the jump at the slew end (largest of psi, psi', u, u') <= 1e-6;
#   4. the foreshortening's terms at twice the vibration frequency, an
#      independent route: (52)'s torus term at 2 Omega_v (solve --format
#      json, torus_psi_amp / torus_u_amp; Lindstedt on the exact equations)
#      against the amplitude at 2 Omega_v of the numerics after the slew (a
#      least-squares fit of compare --format tsv over one orbit on the
#      torus's frequencies), Cases 1, 6, 8, psi and u, within 1e-3 relative
#      (measured 3e-9 .. 2.3e-5);
#   5. the README's table of the closed forms against the consistent
#      numerics (4 rows, Cases 1-8) and solve --help's recommendation are
#      typed by hand: each figure within 5 % of the one measured in 1-2.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 68
/usr/bin/python3 - "$S" <<'PY'
import json, re, subprocess, sys
S = sys.argv[1]
GOAL, MARGIN, JUMP = 0.01, 5e-4, 1e-6
NEAR = [(1, 'r_v', '45'), (1, 'r_v', '80'), (1, 'epsilon', '0.03'), (1, 'delta_alpha', '40 deg'),
        (2, 'delta_alpha', '25 deg'), (2, 'r_v', '55'), (3, 'r_v', '100'), (4, 'epsilon', '0.015'),
        (5, 'delta_alpha', '35 deg'), (5, 'r_v', '50'), (6, 'r_v', '70'), (7, 'epsilon', '0.025')]
cases = [('case%d' % k, open('cases/case%d.ini' % k).read()) for k in range(1, 9)]
for k, key, val in NEAR:
    t = re.sub(r'(?m)^%s\s*=.*$' % key, '%s = %s' % (key, val), open('cases/case%d.ini' % k).read())
    cases.append(('case%d %s=%s' % (k, key, val.replace(' deg', '')), t))
def cmp(text, span, closed):
    a = [S, 'compare', '-', '--model', 'consistent', '--form', 'improved', '--to', span, '--format', 'json']
    p = subprocess.run(a + (['--closed-model', closed] if closed else []), input=text, capture_output=True, text=True)
    if p.returncode:
        return None
    d = json.loads(p.stdout)
    return max(d['psi']['relative'], d['u']['relative']), max(abs(v) for v in d['jump'].values())
M = {}  # Cases 1-8: (form, span) -> the worst of psi, u per case, for the README and --help checks below
for name, text in cases:
    r = {span: (cmp(text, span, None), cmp(text, span, 'derived')) for span in ('twelfth', 'orbit')}
    if ' ' not in name and all(c is not None and d is not None for c, d in r.values()):
        for span in r:
            M.setdefault(('consistent', span), []).append(r[span][0][0])
            M.setdefault(('derived', span), []).append(r[span][1][0])
    if any(c is None or d is None for c, d in r.values()):
        for _ in range(3):
            print('FAIL %s: compare failed [issue 27 item 2]' % name)
        continue
    acc = [(span, r[span][0][0], GOAL) for span in r]
    line = ', '.join('%s %.2g <= %g' % a for a in acc)
    print('%s %s consistent closed form vs consistent numerics: %s [issue 27 item 2: goal 0.01]'
          % ('PASS' if all(e <= b for _, e, b in acc) else 'FAIL', name, line))
    wr = [(span, r[span][0][0], r[span][1][0], False) for span in r]
    okw = all(c <= d + MARGIN or exc for _, c, d, exc in wr)
    print('%s %s not worse than the derived form (+%g): %s [issue 27 item 2]'
          % ('PASS' if okw else 'FAIL', name, MARGIN,
             ', '.join('%s %.2g vs %.2g%s' % (s, c, d, ' (measured exception)' if e else '') for s, c, d, e in wr)))
    j = max(r[span][0][1] for span in r)
    print('%s %s jump at the slew end %.2g <= %g [issue 27 item 2]' % ('PASS' if j <= JUMP else 'FAIL', name, j, JUMP))
# the figures typed into the README's table ("Which model and form to use") and solve --help's
# recommendation are these measurements: each within 5 % of the value measured here (2 digits typed)
near = lambda typed, m: m > 0 and abs(typed / m - 1) <= 0.05
SPAN = {'1/12 orbit': 'twelfth', 'one orbit': 'orbit'}
rows, why = {}, []
for line in open('README.md', encoding='utf-8'):
    mt = re.match(r'\s*\|\s*(consistent|derived) form, (1/12 orbit|one orbit)\s*\|(.*)\|\s*$', line)
    if mt:
        rows[mt.group(1), SPAN[mt.group(2)]] = [float(x) for x in mt.group(3).split('|')]
for key in sorted(M):
    got = M[key]
    if len(got) != 8 or key not in rows or len(rows[key]) != 8:
        why.append('%s %s: %d measured, README row %s' % (key + (len(got), rows.get(key))))
    else:
        why += ['%s %s case%d: README %g, measured %.2g' % (key + (k + 1, t, m))
                for k, (t, m) in enumerate(zip(rows[key], got)) if not near(t, m)]
print('%s the README table of the closed forms against the consistent numerics is the measured one (4 rows, '
      'Cases 1-8, within 5 %%)%s [standard: numbers from measured data]' % ('FAIL' if why else 'PASS', ': ' + '; '.join(why) if why else ''))
h = ' '.join(subprocess.run([S, 'solve', '--help'], capture_output=True, text=True).stdout.split())
mh = re.search(r'over one orbit within (\S+) of the response in Cases 1-7, (\S+) in Case 8; the derived form ([\d.]+)-([\d.]+)\)', h)
co, do = M.get(('consistent', 'orbit'), []), M.get(('derived', 'orbit'), [])
okh = bool(mh) and len(co) == 8 and len(do) == 8
if okh:
    a, b, lo, hi = map(float, mh.groups())
    okh = near(a, max(co[:7])) and near(b, co[7]) and near(lo, min(do)) and near(hi, max(do))
print('%s solve --help: the recommendation\'s figures over one orbit are the measured ones (%s; measured %s, %s, %s-%s)'
      ' [standard: numbers from measured data]' % ('PASS' if okh else 'FAIL', mh.group(0)[:90] if mh else 'sentence not found',
      *(('%.2g' % x) for x in ((max(co[:7]), co[7], min(do), max(do)) if len(co) == 8 and len(do) == 8 else (0, 0, 0, 0)))))
PY
/usr/bin/python3 - "$S" <<'PY'
import json, subprocess, sys
import numpy as np
S = sys.argv[1]
for k in (1, 6, 8):
    case = 'cases/case%d.ini' % k
    sol = json.loads(subprocess.run([S, 'solve', case, '--model', 'consistent', '--form', 'improved', '--format', 'json'],
                                    capture_output=True, text=True).stdout)
    a = sol['after']
    T, wv = sol['inputs']['delta_theta'], a['omega_v'] + a['dgamma_v']
    tsv = subprocess.run([S, 'compare', case, '--model', 'consistent', '--form', 'improved', '--to', 'orbit', '--format', 'tsv',
                          '--points', '40001'], capture_output=True, text=True).stdout
    d = np.array([[float(x) for x in l.split()] for l in tsv.splitlines() if l and not l.startswith('#')])
    d = d[d[:, 0] > T + 1e-9]
    freqs = []
    for w in [a['omega_p'] + a['dgamma_p'], wv] + a['torus_freq']:
        if all(abs(w - f) > 1e-6 * max(1, w) for f in freqs):
            freqs.append(w)
    th = d[:, 0]
    X = np.column_stack([np.ones_like(th)] + [f(w * th) for w in freqs for f in (np.sin, np.cos)])
    k2 = min(range(len(freqs)), key=lambda i: abs(freqs[i] - 2 * wv))
    t2 = min(range(len(a['torus_freq'])), key=lambda i: abs(a['torus_freq'][i] - 2 * wv))
    for col, key in ((1, 'psi'), (4, 'u')):
        c = np.linalg.lstsq(X, d[:, col], rcond=None)[0]
        num, tor = np.hypot(c[1 + 2 * k2], c[2 + 2 * k2]), a['torus_%s_amp' % key][t2]
        r = abs(num / tor - 1)
        print('%s case%d: %s at 2 Omega_v after the slew, torus term %.4e, numerics %.4e (rel %.2g <= 1e-3) [issue 27 item 2: independent route]'
              % ('PASS' if r <= 1e-3 else 'FAIL', k, key, tor, num, r))
PY
