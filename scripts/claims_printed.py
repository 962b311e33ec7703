#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""claims_printed.py DATA -- the paper's printed Cases 1-4 closed forms against (12)-(15) (issue 30.4).

For Cases 1-4 the expressions of paper/caseK.printed, evaluated as printed
(every number as the paper prints it: the reader of corrected_section.py),
against the numerical solution of the paper's equations (12)-(15) in
DATA/data/caseK.tsv (1/12 orbit) and DATA/data/orbitK.tsv (one orbit), both
`compare --format tsv` (columns theta psi_num psi_ana psi_lin u_num u_ana
u_lin).  The relative error is compare's: max |form - numerics| over the
span / (half the peak-to-peak of the numerics).  Second route: the same
function applied to the psi_ana, u_ana columns (our closed form) must give
compare's own psi.relative, u.relative of DATA/data/claims/cmp_paper_SPANK.json
to 5 % of the value or 2e-4 (their grids differ), else the script fails.
Prints TSV '# case span psi_rel u_rel ours_psi_rel ours_u_rel': the printed
form's errors and ours.  Standard library only."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from corrected_section import read_printed  # noqa: E402  (one reader of the printed format)

SPANS = (('twelfth', 'case'), ('orbit', 'orbit'))


def rel(num, form):
    amp = 0.5 * (max(num) - min(num))
    return max(abs(a - n) for a, n in zip(form, num)) / amp


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    data = argv[1]
    print('# case span psi_rel u_rel ours_psi_rel ours_u_rel')
    for k in range(1, 5):
        printed = read_printed('paper/case%d.printed' % k)
        with open(os.path.join(data, 'data', 'solve%d.json' % k)) as f:
            T = json.load(f)['inputs']['delta_theta']
        for span, stem in SPANS:
            with open(os.path.join(data, 'data', '%s%d.tsv' % (stem, k))) as f:
                rows = [[float(x) for x in line.split()] for line in f if line.strip() and not line.startswith('#')]
            th = [r[0] for r in rows]
            sec = ['during' if t <= T else 'after' for t in th]
            pp = [printed(s, 'psi', t) for s, t in zip(sec, th)]
            pu = [printed(s, 'u', t) for s, t in zip(sec, th)]
            pn, un = [r[1] for r in rows], [r[4] for r in rows]
            ours = (rel(pn, [r[2] for r in rows]), rel(un, [r[5] for r in rows]))
            with open(os.path.join(data, 'data', 'claims', 'cmp_paper_%s%d.json' % (span, k))) as f:
                cj = json.load(f)
            for mine, theirs in zip(ours, (cj['psi']['relative'], cj['u']['relative'])):
                if abs(mine - theirs) > max(0.05 * theirs, 2e-4):
                    sys.exit('claims_printed.py: case %d %s: our form %.4g here, %.4g by compare' % (k, span, mine, theirs))
            print('%d\t%s\t%.6e\t%.6e\t%.6e\t%.6e' % (k, span, rel(pn, pp), rel(un, pu), ours[0], ours[1]))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
