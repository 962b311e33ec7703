/* SPDX-License-Identifier: GPL-3.0-or-later */
/* budget.c -- the error budget (see budget.h). */
#include "budget.h"
#include "base/json.h"
#include "compare.h"
#include "handover.h"
#include "closed/improved.h"
#include "model/model.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>

static const char *const NAMES[SV_BUD_N] = {"paper", "linear", "fg", "alpha29", "full"};
static const char *const AFTER[5] = {"closed", "exact", "improved", "improved_exact", "linear"};

/* max after-slew errors of s (and of its (40) when lin) against the numerics */
static int after_errors(const sv_solution *s, const sv_integ_opts *o, double end, double *p, double *u,
                        double *lp, double *lu, sv_budget_result *r, sv_error *err)
{
    sv_comparison cmp;
    /* compare's rule: 20 points per period of the fastest component, at
       least 2001 (a fixed 2001 missed the peak of a stiff beam's u), at most
       SV_COMPARE_MAX_POINTS (counted in r->capped) */
    int capped = 0;
    long n = sv_compare_points_capped(s, end, 2001, &capped);
    if (capped) {
        r->capped++;
        r->points_needed = fmax(r->points_needed, (double)sv_compare_points(s, end, 2001));
    }
    if (sv_compare(s, o, end, (size_t)n, 0, &cmp, err))
        return -1;
    *p = cmp.psi.max_after;
    *u = cmp.u.max_after;
    if (lp) {
        *lp = cmp.lin_psi.max_after;
        *lu = cmp.lin_u.max_after;
    }
    return 0;
}

int sv_budget(const sv_case *c, const sv_integ_opts *o, sv_eom_kind cf, double end, sv_budget_result *r, sv_error *err)
{
    r->capped = 0;
    r->points_needed = 0;
    r->improved_fallback[0] = '\0';
    sv_solution *s = malloc(4 * sizeof *s);
    if (!s)
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    sv_solution *sx = s + 1, *si = s + 2, *six = s + 3;
    sv_solve_opts po = {.form = SV_FORM_PAPER, .model = cf}, io = {.form = SV_FORM_IMPROVED, .model = cf};
    double num[4], e[4];
    int rc = -1;
    if (sv_solve(c, &po, s, err) || sv_solve_form(c, &io, si, err) || sv_handover_error(s, o, num, e, err))
        goto out;
    if (si->sf.off[0]) /* issue 26.5: the improved rows are then the paper form's */
        snprintf(r->improved_fallback, sizeof r->improved_fallback, "%s", si->sf.off);
    for (int k = 0; k < 4; k++) {
        r->handover[SV_BUD_PAPER][k] = s->a.start[k] - num[k];
        r->handover[SV_BUD_LINEAR][k] = s->a_lin.start[k] - num[k];
    }
    for (int v = 0; v < 3; v++) {
        double st[4];
        if (sv_first_order_state(s, (sv_residual_kind)v, st, err))
            goto out;
        for (int k = 0; k < 4; k++)
            r->handover[SV_BUD_FG + v][k] = st[k] - num[k];
    }
    const sv_during *d = &s->d;
    r->dgp_dt = d->dgamma_p * c->dtheta;
    r->dgv_dt = d->dgamma_v * c->dtheta;
    r->dAp_rel = d->A_p0 > 0 ? d->dA_p * c->dtheta / d->A_p0 : 0.0;
    r->dAv_rel = d->A_v0 > 0 ? d->dA_v * c->dtheta / d->A_v0 : 0.0;
    r->pitch_share = c->dtheta * d->lin.omega_p / (2 * M_PI);
    r->vib_periods = c->dtheta * d->lin.omega_v / (2 * M_PI);
    double x[4];
    sv_gyro_forced(si, &si->a, x);
    r->gyro_dpsi = x[1];
    r->gyro_du = x[3];
    *sx = *s;
    *six = *si;
    if (sv_handover_exact(sx, num, err) || sv_handover_exact(six, num, err))
        goto out;
    if (after_errors(s, o, end, &r->after_psi[0], &r->after_u[0], &r->after_psi[4], &r->after_u[4], r, err) ||
        after_errors(sx, o, end, &r->after_psi[1], &r->after_u[1], NULL, NULL, r, err) ||
        after_errors(si, o, end, &r->after_psi[2], &r->after_u[2], NULL, NULL, r, err) ||
        after_errors(six, o, end, &r->after_psi[3], &r->after_u[3], NULL, NULL, r, err))
        goto out;
    rc = 0;
out:
    free(s);
    return rc;
}

