#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""verdict_rates.py SLEWVOP N SEED [TOL [OPTION...]] -- how often analytic's verdict (the
estimate of the warnings' machinery) agrees with compare's (the measured
error), on N random spacecraft (issue 28 item 5).

The sample: `slewvop sweep cases/case1.ini --random N --seed SEED`, the
distribution of src/model/randcase.h (physical bodies: every J0i obeys the
triangle inequality; r_v, epsilon, l/L, the slew and the start state as stated
there); the degenerate ones (sweep's status not ok) are left out.  Each is
written as a case file with sweep's printed values and judged twice at
tolerance TOL (default 0.05, SV_VERDICT_TOL) over the commands' default span
(theta 0 to pi/6):
  estimate  `analytic CASE --tolerance TOL`: its verdict line on stderr
            ("holds" / "does not hold")
  measured  `compare CASE... --format json`: max(psi.relative, u.relative)
            against TOL (the verdict of `compare --tolerance TOL`)
OPTIONs (e.g. --model derived --form improved) go to both commands: the
closed form judged.  A bad case is one whose measured error exceeds TOL.  Prints one TSV row per
case (index, estimate, measured, flagged, bad) and the summary line
  # catch K/B = R [lo, hi]; false flags F/G = R [lo, hi]; agree A/N
with 95 % Clopper-Pearson intervals (exact binomial, bisection on the
binomial sums: warnings_table.clopper_pearson).  Standard library only."""
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from warnings_table import clopper_pearson  # noqa: E402 (the one exact interval of scripts/)

SPAN = "twelfth"  # the default --to of analytic and compare (pi/6)


def run(args, check=True):
    p = subprocess.run(args, capture_output=True, text=True)
    if check and p.returncode != 0:
        sys.exit("verdict_rates.py: %s: %s" % (" ".join(args), p.stderr.strip()))
    return p


CASE = """[case]
title = random spacecraft {seed}/{index}
[spacecraft]
epsilon = {epsilon}
length_ratio = {length_ratio}
r_v = {r_v}
J01 = {J01}
J02 = {J02}
J03 = {J03}
[slew]
alpha0 = {alpha0} rad
delta_alpha = {delta_alpha} rad
delta_theta = {delta_theta} rad
[initial]
psi = {psi} rad
dpsi = {dpsi}
u = {u}
du = {du}
"""


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    slew, n, seed = argv[1], int(argv[2]), int(argv[3])
    tol = float(argv[4]) if len(argv) > 4 else 0.05
    extra = argv[5:]
    out = run([slew, "sweep", "cases/case1.ini", "--random", str(n), "--seed", str(seed), "--to", SPAN, "-j", "1"]).stdout
    lines = [l for l in out.splitlines() if l.strip()]
    head = [l for l in lines if l.startswith("# index")][0].lstrip("# ").split()
    keys = [re.sub(r"\[.*\]", "", k) for k in head]
    rows = [dict(zip(keys, l.split("\t"))) for l in lines if not l.startswith("#")]
    rows = [r for r in rows if r["status"] == "ok"]
    with tempfile.TemporaryDirectory() as tmp:
        files = []
        for r in rows:
            path = os.path.join(tmp, "c%s.ini" % r["index"])
            with open(path, "w") as f:
                f.write(CASE.format(seed=seed, **r))
            files.append(path)
        est = []
        for path in files:
            p = run([slew, "analytic", path, "--radians", "exact", "--points", "2", "--tolerance", repr(tol)] + extra)
            line = [l for l in p.stderr.splitlines() if l.startswith("slewvop: verdict: ")][0]
            holds = ": the closed form holds on this case" in line
            if not holds and "does not hold" not in line:
                sys.exit("verdict_rates.py: no verdict in: " + line)
            e = float(re.search(r"estimated error (\S+) ", line).group(1))
            est.append((holds, e))
        cmp = json.loads(run([slew, "compare"] + files + ["--radians", "exact", "--format", "json"] + extra).stdout)
    print("# index\testimate\tmeasured\tflagged\tbad")
    K = B = F = G = agree = 0
    for r, (holds, e), c in zip(rows, est, cmp):
        m = max(c["psi"]["relative"], c["u"]["relative"])
        bad, flagged = m > tol, not holds
        print("%s\t%.4g\t%.4g\t%d\t%d" % (r["index"], e, m, flagged, bad))
        if bad:
            B += 1
            K += flagged
        else:
            G += 1
            F += flagged
        agree += flagged == bad
    cl, ch = clopper_pearson(K, B) if B else (0.0, 1.0)
    fl, fh = clopper_pearson(F, G) if G else (0.0, 1.0)
    print("# catch %d/%d = %.3f [%.3f, %.3f]; false flags %d/%d = %.3f [%.3f, %.3f]; agree %d/%d; tolerance %g, "
          "seed %d, %d of %d drawn not degenerate%s" % (K, B, K / B if B else 0, cl, ch, F, G, F / G if G else 0, fl, fh,
                                                        agree, len(rows), tol, seed, len(rows), n,
                                                        "; " + " ".join(extra) if extra else ""))


if __name__ == "__main__":
    main(sys.argv)
