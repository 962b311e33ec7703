#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""claims_random.py SLEWVOP N SEED DIR [--box] -- the improved closed form on random spacecraft.

Draws N spacecraft (a fixed seed, so the same bytes every build) from ranges
around the paper's cases -- none of them one of the 8 cases -- writes each as a
case file in DIR, and runs `compare --to orbit --format json` with --form
paper and --form improved (one process each for all N: compare_all).  Prints TSV: the drawn values, psi.relative and
u.relative of both forms, the number of validity warnings (stderr) and a status (ok, or the first word of the error).
J01 = 0.1 and J02 = 0.5 as in the paper; J03 on [0.4, 0.6], where the
triangle inequalities of a body's principal moments hold (J03 <= J01 + J02,
J02 <= J01 + J03; it was drawn on [0.5, 0.9] before issue 16, three quarters
of the bodies impossible).
--box: from the box of the paper's eight cases instead (claim Z2, issue 30.4):
each value between the smallest and the largest the cases use, the values
all cases share held (epsilon 0.02, J03 0.6): length_ratio 2-5, r_v 60-120,
alpha0 0-60 deg, delta_alpha 30-45 deg, delta_theta 5-10 deg (Section 4:
"delta_theta is in the interval of 5-10 deg"), psi and u 0-0.1.
Standard library only."""
import json, os, random, subprocess, sys

RANGES = [  # key, low, high, unit
    ("epsilon", 0.005, 0.05, ""), ("length_ratio", 1.5, 6.0, ""), ("r_v", 30.0, 200.0, ""),
    ("J03", 0.4, 0.6, ""), ("alpha0", 0.0, 90.0, "deg"), ("delta_alpha", 10.0, 60.0, "deg"),
    ("delta_theta", 3.0, 15.0, "deg"), ("psi", -0.1, 0.1, "rad"), ("u", -0.1, 0.1, ""),
]
BOX = [  # the box of Cases 1-8 (cases/caseN.ini), the same keys and units
    ("epsilon", 0.02, 0.02, ""), ("length_ratio", 2.0, 5.0, ""), ("r_v", 60.0, 120.0, ""),
    ("J03", 0.6, 0.6, ""), ("alpha0", 0.0, 60.0, "deg"), ("delta_alpha", 30.0, 45.0, "deg"),
    ("delta_theta", 5.0, 10.0, "deg"), ("psi", 0.0, 0.1, "rad"), ("u", 0.0, 0.1, ""),
]


def case_text(v):
    g = lambda k: "%.6g%s" % (v[k], (" " + dict((r[0], r[3]) for r in RANGES)[k]).rstrip())
    return ("[case]\ntitle = random spacecraft\n[spacecraft]\nepsilon = %s\nlength_ratio = %s\nr_v = %s\n"
            "J01 = 0.1\nJ02 = 0.5\nJ03 = %s\n[slew]\nalpha0 = %s\ndelta_alpha = %s\ndelta_theta = %s\n"
            "[initial]\npsi = %s\ndpsi = 0\nu = %s\ndu = 0\n") % tuple(
                g(k) for k in ("epsilon", "length_ratio", "r_v", "J03", "alpha0", "delta_alpha", "delta_theta", "psi", "u"))


def compare_all(sv, paths, args):
    """[(returncode, JSON or None, stderr)] of `slewvop compare PATH ARGS --format json`
    for each path, as if run one by one: one process for all of them (compare
    A.ini B.ini ...: one JSON array, each warning line naming its file); one
    process each where that fails (an error in one of them) or a line of its
    stderr names no file of the list"""
    if len(paths) > 1:
        p = subprocess.run([sv, "compare"] + list(paths) + list(args) + ["--format", "json"],
                           capture_output=True, text=True)
        if p.returncode == 0:
            objs = json.loads(p.stdout)
            err = {path: [] for path in paths}
            ok = len(objs) == len(paths) and len(err) == len(paths)
            head = "slewvop: warning: "
            for line in p.stderr.splitlines(keepends=True):
                name = line[len(head):].split(": ", 1)[0] if line.startswith(head) else None
                if name in err:
                    err[name].append(line)
                else:
                    ok = False
            if ok:
                return [(0, d, "".join(err[path])) for d, path in zip(objs, paths)]
    out = []
    for path in paths:
        p = subprocess.run([sv, "compare", path] + list(args) + ["--format", "json"], capture_output=True, text=True)
        out.append((p.returncode, json.loads(p.stdout) if p.returncode == 0 else None, p.stderr))
    return out


def rel(run):
    rc, d, stderr = run
    if rc:
        return None, (stderr.split(":")[-1].strip().split() or ["error"])[0]
    warned = sum(1 for line in stderr.splitlines() if "warning:" in line)
    return (d["psi"]["relative"], d["u"]["relative"], warned), "ok"


def main(argv):
    if len(argv) not in (5, 6) or (len(argv) == 6 and argv[5] != "--box"):
        sys.exit(__doc__)
    ranges = BOX if len(argv) == 6 else RANGES
    sv, n, seed, out = argv[1], int(argv[2]), int(argv[3]), argv[4]
    os.makedirs(out, exist_ok=True)
    rng = random.Random(seed)
    print("# " + " ".join(r[0] for r in RANGES) + " paper_psi_rel paper_u_rel improved_psi_rel improved_u_rel warnings status")
    draws, paths = [], []
    for i in range(n):
        v = {k: lo + (hi - lo) * rng.random() for k, lo, hi, _ in ranges}
        path = os.path.join(out, "r%03d.ini" % i)
        with open(path, "w") as f:
            f.write(case_text(v))
        draws.append(v)
        paths.append(path)
    runs = {form: compare_all(sv, paths, ["--to", "orbit", "--form", form]) for form in ("paper", "improved")}
    for i, v in enumerate(draws):
        a, sa = rel(runs["paper"][i])
        b, sb = rel(runs["improved"][i])
        vals = " ".join("%.6g" % v[r[0]] for r in RANGES)
        if a and b:
            print("%s %.6e %.6e %.6e %.6e %d ok" % (vals, a[0], a[1], b[0], b[1], a[2]))
        else:
            print("%s - - - - - %s" % (vals, sa if sa != "ok" else sb))


if __name__ == "__main__":
    main(sys.argv)
