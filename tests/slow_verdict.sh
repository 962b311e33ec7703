#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# slow_verdict.sh SLEWVOP -- the verdict's estimate against the measurement
# (issue 28 item 5): analytic's verdict (the a-posteriori estimate of the
# warnings' machinery) and compare's (the measured error) at the 5 %
# tolerance on random spacecraft (randcase.h, seed 1), by
# scripts/verdict_rates.py.  Measured on 400 (316 not degenerate; README
# "Your own spacecraft"): the paper form caught 267 of 267 bad closed forms
# (95 % Clopper-Pearson [0.986, 1]) with 0 of 49 false flags ([0, 0.073]);
# the corrected form (--model derived --form improved) 187 of 189 ([0.962,
# 0.999]) with 6 of 127 ([0.018, 0.100]).  Here the first 200 of that
# sample (the same spacecraft: randcase.h draws by seed and index), each
# rate against a bound at its interval's far end: about 50 s of CPU, so make
# test runs it and make check does not.
S=${1:-build/slewvop}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/lib.sh"
plan 3
PY=/usr/bin/python3
# the intervals by the script's bisection against their closed forms at the ends (k = 0, k = n) and a
# textbook value (5 of 20: [0.0866, 0.4910], e.g. Brown, Cai & DasGupta 2001)
"$PY" -c '
import importlib.util, sys
sp = importlib.util.spec_from_file_location("vr", "scripts/verdict_rates.py"); vr = importlib.util.module_from_spec(sp); sp.loader.exec_module(vr)
lo, hi = vr.clopper_pearson(0, 49); assert lo == 0 and abs(hi - (1 - 0.025 ** (1 / 49))) < 1e-9, hi
lo, hi = vr.clopper_pearson(267, 267); assert hi == 1 and abs(lo - 0.025 ** (1 / 267)) < 1e-9, lo
lo, hi = vr.clopper_pearson(5, 20); assert abs(lo - 0.0866) < 5e-5 and abs(hi - 0.4910) < 5e-5, (lo, hi)' \
  && ok "Clopper-Pearson: 0/49 -> [0, 1 - 0.025^(1/49)], 267/267 -> [0.025^(1/267), 1], 5/20 -> [0.0866, 0.4910]" "verdict_rates.py" \
  || bad "Clopper-Pearson" "verdict_rates.py" "an interval"
rates() {  # rates LABEL CATCH_MIN FALSE_MAX [OPTIONS]: the summary's catch and false-flag rates against bounds
    local label=$1 cmin=$2 fmax=$3; shift 3
    "$PY" scripts/verdict_rates.py "$S" 200 1 0.05 "$@" > "$T/v.tsv" 2>&1
    local sum; sum=$(tail -1 "$T/v.tsv")
    echo "$sum" | "$PY" -c '
import re, sys
s = sys.stdin.read(); cmin, fmax = float(sys.argv[1]), float(sys.argv[2])
m = re.search(r"catch (\d+)/(\d+) = \S+ \[\S+, \S+\]; false flags (\d+)/(\d+)", s)
k, b, f, g = map(int, m.groups())
assert b >= 50 and g >= 20, (b, g)          # enough of each for the rates to mean something
assert k / b >= cmin and f / g <= fmax, (k / b, f / g)' "$cmin" "$fmax" \
      && ok "$label: $sum" "issue 28 item 5: catch >= $cmin, false flags <= $fmax" || bad "$label" "issue 28 item 5" "$sum"
}
rates "paper form" 0.98 0.08
rates "corrected form" 0.96 0.10 --model derived --form improved
