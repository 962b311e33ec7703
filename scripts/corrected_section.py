#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""corrected_section.py SLEWVOP OUTDIR -- the numbers of the corrected Section 6 (issue 18).

For Cases 1-8 (cases/caseN.ini) over 1/12 orbit (to pi/6) and one orbit:
  - the paper's closed form against the derived numerics: for Cases 1-4 the
    expressions as printed (paper/caseN.printed, evaluated here at face
    value), for Cases 5-8 (the paper prints figures only) the paper's method
    on the printed equations as slewvop computes it (analytic --model paper);
  - the corrected form (analytic --model derived --form improved) against the
    same numerics (integrate --model derived), checked against compare's own
    psi.relative, u.relative (a second route: its own grid and integration;
    they must agree to 5 % of the value or 2e-4, else the script fails);
  - the derived model with the paper's form (compare --model derived);
  - the frequency sweep of the slow form (solve --format json: omega_v at
    s = 0 and s = 1 from the derivative of the phase polynomial phi_v) and
    the criterion |omega_v(alpha_f) - omega_v(alpha_0)| Delta theta;
  - the jump at Delta theta of the corrected form (compare JSON), both models;
  - after the slew: the torus frequency of (52) (solve JSON slow.torus), its
    first pass (the first-order average), the linear eigenvalue with the
    gyroscopic C (frequencies --model derived) and, for Case 8, the derived
    numerics' frequency from the zero crossings over two orbits.
