/* modes.c -- cantilever modes from the characteristic equation (see modes.h). */
#include "modes.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include <string.h>

static double charf(double x, void *p)
{
    (void)p;
    return cos(x) * cosh(x) + 1.0;
}

/* cosh(x) - s sinh(x) = ((1-s) e^x + (1+s) e^-x)/2, with 1 - s given. */
static double ch_minus_sh(double x, double one_minus_s)
{
    return 0.5 * (one_minus_s * exp(x) + (2.0 - one_minus_s) * exp(-x));
}

typedef struct {
    double l, s, oms; /* lambda, sigma, 1 - sigma */
} shape;

static double psi_of(const shape *h, double xi)
{
    double x = h->l * xi;
    return ch_minus_sh(x, h->oms) - cos(x) + h->s * sin(x);
}

typedef struct {
    const shape *a, *b; /* b NULL: weight w */
    int w;              /* 0: Psi_a, 1: xi Psi_a */
} integrand;

static double integ_f(double xi, void *p)
{
    const integrand *q = p;
    double v = psi_of(q->a, xi);
    if (q->b)
        return v * psi_of(q->b, xi);
    return q->w ? xi * v : v;
}

static int quad(gsl_integration_workspace *w, integrand *q, double *out)
{
    gsl_function F = {integ_f, q};
    double er;
    int st = gsl_integration_qag(&F, 0.0, 1.0, 1e-14, 1e-13, 200, GSL_INTEG_GAUSS61, w, out, &er);
    return st == GSL_SUCCESS || (st == GSL_EROUND && er < 1e-13) ? 0 : st;
}

int sv_modes_init(sv_modes *m, int n, sv_error *err)
{
    memset(m, 0, sizeof *m);
    if (n < 1 || n > SV_MODES_MAX)
        return sv_fail(err, NULL, 0, "--modes", "%d modes: need 1 to %d", n, SV_MODES_MAX);
    m->n = n;
    shape sh[SV_MODES_MAX];
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    if (!s || !w) {
        gsl_root_fsolver_free(s);
        gsl_integration_workspace_free(w);
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    }
    int rc = 0;
    for (int j = 0; j < n && rc == 0; j++) {
        gsl_function F = {charf, NULL};
        double lo = j * M_PI, hi = (j + 1) * M_PI, x = 0.5 * (lo + hi);
        gsl_root_fsolver_set(s, &F, lo, hi);
        int st = GSL_CONTINUE;
        for (int it = 0; it < 200 && st == GSL_CONTINUE; it++) {
            gsl_root_fsolver_iterate(s);
            x = gsl_root_fsolver_root(s);
            st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-15);
        }
        if (st != GSL_SUCCESS) {
            rc = sv_fail(err, NULL, 0, NULL, "no root of cos(l) cosh(l) = -1 in [%g, %g]", lo, hi);
            break;
        }
        double den = cosh(x) + cos(x);
        m->lambda[j] = x;
        m->sigma[j] = (sinh(x) - sin(x)) / den;
        sh[j].l = x;
        sh[j].s = m->sigma[j];
        sh[j].oms = (exp(-x) + cos(x) + sin(x)) / den; /* 1 - sigma, without cancellation */
        m->tip[j] = psi_of(&sh[j], 1.0) / 2.0;
        integrand q0 = {&sh[j], NULL, 0}, q1 = {&sh[j], NULL, 1};
        if (quad(w, &q0, &m->beta1[j]) || quad(w, &q1, &m->beta2[j]))
            rc = sv_fail(err, NULL, 0, NULL, "quadrature of mode %d failed", j + 1);
    }
    for (int i = 0; i < n && rc == 0; i++)
        for (int j = 0; j <= i && rc == 0; j++) {
            integrand q = {&sh[i], &sh[j], 0};
            if (quad(w, &q, &m->gram[i][j]))
                rc = sv_fail(err, NULL, 0, NULL, "quadrature of modes %d, %d failed", i + 1, j + 1);
            m->gram[j][i] = m->gram[i][j];
        }
    gsl_root_fsolver_free(s);
    gsl_integration_workspace_free(w);
    return rc;
}

double sv_mode_shape(const sv_modes *m, int j, double xi)
{
    double x = m->lambda[j];
    shape h = {x, m->sigma[j], (exp(-x) + cos(x) + sin(x)) / (cosh(x) + cos(x))};
    return psi_of(&h, xi);
}
