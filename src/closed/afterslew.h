/* SPDX-License-Identifier: GPL-3.0-or-later */
/* afterslew.h -- the improved form's building blocks (improved.h items 2
 * and 3): the first-order hand-over state at Delta theta, and (52)
 * restarted from a state there with the invariant torus's rates.  The top of
 * the improved form (improved.c: sv_improve) and the slow form's step 4
 * (slowfreq.c) both call them; they call neither, so the steps of the form
 * stand in one order in improved.c and no file calls back into another.
 *
 * Contract: each function reads s (the closed form of sv_solve) and the
 * exact equations of its model (exact.h); sv_improved_after writes s->a and
 * s->sf's torus fields; returns 0, or -1 with err. */
#ifndef SV_AFTERSLEW_H
#define SV_AFTERSLEW_H

#include "butenin.h"

/* Item 3 alone: (52) of s (re)started from the state st at Dtheta, its
   rates and constants from the invariant torus of the exact after-slew
   equations (improved_torus.h; s->sf.torus_*), the first-order rates of
   (38)-(39) where the torus iteration does not converge. */
int sv_improved_after(sv_solution *s, const double st[4], sv_error *err);
/* One pass of its fixed point: (52) read off the free state fr (the state
   at Dtheta minus the forced part, sv_gyro_forced) with the torus now in
   s->sf. */
int sv_improved_after_pass(const sv_solution *s, const double fr[4], sv_after *A, sv_error *err);

/* The part of the state at Dtheta that the velocity terms of (38)-(39) force
   in (52) with the amplitudes and phases of A (item 3). */
void sv_gyro_forced(const sv_solution *s, const sv_after *A, double x[4]);
/* The forced part the hand-over removes (item 3): with a converged torus
   (s->sf.torus_ok, torus_shape.on) the torus's own terms other than (52)'s
   free ones at the phases of A at Dtheta (its gyroscopic, sum, difference
   and double-frequency terms, and its mode shapes less (52)'s), else
   sv_gyro_forced. */
void sv_handover_forced(const sv_solution *s, const sv_after *A, double x[4]);
/* The same forced part at any theta (after the slew), with s->a. */
void sv_torus_forced_at(const sv_solution *s, double th, double x[4]);
/* That forced part as (52)'s terms A->nt, tw, ta, tg (butenin.h): the
   consistent improved form's (52) is the torus at every theta. */
void sv_after_torus_terms(const sv_solution *s, sv_after *A);

/* The state at Dtheta of the first-order variation of parameters in
   Cartesian elements, driven by: the paper's f, g (32)-(33); the residual of
   the exact (12)-(13) with alpha linearised (29); or with alpha of (16) (the
   improved form's).  The error budget compares the three. */
typedef enum { SV_RESIDUAL_PAPER_FG = 0, SV_RESIDUAL_ALPHA29 = 1, SV_RESIDUAL_FULL = 2 } sv_residual_kind;
int sv_first_order_state(const sv_solution *s, sv_residual_kind kind, double st[4], sv_error *err);

/* The exact residual f_ex, g_ex at theta (0 <= theta <= Dtheta) on the
   linear solution (40) of s->d. */
void sv_residual_during(const sv_solution *s, double theta, double *f, double *g);

#endif
