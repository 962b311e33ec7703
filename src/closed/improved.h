/* SPDX-License-Identifier: GPL-3.0-or-later */
/* improved.h -- an improved closed form in the paper's printed layout.
 *
 * The error budget (handover.h, report/claims.tex) finds that (51) hands a
 * wrong state to (52) because f, g of (32)-(33) omit what the averaged
 * linear model (22), (27) leaves out during the slew: the time-varying parts
 * of the coefficients (alpha sweeps Dalpha while C13.. are slew means) and
 * the forcing of the true slew (16) against its linearisation (29).
 * sv_improve:
 *   1. during the slew: the slowly varying frequency form (slowfreq.h,
 *      slowform.h; s->sf.on) in place of (51), where it is built and its
 *      Green's function iteration converged (sv_slowform_trusted); else the
 *      paper's whole form, (51) and (52) as sv_solve gave them (items 2-3
 *      are not applied), with the reason in s->sf.off (validity.h's one
 *      warning slow-form; JSON "slew_form": "paper");
 *   2. the hand-over state (sv_first_order_state, the error budget's route;
 *      the slow form's own end state comes from its Green's function) is the
 *      first-order variation of parameters driven
 *      by the *whole* residual of the exact (12)-(13) on the linear solution
 *      (40), f_ex = -(M y'' + R)(theta, y_40) with alpha of (16), instead of
 *      the truncated f, g (32)-(33) (these omit the time-varying parts of the
 *      coefficients and of the slew forcing), integrated in Cartesian
 *      elements (q = a sin + b cos: linear in the residual however small the
 *      initial amplitude) rather than in amplitude/phase;
 *   3. (52) reads its free amplitudes off that state after removing the part
 *      that the velocity terms of (38)-(39) force at the other mode's
 *      frequency (c1 u', c1 (psi' u)' in f*, -c2 psi' in g*): its displacement
 *      is small, its velocity is not, and (52) would otherwise take it for
 *      free pitch motion.  The rates and constants of (52) are the invariant
 *      torus's of the exact after-slew equations (improved_torus.h:
 *      gamma'_m = Omega_m - omega_m, the constant its mean state) where that
 *      converges, else the first-order rates of (38)-(39) (also where the
 *      torus cannot be set up: sv_torus_frequencies -1).
 * The after-slew start state is stored in s->a.start, so (52) evaluated at
 * Dtheta differs from it by that forced velocity; the slow form's
 * continuity step (slowfreq.h step 5) makes it end where (52) starts.
 * It is still a closed form: the coefficients come from quadratures of known
 * functions (as (49) does), never from integrating the equations of motion.
 * Order (report/consistent_order.txt, make consistent-order): the slow
 * frequency is exact in alpha (adiabatic to first order in alpha'/omega);
 * the residual correction is one order per Picard pass; the torus is
 * Lindstedt to its fixed point.  For the consistent model (butenin.h row
 * 'fast') the components fast against the slew -- the foreshortening's
 * terms quadratic in the vibration, the pitch at omega_v and 2 omega_v, the
 * vibration at 0 and 2 omega_v -- are carried as fast terms of the slow
 * form (slowfreq.c fit_nodes) and (52) carries the torus's forced terms
 * (afterslew.h sv_after_torus_terms), so that (52) is the torus at every
 * theta and the slow form ends where it starts.
 * Applied after sv_solve (never inside it: the closed form does not depend on
 * the exact equations) by sv_solve_form.  sv_improve returns -1 with err only
 * for out of memory; every other failure of the slow form is the fallback of
 * item 1 (returns 0). */
#ifndef SV_IMPROVED_H
#define SV_IMPROVED_H

#include "butenin.h"
#include "afterslew.h"

int sv_improve(sv_solution *s, sv_error *err);

/* 1 when the slowly varying form's Green's function iteration converged
   (slowfreq.h; every pass kept, the last below SV_SLOW_TRUST of the one before). */
#define SV_SLOW_TRUST 0.1
int sv_slowform_trusted(const sv_slowform *F);

/* sv_solve, then sv_improve when o->form is SV_FORM_IMPROVED (and the
   finiteness check again): the closed form of --form. */
int sv_solve_form(const sv_case *c, const sv_solve_opts *o, sv_solution *s, sv_error *err);

#endif
