/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowcheb.c -- the slow form as Chebyshev series (see slowcheb.h). */
#include "slowcheb.h"
#include <gsl/gsl_chebyshev.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>

typedef struct {
    const double *c;
    int n;
} poly_arg;

static double poly_at(double s, void *p)
{
    const poly_arg *P = p;
    double v = 0;
    for (int k = P->n - 1; k >= 0; k--)
        v = v * s + P->c[k];
    return v;
}

int sv_cheb_of_poly(const double *c, int n, double *a)
{
    if (n <= 0)
        return 0;
    if (n == 1) { /* gsl_cheb needs order >= 1 */
        a[0] = c[0];
        return 0;
    }
    gsl_cheb_series *cs = gsl_cheb_alloc((size_t)(n - 1));
    if (!cs)
        return -1;
    poly_arg P = {c, n};
    gsl_function F = {poly_at, &P};
    if (gsl_cheb_init(cs, &F, 0.0, 1.0) != GSL_SUCCESS) {
        gsl_cheb_free(cs);
        return -1;
    }
    const double *co = gsl_cheb_coeffs(cs);
    for (int k = 0; k < n; k++)
        a[k] = k == 0 ? 0.5 * co[0] : co[k];
    gsl_cheb_free(cs);
    return 0;
}

/* x with dec decimals; one that rounds to zero is written 0 (no "-0.000") */
static void fixed(sv_buf *b, double x, int dec)
{
    if (fabs(x) < 0.5 * pow(10.0, -dec))
        x = 0.0;
    sv_buf_printf(b, "%.*f", dec, x);
}

static void row(sv_buf *b, const char *name, const double *c, int n, int dec)
{
    double a[SV_SLOW_NC];
    if (sv_cheb_of_poly(c, n, a)) {
        for (int k = 0; k < n; k++)
            a[k] = NAN;
    }
    int last = 0;
    for (int k = 0; k < n; k++)
        if (!(fabs(a[k]) < 0.5 * pow(10.0, -dec)))
            last = k;
    sv_buf_puts(b, name);
    for (int k = 0; k <= last; k++) {
        sv_buf_puts(b, "\t");
        if (isfinite(a[k]))
            fixed(b, a[k], dec);
        else
            sv_buf_puts(b, "unavailable");
    }
    sv_buf_puts(b, "\n");
}

void sv_slow_cheb(sv_buf *b, const sv_solution *s, int dec)
{
    const sv_slowform *F = &s->sf;
    double cp = F->c_psi, cu = F->c_u;
    for (int i = 0; i < SV_SLOW_NF; i++)
        if (F->fw[i] == 0) { /* i = 3: a constant */
            cp += F->f1[i] * sin(F->fg[i]);
            cu += F->f2[i] * sin(F->fg[i]);
        }
    sv_buf_printf(b, "# %s\n", s->c.title);
    sv_buf_printf(b, "# the corrected closed form during the slew, 0 <= theta <= Dtheta = %.10g:\n", F->T);
    sv_buf_puts(b, "#   psi = c_psi + q_p + alpha_p(s) q_v + sum_i A1i sin(omega_i theta + gamma_i)\n"
                   "#   u   = c_u + alpha_v(s) q_p + q_v + sum_i A2i sin(omega_i theta + gamma_i)\n"
                   "#   q_m = W_m(s) [S_m(s) sin phi_m(s) + C_m(s) cos phi_m(s)],  m = p, v,  s = theta/Dtheta\n");
    sv_buf_printf(b, "# f(s) = sum_k a_k T_k(2s - 1): a_0 a_1 ... (gsl_cheb, %d decimals, up to the last\n"
                     "# coefficient that does not round to 0)\n", dec);
    for (int m = 0; m < 2; m++) {
        const char *md = m ? "v" : "p";
        char nm[16];
        snprintf(nm, sizeof nm, "phi_%s", md); row(b, nm, F->phi[m], F->nphi, dec);
        snprintf(nm, sizeof nm, "W_%s", md); row(b, nm, F->w[m], F->nw, dec);
        snprintf(nm, sizeof nm, "S_%s", md); row(b, nm, F->S[m], F->ne, dec);
        snprintf(nm, sizeof nm, "C_%s", md); row(b, nm, F->C[m], F->ne, dec);
    }
    if (F->nfd > 0) {
        /* the consistent form's fast terms (slowform.h): q_m gains F_m */
        sv_buf_puts(b, "# and q_m + F_m(s), F_m = sum_j B_mj(s) sin(j phi_v(s)) + D_mj(s) cos(j phi_v(s)):"
                       " F_p j = 1, 2; F_v j = 0, 2\n");
        for (int m = 0; m < 2; m++)
            for (int h = 0; h < SV_SLOW_NH; h++) {
                char nm[16];
                if (F->fj[m][h] != 0) {
                    snprintf(nm, sizeof nm, "B_%s%d", m ? "v" : "p", F->fj[m][h]);
                    row(b, nm, F->fs[m][h], F->nfd, dec);
                }
                snprintf(nm, sizeof nm, "D_%s%d", m ? "v" : "p", F->fj[m][h]);
                row(b, nm, F->fc[m][h], F->nfd, dec);
            }
    }
    if (F->nsh > 0) {
        row(b, "alpha_p", F->shp[1], F->nsh, dec);
        row(b, "alpha_v", F->shp[0], F->nsh, dec);
    } else {
        row(b, "alpha_p", &F->alpha_p, 1, dec);
        row(b, "alpha_v", &F->alpha_v, 1, dec);
    }
    sv_buf_puts(b, "# constants: c_psi c_u\nconst\t");
    fixed(b, cp, dec);
    sv_buf_puts(b, "\t");
    fixed(b, cu, dec);
    sv_buf_puts(b, "\n# forced terms: i omega_i gamma_i A1i A2i\n");
    for (int i = 0; i < SV_SLOW_NF; i++) {
        if (F->fw[i] == 0)
            continue;
        sv_buf_printf(b, "forced\t%d", i + 3);
        const double v[4] = {F->fw[i], F->fg[i], F->f1[i], F->f2[i]};
        for (int j = 0; j < 4; j++) {
            sv_buf_puts(b, "\t");
            fixed(b, v[j], dec);
        }
        sv_buf_puts(b, "\n");
    }
}
