/* SPDX-License-Identifier: GPL-3.0-or-later */
/* budget.h -- the error budget of the closed form (issue 12 section 2).
 *
 * For one case: where the error of (52) after the slew comes from.
 *  - the hand-over: the state error at theta = Dtheta (closed form minus
 *    numerics: psi, psi', u, u') of (51) as the paper states it, of the
 *    linear (40), and of the first-order variation of parameters in
 *    Cartesian elements driven by (a) the paper's f, g (32)-(33), (b) the
 *    residual of the exact (12)-(13) with alpha linearised (29), (c) with
 *    alpha of (16) (improved.h);
 *  - the averaging: the phase and amplitude changes the rates (50) make over
 *    the slew (gamma' Dtheta, A' Dtheta / A), the slew's share of a pitch
 *    period and its number of vibration periods;
 *  - the after-slew error over [Dtheta, end] (max |psi|, |u| error) of (52)
 *    started from (51), from the numerical state, of the improved form
 *    from its own and from the numerical state, and of (40); sampled as
 *    compare samples (sv_compare_points: at least SV_POINTS_PER_PERIOD
 *    points per period of the fastest component, at least 2001, at most
 *    SV_COMPARE_MAX_POINTS: capped counts the comparisons cut to it, and
 *    points_needed the most any of them needed, for the CLI's warning);
 *  - the velocity the terms c1 u', c1 (psi' u)', -c2 psi' of (38)-(39) force
 *    at the hand-over (improved.h item 3).
 * sv_budget returns 0 or -1 with err. */
#ifndef SV_BUDGET_H
#define SV_BUDGET_H

#include "closed/butenin.h"
#include "numerics/integrator.h"
#include "base/output.h"
#include "model/units.h"

enum { SV_BUD_PAPER, SV_BUD_LINEAR, SV_BUD_FG, SV_BUD_ALPHA29, SV_BUD_FULL, SV_BUD_N };

typedef struct {
    double handover[SV_BUD_N][4];
    double dgp_dt, dgv_dt, dAp_rel, dAv_rel;    /* paper's (50) over the slew */
    double pitch_share, vib_periods;             /* Dtheta omega_p / 2pi, Dtheta omega_v / 2pi */
    double after_psi[5], after_u[5];             /* paper closed, paper exact, improved, improved exact, (40) */
    double gyro_dpsi, gyro_du;                   /* forced velocity at Dtheta, improved */
    int capped;                                  /* after-slew comparisons cut to SV_COMPARE_MAX_POINTS */
    double points_needed;                        /* the most points one of them needed */
    char improved_fallback[240];                 /* "" or why --form improved fell back to the paper form (its
                                                    rows are then the paper's; printed, JSON key only then) */
} sv_budget_result;

/* o->model the numerics' equations, cf the closed forms' model (paper,
   derived or consistent; model.h) */
int sv_budget(const sv_case *c, const sv_integ_opts *o, sv_eom_kind cf, double end, sv_budget_result *r, sv_error *err);

/* text or JSON (keys as the struct, handover as {paper, linear, fg, alpha29, full}); a
   model other than paper named in the first line (text) or "model",
   "closed_model" (JSON), as compare does.  k (units out, issue 28 item 2:
   a [physical] case without --units nondim; else NULL, the output as it
   was): the hand-over rows in deg, deg/s, m, m/s (tip deflection l u) and
   the after-slew max errors in deg and m, by the one table of units.h --
   text: a block "in physical units" after the rest; JSON: the object's last
   key "physical" {handover {paper {psi_deg, dpsi_deg_s, tip_m, dtip_m_s},
   ...}, after {closed {psi_deg, tip_m}, ...}} */
void sv_budget_print(sv_buf *b, const char *casefile, int json, sv_eom_kind model, sv_eom_kind cf,
                     const sv_budget_result *r, const sv_out_scale *k);

#endif
