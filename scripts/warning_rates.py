#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""warning_rates.py -- the catch and false-flag rates of a `slewvop sweep --random` table,
with exact (Clopper-Pearson) 95 % intervals.

Usage: warning_rates.py TABLE.tsv [TABLE.tsv ...]
Reads the rows (bad, warnings, status columns) of each table, pools them and prints
  catch: K/N = P % [lo, hi]   (bad closed forms with at least one warning; the notice
                               "torus" is not one, as in the table's summary)
  false flags: K/N = P % [lo, hi]   (good closed forms with at least one warning)
The interval: the p with P(X >= k | n, p) = 2.5 % and P(X <= k | n, p) = 2.5 %, found by
bisection on the binomial sums (warnings_table.clopper_pearson).  Standard library only."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from warnings_table import clopper_pearson  # noqa: E402 (the one exact interval of scripts/)


def main(paths):
    nb = kb = ng = kg = 0
    for path in paths:
        cols = None
        for line in open(path, encoding='utf-8'):
            if line.startswith('# index'):
                cols = line[2:].split()
                continue
            if line.startswith('#') or not line.strip():
                continue
            if cols is None:
                sys.exit('warning_rates: %s: no "# index" header (not a sweep --random table)' % path)
            r = dict(zip(cols, line.rstrip('\n').split('\t')))
            if r['status'] != 'ok':
                continue
            # warned: a code other than the notice "torus" (which rates (52) takes; sweep.c judge)
            warned = any(c not in ('-', 'torus') for c in r['warnings'].split(','))
            if r['bad'] == '1':
                nb += 1
                kb += warned
            else:
                ng += 1
                kg += warned
    for name, k, n in (('catch', kb, nb), ('false flags', kg, ng)):
        if n == 0:
            print('%s: none (0 closed forms)' % name)
            continue
        lo, hi = clopper_pearson(k, n)
        print('%s: %d/%d = %.2f %% [%.2f, %.2f] (95 %%, Clopper-Pearson)' % (name, k, n, 100 * k / n, 100 * lo, 100 * hi))
    return 0


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
