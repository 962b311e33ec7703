/* SPDX-License-Identifier: GPL-3.0-or-later */
/* validity.h -- when the closed form that is printed may be wrong.
 *
 * The rule is measured (issue 9): on random spacecraft (randcase.h) the
 * closed form (51)/(52) is compared with the numerical solution of (12)-(15)
 * from 0 to Delta theta + pi/6; it is bad when its largest error in psi or
 * in u exceeds SV_BAD_FRACTION of that coordinate's response (half the
 * peak-to-peak of the numerical solution).  `sweep --random N` reports the
 * share of bad closed forms that get at least one warning (the catch rate,
 * target >= 99 %) and the share of good ones that do (false flags).
 *
 * Contract: sv_validity_check fills up to max warnings, each a short code
 * and one line of text (no trailing newline) naming the quantity and its
 * value; returns their number.  sv_validity_warnings_on gives the texts only.
 * The rules (README "Validity warnings"), each with its code:
 *  - residual-psi, residual-u: the a-posteriori estimate of sv_validity_estimate_on
 *    on the equations of the closed form's own model (issue 16 item 3)
 *    over the slew and 1/12 orbit after it (and over the span the command
 *    reports where longer: sv_validity_check_span) above SV_RESIDUAL_FRACTION
 *    of the closed form's own response;
 *  - resonance: a forcing frequency |omega_i| (negative ones too: a slew
 *    with negative Delta alpha is as resonant as its mirror) within
 *    SV_NEAR_RESONANCE of omega_p or omega_v;
 *  - large-pitch, large-vibration: |psi~| or |u| of (51) during the slew
 *    above SV_SMALL_MAX; large-pitch-after, large-vibration-after: the
 *    amplitudes of (52) after it above SV_SMALL_MAX; for the paper's form
 *    only, not where the slow form (slowform.h, s->sf.on: --form improved on
 *    the derived equations) is the closed form (issue 18.5: see below).  (The former
 *    large-term rule, a single printed term above SV_SMALL_MAX, caught no
 *    bad closed form the residual missed on 2 x 400 random spacecraft per
 *    model and made most of the false flags: removed, issue 16.)
 * The limits are measured (sweep --random): the residual estimate catches
 * the bad closed forms; the paper's implicit "small" of 0.2 would flag most
 * good ones (good closed forms reach |psi~| = 1.5), a resonance window of
 * 5 % and the old long-slew rule (Delta theta/2pi > 0.1) flagged good ones
 * and caught none that the residual misses, so the window is 1 % and the
 * slew length is left to the residual.
 * SV_SMALL_MAX re-measured (issue 17.12), sweep --random 500, seeds 1-4:
 *   limit 1: catch 286/286, 274/274, 318/318, 292/292; false flags 22/108,
 *            30/97, 24/82, 20/103;
 *   limit 2: catch 285/286 (seed 1, spacecraft 302 missed: bad, psi error
 *            0.278 of the response, warned only by A_p* = 1.458), 274/274,
 *            318/318, 292/292; false flags 15, 15, 17, 9.
 * So the limit stays 1 (anything above 1.458 loses a bad closed form);
 * tests/cli_warnings.sh pins it with that spacecraft (tests/data/small_limit.ini).
 *
 * The slow form (issue 18.5).  The residual estimate is the form's own: the
 * derived equations on the slow form y_c during the slew (its y_c'' is the
 * form's, slowform.h), (52) after it (since 947cb42 from the invariant torus,
 * improved_torus.h).  During the slew the error is carried in the slow
 * form's own modes, the slowly varying Green's function the form is built
 * with (slowfreq.h step 3): q_m(t) = W_m(t) int r_m(s) sin(phi_m(t) -
 * phi_m(s)) / (W_m(s) phi_m'(s)) ds (the constant modes of (51) for the
 * paper's form); over the slew against compare's error there (seed 1, the
 * slow rows) log10(est/true) has median 0.00 either way, 95th percentile
 * 0.68 (0.75 with constant modes).  The size rules are not applied to it.
 * Measured with sweep --random 400 --model derived --form improved (the
 * slow form on most of the 392-398 compared; where it is not built the
 * paper's form is kept and warned slow-form, 983a85c), after the error is
 * carried in the form's own mode shapes alpha_p(s), alpha_v(s)
 * (sv_slowform_to_modes / sv_slowform_from_modes), at 129bfb5; in
 * parentheses 2ecc3ed, the constant slew-mean shapes, before 983a85c:
 *   seed 1: catch 220/220 (219/220), false flags 10/175 (10/175)
 *   seed 2:       219/220 (219/220),             12/176 (12/176)
 *   seed 3:       222/222 (222/224),             20/176 (20/174)
 *   seed 4:       201/202 (203/204),             20/190 (22/188)
 *   seed 5:       226/226 (227/227),              8/168  (8/167)
 *   seed 6:       224/224 (224/224),             15/170 (16/170).
 * (The shapes alone, before 983a85c: 220/220, 219/220, 222/224, 203/204,
 * 227/227, 224/224; 8, 12, 19, 19, 7, 12.)  Seed 1's spacecraft 55 (psi
 * 0.478 off, unwarned with the constant shapes) is tests/data/slow_modes.ini.
 * The misses left: seed 2 row 399 (psi 0.272 off) and seed 4 row 343 (0.249,
 * a slew of 0.0199 rad: its error is the after-slew
 * part).  Earlier (f978237, 947cb42) the size rules were measured on the slow
 * form: they caught one bad slow form the residual missed and made 11-21 of
 * 24-35 false flags a seed, so they are not applied to it; a limit of 0.16
 * for the slow form (947cb42) caught 2 more on seed 2 at 2-6 more false
 * flags a seed and nothing more on seeds 5, 6: not taken.
 *
 * The span and the after-slew pitch rule (issue 26.8).  A command that
 * reports a longer span than Delta theta + pi/6 (compare --to orbit, sweep
 * --to) has the residual estimate made over that span too, each span judged
 * on its own (the reported one named in the text); the slow form, (52)
 * about psi0* after the slew, takes the large-pitch-after rule (during the
 * slew it is expanded about its own moving equilibrium, so (51)'s |psi~|
 * does not apply; large-vibration-after flagged 9 good and 5 bad, none
 * alone: not taken).  The notice "torus" (issue 26.6) is not counted as a
 * flag: over one orbit 97 bad and 79 good slow forms of seed 1 had it.
 * Measured over one orbit, sweep --random 400 --model derived --form
 * improved --to orbit, seeds 1 and 2 (scripts/warning_rates.py, 95 %
 * Clopper-Pearson), at 9a77fe9: catch 223/225 and 224/225, pooled 447/450
 * = 99.33 % [98.06, 99.86]; false flags 12/170 and 17/171, pooled 29/341 =
 * 8.50 % [5.77, 11.99].  With the torus's amplitudes read at its own
 * frequencies (f8eaf53): pooled catch 445/446 = 99.78 % [98.76, 99.99],
 * false flags 29/345 = 8.41 % [5.70, 11.85].  (Before: the estimate over Delta theta + pi/6 alone and
 * no size rule, judged over the orbit: seed 1, 221/225 caught, 10/170
 * false flags; the orbit span alone: 219/225.)  Missed: seed 1 rows 58
 * (psi 0.77 off, torus only) and 156 (0.76), seed 2 row 52 (0.23). */