/* units out of the hand-over state (psi, dpsi, u, du) and of the after-slew
   (psi, u) errors (budget.h) */
static const sv_out_unit HU[4] = {SV_OUT_DEG, SV_OUT_DEG_S, SV_OUT_M, SV_OUT_M_S};
static const char *const HPK[4] = {"psi", "dpsi", "tip", "dtip"};

static void physical_json(sv_buf *b, const sv_out_scale *k, const sv_budget_result *r)
{
    char key[32];
    sv_buf_puts(b, ", \"physical\": {\"handover\": {");
    for (int v = 0; v < SV_BUD_N; v++) {
        sv_buf_puts(b, v ? ", " : "");
        sv_json_key(b, NAMES[v]);
        for (int q = 0; q < 4; q++) {
            sv_buf_puts(b, q ? ", " : "{");
            snprintf(key, sizeof key, "%s%s", HPK[q], sv_out_suffix(HU[q]));
            sv_json_ke(b, key, sv_out(k, HU[q], r->handover[v][q]));
        }
        sv_buf_puts(b, "}");
    }
    sv_buf_puts(b, "}, \"after\": {");
    for (int v = 0; v < 5; v++) {
        sv_buf_puts(b, v ? ", " : "");
        sv_json_key(b, AFTER[v]);
        snprintf(key, sizeof key, "psi%s", sv_out_suffix(SV_OUT_DEG));
        sv_buf_puts(b, "{");
        sv_json_ke(b, key, sv_out(k, SV_OUT_DEG, r->after_psi[v]));
        sv_buf_puts(b, ", ");
        snprintf(key, sizeof key, "tip%s", sv_out_suffix(SV_OUT_M));
        sv_json_ke(b, key, sv_out(k, SV_OUT_M, r->after_u[v]));
        sv_buf_puts(b, "}");
    }
    sv_buf_puts(b, "}}");
}

static void physical_text(sv_buf *b, const sv_out_scale *k, const sv_budget_result *r)
{
    sv_buf_printf(b, "in physical units (tip deflection l u, l = %.6g m):\n", k->l);
    sv_buf_printf(b, "hand-over at Delta theta (closed form - numerics)\n%-9s %11s %11s %11s %11s\n", "", "psi deg",
                  "dpsi deg/s", "tip m", "dtip m/s");
    for (int v = 0; v < SV_BUD_N; v++) {
        sv_buf_printf(b, "%-9s", NAMES[v]);
        for (int q = 0; q < 4; q++)
            sv_buf_printf(b, " %11.3e", sv_out(k, HU[q], r->handover[v][q]));
        sv_buf_puts(b, "\n");
    }
    sv_buf_printf(b, "after the slew, max error\n%-15s %11s %11s\n", "", "psi deg", "tip m");
    for (int v = 0; v < 5; v++)
        sv_buf_printf(b, "%-15s %11.3e %11.3e\n", AFTER[v], sv_out(k, SV_OUT_DEG, r->after_psi[v]),
                      sv_out(k, SV_OUT_M, r->after_u[v]));
}