Writes OUTDIR/tex/corrected.tex (macros \\corr..., two tables),
OUTDIR/tex/correctedforms.tex (the corrected forms, solve --format tex) and
OUTDIR/data/corrected_fig.tsv (the errors along theta of the case the
paper's form gets most wrong).  The relative error is compare's:
max |closed form - numerics| / amplitude, amplitude = (max - min)/2 of the
numerics over the span.  Reads what the Makefile's rules of the same commands
made (not run twice): OUTDIR/data/corrformN.json and corrformN.tex (solve
--model derived --form improved --format json, tex) and
OUTDIR/data/claims/cmp_improved_twelfthN.json (compare --form improved
--format json --to twelfth, the default span).  Standard library only."""
import json
import math
import os
import re
import subprocess
import sys

SPANS = (("twelfth", 2001), ("orbit", 4001))


def run(sv, args):
    r = subprocess.run([sv] + args, capture_output=True, text=True)
    if r.returncode:
        sys.exit("corrected_section.py: %s %s: %s" % (sv, " ".join(args), r.stderr.strip()))
    return r.stdout


def made(out, name):
    """a file of OUTDIR that the Makefile's rule of the same command made (read, not run again)"""
    path = os.path.join(out, name)
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        sys.exit("corrected_section.py: %s: %s (make it first: make %s)" % (path, e.strerror, path))


def tsv(text):
    return [[float(x) for x in line.split("\t")] for line in text.splitlines() if line and not line.startswith("#")]


# ---- the printed expressions (paper/caseN.printed, see src/checks/printed.h) ----
NUM = r"[0-9]*\.?[0-9]+"


def split_terms(expr):
    expr = expr.replace("\u2212", "-").replace("\u2013", "-").replace("theta", "θ")
    out, depth, cur = [], 0, ""
    for ch in expr:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch in "+-" and depth == 0 and cur.strip():
            out.append(cur)
            cur = ""
        cur += ch
    if cur.strip():
        out.append(cur)
    return [t.replace(" ", "") for t in out]


def term_fn(t):
    sign = -1.0 if t.startswith("-") else 1.0
    t = t.lstrip("+-")
    m = re.fullmatch(r"(%s)?(?:\(([+-]?%s)θ([+-]%s)\))?(?:sin\((%s)θ(?:([+-]%s))?\))?" % (NUM, NUM, NUM, NUM, NUM), t)
    if not m:
        sys.exit("corrected_section.py: cannot read the printed term '%s'" % t)
    c, a, b, f, p = m.groups()
    c = float(c) if c else 1.0
    if f is None:  # a constant
        return lambda th: sign * c
    a, b, f, p = (float(a) if a else 0.0), (float(b) if b else 1.0), float(f), (float(p) if p else 0.0)
    if m.group(2) is None:
        a, b = 0.0, 1.0
    return lambda th: sign * c * (a * th + b) * math.sin(f * th + p)


def read_printed(path):
    sec, key, exprs = None, None, {}
    for line in open(path, encoding="utf-8"):
        if line.startswith("#") or not line.strip():
            continue
        if line.startswith("["):
            sec = line.strip()[1:-1]
            continue
        if sec in ("during", "after"):
            if line[0].isspace():
                exprs[(sec, key)] += " " + line.strip()
            else:
                key, val = line.split("=", 1)
                key = key.strip()
                exprs[(sec, key)] = val.strip()
    fns = {k: [term_fn(t) for t in split_terms(v)] for k, v in exprs.items()}
    return lambda sec, key, th: sum(f(th) for f in fns[(sec, key)])


def rel(num, ana, col):
    vals = [r[col] for r in num]
    amp = 0.5 * (max(vals) - min(vals))
    return max(abs(a - n) for a, n in zip(ana, vals)) / amp


def lstsq(X, y):
    """least squares by the normal equations (Gauss-Jordan, partial pivoting)"""
    n = len(X[0])
    A = [[sum(r[i] * r[j] for r in X) for j in range(n)] + [sum(r[i] * v for r, v in zip(X, y))] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(A[r][c]))
        A[c], A[p] = A[p], A[c]
        for r in range(n):
            if r != c:
                f = A[r][c] / A[c][c]
                A[r] = [a - f * b for a, b in zip(A[r], A[c])]
    return [A[i][n] / A[i][i] for i in range(n)]


def numeric_omega_v(sv, case, T, aft, wp):
    """the derived numerics' vibration frequency after the slew over two orbits:
    upward zero crossings t_k of the vibration mode coordinate of (52) (its
    centre and shapes), least squares t_k = t0 + k P + the pitch's phase
    modulation (sin, cos of wp t, 2 wp t); as tests/test_corrected.c does"""
    num = tsv(run(sv, ["integrate", case, "--model", "derived", "--to", "%.17g" % (4 * math.pi), "--points", "40001"]))
    pc, uc, ap, av = aft["psi0"] + aft["A13"], aft["A23"], aft["alpha_p"], aft["alpha_v"]
    q = [((r[3] - uc) - av * (r[1] - pc)) / (1 - ap * av) for r in num]
    tk = [num[i - 1][0] + (num[i][0] - num[i - 1][0]) * (-q[i - 1]) / (q[i] - q[i - 1])
          for i in range(1, len(num)) if num[i - 1][0] > T and q[i - 1] < 0 <= q[i]]
    X = [[1, j, math.sin(wp * t), math.cos(wp * t), math.sin(2 * wp * t), math.cos(2 * wp * t)] for j, t in enumerate(tk)]
    return 2 * math.pi / lstsq(X, tk)[1]


def main(argv):
    sv, out = argv[1], argv[2]
    os.makedirs(os.path.join(out, "tex"), exist_ok=True)
    os.makedirs(os.path.join(out, "data"), exist_ok=True)
    rows, forms, series = [], [], {}
    for k in range(1, 9):
        case = "cases/case%d.ini" % k
        js = json.loads(made(out, "data/corrform%d.json" % k))
        slow = js["during"]["slow"]
        T = slow["T"]
        phi = slow["phi_v"]
        w0 = phi[1] / T
        w1 = sum(i * c for i, c in enumerate(phi)) / T
        row = {"case": k, "dtheta": T, "w0": w0, "w1": w1, "crit": abs(w1 - w0) * T}
        # the slowness of each mode, delta_m = max |(m_m omega_m)'| / (m_m omega_m^2) over the
        # slew: m_m omega_m is N_m(0) / W_m^2, so (N_m)'/N_m = -2 W_m'/W_m (report/corrected.tex)
        for md in "pv":
            W, ph = slow["W_" + md], slow["phi_" + md]
            dl = 0.0
            for j in range(201):
                s = j / 200
                w = sum(c * s ** i for i, c in enumerate(W))
                dw = sum(i * c * s ** (i - 1) for i, c in enumerate(W) if i) / T
                om = sum(i * c * s ** (i - 1) for i, c in enumerate(ph) if i) / T
                dl = max(dl, abs(2 * dw / w) / om)
            row["delta_" + md] = dl
        # after the slew: the torus frequency of (52), its first pass (the
        # first-order average) and the linear eigenvalue with the gyroscopic C
        tor, aft = slow["torus"], js["after"]
        fq = json.loads(run(sv, ["frequencies", case, "--model", "derived", "--format", "json"]))
        det53 = aft["C13"] * aft["C24"] - aft["C23"] * aft["C14"]
        row["torus"] = {"ok": tor["converged"], "passes": tor["passes"], "w": tor["omega"][1], "w1": tor["omega_first_order"][1],
                        "wc": fq["omega_v"], "mean_psi": tor["mean_state"][0] - (aft["psi0"] - aft["D23"] * aft["C14"] / det53),
                        "A_v": aft["A_v"]}
        if k == 8:
            row["torus"]["wnum"] = numeric_omega_v(sv, case, T, aft, tor["omega"][0])
        printed = read_printed("paper/case%d.printed" % k) if k <= 4 else None
        for span, n in SPANS:
            num = tsv(run(sv, ["integrate", case, "--model", "derived", "--to", span, "--points", str(n)]))
            th = [r[0] for r in num]
            cor = tsv(run(sv, ["analytic", case, "--model", "derived", "--form", "improved", "--to", span,
                               "--points", str(n)]))
            if printed:
                pp = [printed("during" if t <= T else "after", "psi", t) for t in th]
                pu = [printed("during" if t <= T else "after", "u", t) for t in th]
            else:
                pap = tsv(run(sv, ["analytic", case, "--model", "paper", "--to", span, "--points", str(n)]))
                pp, pu = [r[1] for r in pap], [r[3] for r in pap]
            row["P", span] = (rel(num, pp, 1), rel(num, pu, 3))
            row["I", span] = (rel(num, [r[1] for r in cor], 1), rel(num, [r[3] for r in cor], 3))
            cmp_i = json.loads(run(sv, ["compare", case, "--model", "derived", "--form", "improved", "--to", span,
                                        "--format", "json"]))
            cmp_d = json.loads(run(sv, ["compare", case, "--model", "derived", "--to", span, "--format", "json"]))
            for mine, theirs in zip(row["I", span], (cmp_i["psi"]["relative"], cmp_i["u"]["relative"])):
                if abs(mine - theirs) > max(0.05 * theirs, 2e-4):
                    sys.exit("corrected_section.py: case %d %s: %.4g here, %.4g by compare" % (k, span, mine, theirs))
            row["D", span] = (cmp_d["psi"]["relative"], cmp_d["u"]["relative"])
            row["jump"] = max(abs(v) for v in cmp_i["jump"].values())
            series[k, span] = (th, [a - b[1] for a, b in zip(pp, num)], [a[1] - b[1] for a, b in zip(cor, num)],
                               [a - b[3] for a, b in zip(pu, num)], [a[3] - b[3] for a, b in zip(cor, num)])
        cmp_p = json.loads(made(out, "data/claims/cmp_improved_twelfth%d.json" % k))
        row["jump_paper"] = max(abs(v) for v in cmp_p["jump"].values())
        rows.append(row)
        forms.append(made(out, "data/corrform%d.tex" % k))
    # the case the paper's form gets most wrong over 1/12 orbit (the span of the
    # paper's figures; over one orbit it loses the vibration phase in every case)
    wspan = "twelfth"
    worst = max(rows, key=lambda r: max(r["P", wspan]))
    th, pe, ce, pue, cue = series[worst["case"], wspan]
    with open(os.path.join(out, "data", "corrected_fig.tsv"), "w") as f:
        f.write("# theta psi_err_paper psi_err_corrected u_err_paper u_err_corrected (case %d, %s)\n" % (worst["case"], wspan))
        for v in zip(th, pe, ce, pue, cue):
            f.write("\t".join("%.9g" % x for x in v) + "\n")
    pct = lambda x: "%.2f" % (100 * x)
    L = ["% generated by scripts/corrected_section.py -- do not edit"]
    mac = lambda name, v: L.append("\\newcommand{\\%s}{%s}" % (name, v))
    allI = [x for r in rows for s, _ in SPANS for x in r["I", s]]
    allD = [x for r in rows for s, _ in SPANS for x in r["D", s]]
    mac("corrWorstI", pct(max(allI)))
    mac("corrWorstIpsi", pct(max(r["I", s][0] for r in rows for s, _ in SPANS)))
    mac("corrWorstIu", pct(max(r["I", s][1] for r in rows for s, _ in SPANS)))
    mac("corrWorstD", pct(max(allD)))
    mac("corrWorstP", pct(max(max(r["P", "twelfth"]) for r in rows)))
    mac("corrWorstPorbit", pct(max(max(r["P", "orbit"]) for r in rows)))
    mac("corrMinPuorbit", pct(min(r["P", "orbit"][1] for r in rows)))
    mac("corrWorstCase", str(worst["case"]))
    mac("corrJumpMax", "%.1e" % max(max(r["jump"], r["jump_paper"]) for r in rows))
    mac("corrDeltaP", "%.2g" % max(r["delta_p"] for r in rows))
    mac("corrDeltaV", "%.2g" % max(r["delta_v"] for r in rows))
    mac("corrCritMin", "%.3f" % min(r["crit"] for r in rows))
    mac("corrCritMax", "%.3f" % max(r["crit"] for r in rows))
    mac("corrSweepMin", "%.2f" % min(abs(r["w1"] - r["w0"]) for r in rows))
    mac("corrSweepMax", "%.2f" % max(abs(r["w1"] - r["w0"]) for r in rows))
    # the criterion: the derived paper form's u error over 1/12 orbit against the phase a
    # constant (mean) frequency loses, |Delta omega_v| Delta theta / 8 (linear sweep)
    ratios = sorted(r["D", "twelfth"][1] / (r["crit"] / 8) for r in rows)
    mac("corrRatioMin", "%.2f" % ratios[0])
    mac("corrRatioMax", "%.2f" % ratios[-1])
    one = 8 * 0.01 / ratios[-1]  # the criterion for 1 % in u
    mac("corrCritOnePct", "%.3f" % one)
    below = [str(r["case"]) for r in rows if r["crit"] <= one]
    mac("corrCritBelowOnePct", ("Case~" if len(below) == 1 else "Cases~") + ", ".join(below) if below else "none")
    entries = [(r["case"], s, q) for r in rows for s, _ in SPANS for q in (0, 1)]
    worse = [(k, s, q) for k, s, q in entries if rows[k - 1]["I", s][q] > rows[k - 1]["D", s][q] + 1e-3]
    mac("corrBetterCount", str(len(entries) - len(worse)))
    mac("corrNeverWorse", "never worse" if not worse else "worse in %d" % len(worse))
    mac("corrWorseList", "; ".join("Case~%d, %s over %s: %s\\,\\%% against %s\\,\\%%" % (
        k, "$u$" if q else "$\\psi$", "1/12 orbit" if s == "twelfth" else "one orbit",
        pct(rows[k - 1]["I", s][q]), pct(rows[k - 1]["D", s][q])) for k, s, q in worse) or "none")
    # the clause the text prints: nothing when there is no exception
    mac("corrWorseClause", "" if not worse else "; the exception%s: %s" % ("s" if len(worse) > 1 else "", "; ".join(
        "Case~%d, %s over %s: %s\\,\\%% against %s\\,\\%%" % (
            k, "$u$" if q else "$\\psi$", "1/12 orbit" if s == "twelfth" else "one orbit",
            pct(rows[k - 1]["I", s][q]), pct(rows[k - 1]["D", s][q])) for k, s, q in worse)))
    # after the slew: the torus frequencies (improved_torus.h)
    t8 = rows[7]["torus"]
    mac("corrTwFirst", "%.5f" % t8["w1"])
    mac("corrTwC", "%.5f" % t8["wc"])
    mac("corrTwTorus", "%.5f" % t8["w"])
    mac("corrTwNum", "%.5f" % t8["wnum"])
    mac("corrTwDiff", "%.1e" % abs(t8["w"] - t8["wnum"]))
    mac("corrTwPasses", str(t8["passes"]))
    mac("corrTwEightShift", "%.1e" % abs(t8["w"] - t8["w1"]))
    mac("corrTwEightPhase", "%.1e" % (abs(t8["w"] - t8["w1"]) * (2 * math.pi - rows[7]["dtheta"])))
    mac("corrTwEightMean", "%.4f rad %s" % (abs(t8["mean_psi"]), "below" if t8["mean_psi"] < 0 else "above"))
    # over the converged tori only (an unconverged one has no torus rate)
    conv = [r for r in rows if r["torus"]["ok"]]
    shifts = [abs(r["torus"]["w"] - r["torus"]["w1"]) for r in conv]
    mac("corrTwShiftMin", "%.1e" % min(shifts) if shifts else "none")
    mac("corrTwShiftMax", "%.1e" % max(shifts) if shifts else "none")
    mac("corrTwAllConverged", "all" if len(conv) == len(rows) else "not all")
    mac("corrTwPassesMax", str(max(r["torus"]["passes"] for r in conv)) if conv else "none")
    # Table 1: errors of the paper's form and the corrected form, both spans
    L.append("\\begin{table}[htbp]\\centering\\footnotesize\\setlength{\\tabcolsep}{3.2pt}")
    L.append("\\caption{The paper's closed form (Cases 1--4 as printed; 5--8: the paper's method on its "
             "equations, computed) and the corrected form (derived model, slowly varying frequencies, "
             "\\texttt{--model derived --form improved}) against the numerics of the derived model: "
             "largest error over the span in \\% of the response.  $\\Delta\\omega_v\\Delta\\theta$: the frequency "
             "change over the slew times its duration (rad).}\\label{t:corrected}")
    L.append("\\begin{tabular}{@{}r r rrrr rrrr rr@{}}\\toprule")
    L.append(" & & \\multicolumn{4}{c}{paper's form} & \\multicolumn{4}{c}{corrected form} & "
             "\\multicolumn{2}{c}{derived, paper's form}\\\\")
    L.append("\\cmidrule(lr){3-6}\\cmidrule(lr){7-10}\\cmidrule(l){11-12}")
    L.append("case & $\\Delta\\omega_v\\Delta\\theta$ & $\\psi$ 1/12 & $u$ 1/12 & $\\psi$ orbit & $u$ orbit & "
             "$\\psi$ 1/12 & $u$ 1/12 & $\\psi$ orbit & $u$ orbit & $\\psi$ 1/12 & $u$ 1/12\\\\\\midrule")
    for r in rows:
        cells = [str(r["case"]) + ("" if r["case"] <= 4 else "$^c$"), "%.3f" % r["crit"]]
        cells += [pct(r["P", "twelfth"][0]), pct(r["P", "twelfth"][1]), pct(r["P", "orbit"][0]), pct(r["P", "orbit"][1])]
        cells += [pct(r["I", "twelfth"][0]), pct(r["I", "twelfth"][1]), pct(r["I", "orbit"][0]), pct(r["I", "orbit"][1])]
        cells += [pct(r["D", "twelfth"][0]), pct(r["D", "twelfth"][1])]
        L.append(" & ".join(cells) + "\\\\")
    L.append("\\bottomrule\\end{tabular}")
    L.append("\n\\smallskip\\footnotesize $^c$ computed: the paper prints no closed form for Cases 5--8.  "
             "Largest jump of the corrected form at $\\Delta\\theta$ (in $\\psi,\\psi',u,u'$; both models): "
             "\\corrJumpMax.")
    L.append("\\end{table}")
    with open(os.path.join(out, "tex", "corrected.tex"), "w") as f:
        f.write("\n".join(L) + "\n")
    with open(os.path.join(out, "data", "corrected_fig.dt"), "w") as f:
        f.write("%.9g\n" % (worst["dtheta"] * 180 / math.pi))
    with open(os.path.join(out, "tex", "correctedforms.tex"), "w") as f:
        f.write("% generated by scripts/corrected_section.py: paper/caseN.printed as printed (Cases 1-4),\n"
                "% then solve --model derived --form improved --format tex from 'During slewing'\n")
        for k, text in enumerate(forms, 1):
            f.write("\\subsection*{Case %d}\n" % k)
            if k <= 4:
                f.write("\\noindent As printed (\\cmd{paper/case%d.printed}):\n{\\footnotesize\\begin{verbatim}\n" % k)
                sec, lines = None, []
                for l in open("paper/case%d.printed" % k, encoding="utf-8"):
                    if l.startswith("["):
                        sec = l.strip()[1:-1]
                        if sec in ("during", "after"):
                            lines.append("%s the slew:\n" % sec)
                    elif sec in ("during", "after") and l.strip() and not l.startswith("#"):
                        lines.append(l.replace("θ", "t"))
                f.write("".join(lines))
                f.write("\\end{verbatim}}\n\\noindent Corrected:\n")
            f.write("{\\scriptsize\\sloppy\n%s}\n" % text[text.index("\\noindent During slewing"):])
    # the table in plain text for the issue note
    for r in rows:
        print("case%d crit %.3f  paper %s  corrected %s  derived-paper %s  jump %.1e/%.1e" % (
            r["case"], r["crit"], " ".join("%.4f" % x for s, _ in SPANS for x in r["P", s]),
            " ".join("%.4f" % x for s, _ in SPANS for x in r["I", s]),
            " ".join("%.4f" % x for s, _ in SPANS for x in r["D", s]), r["jump"], r["jump_paper"]))
    print("worst case of the paper's form: %d (%s); criterion ratios %.2f-%.2f" % (worst["case"], wspan, ratios[0], ratios[-1]))
    for r in rows:
        t = r["torus"]
        print("case%d after the slew: omega_v first order %s, linear with C %.7f, torus %.7f (%d passes)%s; mean psi shift %.2e" % (
            r["case"], "none" if t["w1"] is None else "%.7f" % t["w1"], t["wc"], t["w"], t["passes"], ", numerics %.7f" % t["wnum"] if "wnum" in t else "", t["mean_psi"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