#ifndef SV_VALIDITY_H
#define SV_VALIDITY_H

#include "closed/butenin.h"
#include "compare.h"
#include "model/units.h"

#define SV_NEAR_RESONANCE 0.01
/* The relative distance of a forcing frequency |omega_i| (w >= 0) from the
   nearer of omega_p, omega_v: min |w/omega - 1|.  The resonance rule is
   "below SV_NEAR_RESONANCE"; trace's check uses the same (one place). */
double sv_resonance_distance(double w, double omega_p, double omega_v);
#define SV_SMALL_MAX 1.0
#define SV_BAD_FRACTION 0.2
#define SV_MAXWARN 16
#define SV_RESIDUAL_FRACTION 0.18
#define SV_RESIDUAL_MAXPOINTS 200000

typedef struct {
    const char *code; /* e.g. "resonance", "large-pitch" */
    char text[256];
} sv_warning;

/* The closed form against the equations of its own model (s->opts.model:
   paper or derived); the _on forms against the equations of model eqs (a
   row of model.h, e.g. full for the derived closed form of --model full:
   its residual then carries the terms of T and V above first order in u
   that the closed form leaves out).  The residual rules evaluate the
   table's equations of that row on the closed form; the other rules read
   the closed form alone. */
int sv_validity_check(const sv_solution *s, sv_warning out[], int max);
int sv_validity_check_on(const sv_solution *s, sv_eom_kind eqs, sv_warning out[], int max);
/* The same with the residual estimate over [0, end], the span the command
   reports (compare --to, sweep --to; issue 26.8) where that is longer than
   the default span Delta theta + pi/6 of the two above (end <= it: the
   default).  The warning text names the span when it is not the default. */
int sv_validity_check_span(const sv_solution *s, sv_eom_kind eqs, double end, sv_warning out[], int max);
int sv_validity_warnings_span(const sv_solution *s, sv_eom_kind eqs, double end, char out[][256], int max);
/* The same with a [physical] case's units out (issue 28 item 2; k NULL:
   as _span): a frequency the text quotes is also given in Hz. */
int sv_validity_check_units(const sv_solution *s, sv_eom_kind eqs, double end, const sv_out_scale *k, sv_warning out[],
                            int max);
int sv_validity_warnings_units(const sv_solution *s, sv_eom_kind eqs, double end, const sv_out_scale *k,
                               char out[][256], int max);
/* The a-posteriori estimate behind the residual warnings: the largest error
   in psi (est[0]) and u (est[1]) over [0, end], and the closed form's own
   response there (amp: half its peak-to-peak), on the equations eqs. */
void sv_validity_estimate_on(const sv_solution *s, sv_eom_kind eqs, double end, double est[2], double amp[2]);
int sv_validity_warnings_on(const sv_solution *s, sv_eom_kind eqs, char out[][256], int max);

/* The measured rule's verdict: error above SV_BAD_FRACTION of the response
   in psi or in u; _by: above the fraction f instead. */
int sv_closed_form_bad(const sv_comparison *cmp);
int sv_closed_form_bad_by(const sv_comparison *cmp, double f);

#endif
