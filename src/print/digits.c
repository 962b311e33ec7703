/* SPDX-License-Identifier: GPL-3.0-or-later */
/* digits.c -- the printed closed form at its printed digits (see digits.h). */
#include "digits.h"
#include "closed/terms.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>

/* x as "%.*f" prints it, read back */
static double rnd(double x, int dec)
{
    char t[64];
    if (fabs(x) < 0.5 * pow(10.0, -dec))
        return 0.0;
    snprintf(t, sizeof t, "%.*f", dec, x);
    return strtod(t, NULL);
}

/* x as "%.10g" (the slow form's polynomials and Delta theta) */
static double rnd10(double x)
{
    char t[64];
    snprintf(t, sizeof t, "%.10g", x);
    return strtod(t, NULL);
}

/* one expression of the paper's layout (terms.h) */
static double terms_eval(const sv_solution *s, int after, int is_u, int dec, double th)
{
    sv_term t[SV_MAXTERMS];
    const int n = sv_terms(s, after, is_u, dec, t);
    double v = 0;
    for (int i = 0; i < n; i++) {
        const sv_term *x = &t[i];
        double f = x->has_coef ? rnd(x->coef, dec) : 1.0;
        if (x->has_group)
            f *= rnd(x->slope, dec) * th + rnd(x->amp, dec);
        if (x->has_sin)
            f *= sin(rnd(x->freq, dec) * th + rnd(x->phase, dec));
        v += f;
    }
    return v;
}

/* the slow form as slowprint.c prints it: its polynomials to 10 digits, the
   constants, shape factors and forced terms to dec decimals */
static void slow_eval(const sv_solution *s, int dec, double th, double pu[2])
{
    sv_slowform F = s->sf;
    F.T = rnd10(F.T);
    for (int m = 0; m < 2; m++)
        for (int k = 0; k < SV_SLOW_NC; k++) {
            F.phi[m][k] = rnd10(F.phi[m][k]);
            F.w[m][k] = rnd10(F.w[m][k]);
            F.S[m][k] = rnd10(F.S[m][k]);
            F.C[m][k] = rnd10(F.C[m][k]);
            F.shp[m][k] = rnd10(F.shp[m][k]);
            for (int h = 0; h < SV_SLOW_NH; h++) {
                F.fs[m][h][k] = rnd10(F.fs[m][h][k]);
                F.fc[m][h][k] = rnd10(F.fc[m][h][k]);
            }
        }
    double q[2][3], av[3], ap[3];
    sv_slowform_mode(&F, 0, th, q[0]);
    sv_slowform_mode(&F, 1, th, q[1]);
    if (F.nsh > 0) {
        sv_slowform_shapes(&F, th, av, ap);
    } else {
        av[0] = rnd(F.alpha_v, dec);
        ap[0] = rnd(F.alpha_p, dec);
    }
    pu[0] = rnd(sv_const_psi_during(s), dec) + q[0][0] + ap[0] * q[1][0];
    pu[1] = rnd(sv_const_u_during(s), dec) + av[0] * q[0][0] + q[1][0];
    for (int i = 1; i < SV_SLOW_NF; i++) { /* i = 4..9 */
        const double sn = sin(rnd(F.fw[i], dec) * th + rnd(F.fg[i], dec));
        pu[0] += rnd(F.f1[i], dec) * sn;
        pu[1] += rnd(F.f2[i], dec) * sn;
    }
}

void sv_printed_eval(const sv_solution *s, int dec, double th, double pu[2])
{
    if (th <= s->c.dtheta && s->sf.on) {
        slow_eval(s, dec, th, pu);
        return;
    }
    const int after = th > s->c.dtheta;
    pu[0] = terms_eval(s, after, 0, dec, th);
    pu[1] = terms_eval(s, after, 1, dec, th);
}

void sv_printed_error(const sv_solution *s, int dec, double end, long n, double rel[2])
{
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL}, err[2] = {0, 0};
    for (long j = 0; j < n; j++) {
        const double th = end * (double)j / (double)(n - 1);
        double y[4], pu[2];
        sv_closed_form(s, th, y);
        sv_printed_eval(s, dec, th, pu);
        for (int k = 0; k < 2; k++) {
            const double v = y[2 * k];
            lo[k] = fmin(lo[k], v);
            hi[k] = fmax(hi[k], v);
            err[k] = fmax(err[k], fabs(pu[k] - v));
        }
    }
    for (int k = 0; k < 2; k++) {
        const double amp = (hi[k] - lo[k]) / 2;
        rel[k] = amp > 0 ? err[k] / amp : (err[k] > 0 ? HUGE_VAL : 0.0);
    }
}

void sv_print_span(const sv_solution *s, double *end, long *n)
{
    *end = fmax(2 * M_PI, s->c.dtheta + M_PI / 6);
    /* the fastest printed frequency: the modes and forcing of both phases, the slow form's ends */
    double w = fmax(fabs(s->a.lin.omega_v + s->a.dgamma_v), fabs(s->d.lin.omega_v + s->d.dgamma_v));
    for (int i = 0; i < SV_NFORCE; i++)
        w = fmax(w, fabs(s->d.f[i].omega));
    if (s->sf.on)
        w = fmax(w, fmax(s->sf.omega0[1], s->sf.omega1[1]));
    double need = 20 * w * *end / (2 * M_PI) + 1;
    *n = need < 2001 ? 2001 : need > 200000 ? 200000 : (long)need;
}

int sv_print_decimals(const sv_solution *s)
{
    double end, rel[2];
    long n;
    sv_print_span(s, &end, &n);
    for (int dec = SV_PRINT_DEC_MIN; dec < SV_PRINT_DEC_MAX; dec++) {
        sv_printed_error(s, dec, end, n, rel);
        if (rel[0] <= SV_PRINT_LIMIT && rel[1] <= SV_PRINT_LIMIT)
            return dec;
    }
    return SV_PRINT_DEC_MAX;
}
