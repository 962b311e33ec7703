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

/* one expression of the paper's layout (terms.h) with its numbers as
   printed: read back once, evaluated at every theta */
typedef struct {
    int n;
    struct {
        int has_coef, has_group, has_sin;
        double coef, slope, amp, freq, phase;
    } t[SV_MAXTERMS];
} printed_terms;

static void terms_printed(const sv_solution *s, int after, int is_u, int dec, printed_terms *p)
{
    sv_term t[SV_MAXTERMS];
    p->n = sv_terms(s, after, is_u, dec, t);
    for (int i = 0; i < p->n; i++) {
        const sv_term *x = &t[i];
        p->t[i].has_coef = x->has_coef;
        p->t[i].has_group = x->has_group;
        p->t[i].has_sin = x->has_sin;
        p->t[i].coef = x->has_coef ? rnd(x->coef, dec) : 1.0;
        p->t[i].slope = x->has_group ? rnd(x->slope, dec) : 0.0;
        p->t[i].amp = x->has_group ? rnd(x->amp, dec) : 0.0;
        p->t[i].freq = x->has_sin ? rnd(x->freq, dec) : 0.0;
        p->t[i].phase = x->has_sin ? rnd(x->phase, dec) : 0.0;
    }
}

static double printed_value(const printed_terms *p, double th)
{
    double v = 0;
    for (int i = 0; i < p->n; i++) {
        double f = p->t[i].coef;
        if (p->t[i].has_group)
            f *= p->t[i].slope * th + p->t[i].amp;
        if (p->t[i].has_sin)
            f *= sin(p->t[i].freq * th + p->t[i].phase);
        v += f;
    }
    return v;
}

static double terms_eval(const sv_solution *s, int after, int is_u, int dec, double th)
{
    printed_terms p;
    terms_printed(s, after, is_u, dec, &p);
    return printed_value(&p, th);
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
    printed_terms pt[2][2]; /* [after][is_u]: read back once, not at each of the n points */
    for (int a = 0; a < 2; a++)
        for (int u = 0; u < 2; u++)
            terms_printed(s, a, u, dec, &pt[a][u]);
    for (long j = 0; j < n; j++) {
        const double th = end * (double)j / (double)(n - 1);
        double y[4], pu[2];
        sv_closed_form(s, th, y);
        if (th <= s->c.dtheta && s->sf.on) {
            slow_eval(s, dec, th, pu);
        } else {
            const int a = th > s->c.dtheta;
            pu[0] = printed_value(&pt[a][0], th);
            pu[1] = printed_value(&pt[a][1], th);
        }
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

/* a nonzero x that prints as 0 at dec decimals */
static int false_zero(double x, int dec)
{
    return x != 0 && fabs(x) < 0.5 * pow(10.0, -dec);
}

int sv_print_false_zeros(const sv_solution *s, int dec)
{
    int nz = 0;
    for (int after = 0; after < 2; after++)
        for (int is_u = 0; is_u < 2; is_u++) {
            if (!after && s->sf.on) { /* slowprint.c: constants, shape factors, forced terms at dec */
                const sv_slowform *F = &s->sf;
                nz += false_zero(is_u ? sv_const_u_during(s) : sv_const_psi_during(s), dec);
                if (F->nsh == 0)
                    nz += false_zero(is_u ? F->alpha_v : F->alpha_p, dec);
                for (int i = 1; i < SV_SLOW_NF; i++)
                    nz += false_zero(is_u ? F->f2[i] : F->f1[i], dec) + false_zero(F->fw[i], dec) +
                          false_zero(F->fg[i], dec);
                continue;
            }
            /* every term, none dropped (no number is below 10^-400), and
               the terms as printed at dec (a product coef amp of its own) */
            sv_term t[2 * SV_MAXTERMS];
            int n = sv_terms(s, after, is_u, 400, t);
            n += sv_terms(s, after, is_u, dec, t + n);
            for (int i = 0; i < n; i++) {
                const sv_term *x = &t[i];
                if (x->has_coef)
                    nz += false_zero(x->coef, dec);
                if (x->has_group)
                    nz += false_zero(x->slope, dec) + false_zero(x->amp, dec);
                if (x->has_sin)
                    nz += false_zero(x->freq, dec) + false_zero(x->phase, dec);
            }
        }
    return nz;
}

int sv_print_decimals_nonzero(const sv_solution *s, int from)
{
    int dec = from;
    while (dec < SV_PRINT_DEC_NONZERO_MAX && sv_print_false_zeros(s, dec))
        dec++;
    return dec;
}
