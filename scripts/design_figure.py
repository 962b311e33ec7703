#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""design_figure.py -- the data of the report's quiet-slew figure (issue 28 item 8).

Standard library only; every number comes from slewvop design:
  design CASE --tip-max L --from D1 --to D2 --points N --format json
      the closed form's after-slew tip amplitude on a dense scan (the curve)
  design CASE ... --points M --all-numerics --format json
      the consistent model's numerics on a coarse scan (the points)

Usage: design_figure.py SLEWVOP CASE.ini OUTDIR [D1 D2 N M]   (default 20 50 301 11)
Writes OUTDIR/design_curve.tsv ('# duration_s tip_m'), OUTDIR/design_points.tsv
('# duration_s tip_numerics_m tip_closed_m'), OUTDIR/design_zeros.tsv: each notch
of the closed-form curve (a local minimum of the dense scan, refined by the
vertex of the parabola through A^2) with its duration over the after-slew
vibration period 2 pi / omega_v* (`frequencies --model consistent`) and over the
during-slew one (`solve --model derived`, its physical during.omega_v_rad_s):
whether the coupled model keeps the classical zeros of the slew profile (16) at
whole numbers of vibration periods (each notch within WHOLE_TOL periods of one);
and OUTDIR/design_macros.tex, the numbers the report's caption quotes.
"""
import json
import math
import os
import subprocess
import sys


# a notch sits at a whole number of periods T when its duration D has
# |D/T - round(D/T)| at most this many periods
WHOLE_TOL = 0.05


def run(*args):
    return subprocess.run(list(args), check=True, capture_output=True, text=True).stdout


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    slew, case, out = argv[1], argv[2], argv[3]
    d1, d2, n, m = (float(argv[4]), float(argv[5]), int(argv[6]), int(argv[7])) if len(argv) > 7 else (20.0, 50.0, 301, 11)
    os.makedirs(out, exist_ok=True)
    common = [slew, "design", case, "--tip-max", "1e-6", "--from", repr(d1), "--to", repr(d2), "--format", "json"]
    dense = json.loads(run(*common, "--points", str(n)))
    coarse = json.loads(run(*common, "--points", str(m), "--all-numerics"))
    par = json.loads(run(slew, "params", case, "--format", "json"))
    omega_orbit = par["orbit"]["Omega"]
    w = json.loads(run(slew, "frequencies", case, "--model", "consistent", "--format", "json"))["omega_v"]
    period_s = 2 * math.pi / w / omega_orbit
    rows = [r for r in dense["scan"] if r["tip_amplitude"] is not None]
    with open(os.path.join(out, "design_curve.tsv"), "w") as f:
        f.write("# duration_s tip_m (closed form, --model derived --form improved)\n")
        for r in rows:
            f.write("%.10g\t%.6e\n" % (r["duration_s"], r["tip_amplitude"]))
    worst, npoints = 0.0, 0
    with open(os.path.join(out, "design_points.tsv"), "w") as f:
        f.write("# duration_s tip_numerics_m tip_closed_m (numerics: --model consistent)\n")
        for r in coarse["scan"]:
            if r["tip_amplitude_numerics"] is None or r["tip_amplitude"] is None:
                continue
            f.write("%.10g\t%.6e\t%.6e\n" % (r["duration_s"], r["tip_amplitude_numerics"], r["tip_amplitude"]))
            npoints += 1
            peak = max(r["tip_amplitude"], r["tip_amplitude_numerics"])
            worst = max(worst, abs(r["tip_amplitude_numerics"] - r["tip_amplitude"]) / peak)
    # the notches: local minima of the dense scan, each refined by the vertex
    # of the parabola through the three A^2 around it (A^2 = |a + b D|^2 is
    # quadratic in D near a zero of the complex amplitude)
    zeros = []
    h = rows[1]["duration_s"] - rows[0]["duration_s"] if len(rows) > 1 else 0.0
    for i in range(1, len(rows) - 1):
        a, b, c = (rows[j]["tip_amplitude"] for j in (i - 1, i, i + 1))
        if b < a and b <= c:
            den = a * a - 2 * b * b + c * c
            d = rows[i]["duration_s"] + (h * (a * a - c * c) / (2 * den) if den > 0 else 0.0)
            zeros.append((d, b))
    # the periods they may sit at: after the slew (frequencies --model
    # consistent: the beam's own vibration) and during it (solve --model
    # derived, its units out: the slew-mean frequency while the arm turns)
    sol = json.loads(run(slew, "solve", case, "--model", "derived", "--format", "json"))
    period_during = 2 * math.pi / sol["physical"]["during"]["omega_v_rad_s"]
    def offsets(T):  # distance of each notch to the nearest whole number of periods T
        return [abs(z / T - round(z / T)) for z, _ in zeros]
    off_a, off_d = offsets(period_s), offsets(period_during)
    with open(os.path.join(out, "design_zeros.tsv"), "w") as f:
        f.write("# notch_duration_s tip_m periods_after periods_during (after-slew period %.6g s, during %.6g s)\n"
                % (period_s, period_during))
        for z, amp in zeros:
            f.write("%.6f\t%.3e\t%.4f\t%.4f\n" % (z, amp, z / period_s, z / period_during))
    # the spacing: the least-squares slope of the notch durations on their index
    k = len(zeros)
    if k < 2:  # the caption's spacing and offsets need two notches: no "nan" in the report
        sys.exit("design_figure.py: %s from %g to %g s: %d notch%s of the residual vibration; the figure's "
                 "text needs at least 2 (a wider range or more rows)" % (case, d1, d2, k, "" if k == 1 else "es"))
    xm, ym = (k - 1) / 2, sum(z for z, _ in zeros) / k
    spacing = sum((i - xm) * (z - ym) for i, (z, _) in enumerate(zeros)) / sum((i - xm) ** 2 for i in range(k))
    whole_a = sum(o <= WHOLE_TOL for o in off_a)
    whole_d = sum(o <= WHOLE_TOL for o in off_d)
    keeps = whole_a == k
    with open(os.path.join(out, "design_macros.tex"), "w") as f:
        f.write("%% design_figure.py: %s from %g to %g s\n" % (case, d1, d2))
        f.write("\\newcommand{\\dsFrom}{%g}\n\\newcommand{\\dsTo}{%g}\n" % (d1, d2))
        f.write("\\newcommand{\\dsPeriod}{%.4f}\n" % period_s)
        f.write("\\newcommand{\\dsPeriodDuring}{%.4f}\n" % period_during)
        f.write("\\newcommand{\\dsNotches}{%d}\n" % k)
        f.write("\\newcommand{\\dsNotchSpacing}{%.4f}\n" % spacing)
        f.write("\\newcommand{\\dsWholeTol}{%g}\n" % WHOLE_TOL)
        f.write("\\newcommand{\\dsWholeAfter}{%d}\n" % whole_a)
        f.write("\\newcommand{\\dsWholeDuring}{%d}\n" % whole_d)
        f.write("\\newcommand{\\dsOffAfterMax}{%.2f}\n" % max(off_a))
        f.write("\\newcommand{\\dsOffDuringMax}{%.2f}\n" % max(off_d))
        f.write("\\newcommand{\\dsKeeps}{%s}\n" % ("keeps" if keeps else "does not keep"))
        f.write("\\newcommand{\\dsDuringSits}{%s}\n" % ("sit" if whole_d == k else "do not all sit"))
        f.write("\\newcommand{\\dsNumericsWorst}{%.2g}\n" % worst)
        f.write("\\newcommand{\\dsNumericsPoints}{%d}\n" % npoints)
        f.write("\\newcommand{\\dsAnswer}{%.6g}\n" % dense["duration_s"])
    print("%d notches %.4f s apart; at whole after-slew periods (%.4f s, within %g): %d, max offset %.2f; "
          "at whole during-slew periods (%.4f s): %d, max offset %.2f; numerics within %.2g of the closed form"
          % (k, spacing, period_s, WHOLE_TOL, whole_a, max(off_a), period_during, whole_d, max(off_d), worst))


if __name__ == "__main__":
    main(sys.argv)