void sv_budget_print(sv_buf *b, const char *casefile, int json, sv_eom_kind model, sv_eom_kind cf,
                     const sv_budget_result *r, const sv_out_scale *k)
{
    const int named = model != SV_EOM_PAPER || cf != SV_EOM_PAPER; /* the default output as it was */
    if (json) {
        sv_buf_puts(b, "{");
        sv_json_kstr(b, "case", casefile);
        if (named) {
            sv_buf_puts(b, ", ");
            sv_json_kstr(b, "model", sv_eom_kind_name(model));
            sv_buf_puts(b, ", ");
            sv_json_kstr(b, "closed_model", sv_eom_kind_name(cf));
        }
        sv_buf_puts(b, ", \"handover\": {");
        static const char *const HK[4] = {"psi", "dpsi", "u", "du"};
        for (int v = 0; v < SV_BUD_N; v++) {
            sv_buf_puts(b, v ? ", " : "");
            sv_json_key(b, NAMES[v]);
            for (int k = 0; k < 4; k++) {
                sv_buf_puts(b, k ? ", " : "{");
                sv_json_ke(b, HK[k], r->handover[v][k]);
            }
            sv_buf_puts(b, "}");
        }
        sv_buf_puts(b, "}, \"rates\": {");
        sv_json_ke(b, "dgamma_p_dtheta", r->dgp_dt);
        sv_buf_puts(b, ", ");
        sv_json_ke(b, "dgamma_v_dtheta", r->dgv_dt);
        sv_buf_puts(b, ", ");
        sv_json_ke(b, "dA_p_rel", r->dAp_rel);
        sv_buf_puts(b, ", ");
        sv_json_ke(b, "dA_v_rel", r->dAv_rel);
        sv_buf_puts(b, "}, ");
        sv_json_ke(b, "pitch_share", r->pitch_share);
        sv_buf_puts(b, ", ");
        sv_json_ke(b, "vib_periods", r->vib_periods);
        sv_buf_puts(b, ", \"after\": {");
        for (int v = 0; v < 5; v++) {
            sv_buf_puts(b, v ? ", " : "");
            sv_json_key(b, AFTER[v]);
            sv_buf_puts(b, "{");
            sv_json_ke(b, "psi", r->after_psi[v]);
            sv_buf_puts(b, ", ");
            sv_json_ke(b, "u", r->after_u[v]);
            sv_buf_puts(b, "}");
        }
        sv_buf_puts(b, "}, \"gyro\": {");
        sv_json_ke(b, "dpsi", r->gyro_dpsi);
        sv_buf_puts(b, ", ");
        sv_json_ke(b, "du", r->gyro_du);
        sv_buf_puts(b, "}");
        if (r->improved_fallback[0]) { /* only then: the usual object stays as it was */
            sv_buf_puts(b, ", ");
            sv_json_kstr(b, "improved_fallback", r->improved_fallback);
        }
        if (k)
            physical_json(b, k, r);
        sv_buf_puts(b, "}\n");
        return;
    }
    if (named)
        sv_buf_printf(b, "%s: error budget of the closed form (closed form of model %s, numerics of model %s)\n",
                      casefile, sv_eom_kind_name(cf), sv_eom_kind_name(model));
    else
        sv_buf_printf(b, "%s: error budget of the closed form\n", casefile);
    sv_buf_printf(b, "hand-over at Delta theta (closed form - numerics)\n%-9s %11s %11s %11s %11s\n", "", "psi", "dpsi",
                  "u", "du");
    for (int v = 0; v < SV_BUD_N; v++)
        sv_buf_printf(b, "%-9s %11.3e %11.3e %11.3e %11.3e\n", NAMES[v], r->handover[v][0], r->handover[v][1],
                      r->handover[v][2], r->handover[v][3]);
    sv_buf_printf(b, "slew: %.4f of a pitch period, %.3f vibration periods; (50) over the slew: "
                     "gamma'_p Dtheta %.4g, gamma'_v Dtheta %.4g, A'_p Dtheta/A_p %.4g, A'_v Dtheta/A_v %.4g\n",
                  r->pitch_share, r->vib_periods, r->dgp_dt, r->dgv_dt, r->dAp_rel, r->dAv_rel);
    sv_buf_printf(b, "after the slew, max error\n%-15s %11s %11s\n", "", "psi", "u");
    for (int v = 0; v < 5; v++)
        sv_buf_printf(b, "%-15s %11.3e %11.3e\n", AFTER[v], r->after_psi[v], r->after_u[v]);
    sv_buf_printf(b, "velocity forced by the gyroscopic terms of (38)-(39) at Delta theta: dpsi %.3e, du %.3e\n",
                  r->gyro_dpsi, r->gyro_du);
    if (r->improved_fallback[0])
        sv_buf_printf(b, "improved: fell back to the paper form (%s): its rows are the paper form's\n",
                      r->improved_fallback);
    if (k)
        physical_text(b, k, r);
}
