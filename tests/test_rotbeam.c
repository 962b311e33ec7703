/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_rotbeam -- the rotating cantilever (src/numerics/rotbeam.h) against the
 * published tables (tests/data/rotating_beam_table.tsv: Hodges & Rutkowski 1981 and
 * Wright, Smith, Thresher & Wang 1982 at hub radius 0, with their sources) and against an
 * independent route: the boundary-value problem of the stiffened beam,
 *   y'''' = lambda^2 (T y')' + (omega^2 + p lambda^2) y,  T = delta (1 - xi) + (1 - xi^2)/2,
 * (p = 0 flap, 1 in plane) clamped at xi = 0 (y = y' = 0) and free at 1
 * (y'' = 0, y''' - lambda^2 T(1) y' = y''' = 0), solved by shooting: two
 * solutions from (y'', y''') = (1, 0), (0, 1) by GSL rk8pd, the determinant
 * of their end values, its root in omega^2 by GSL Brent.  No mode shape, no
 * quadrature in common with the Ritz route; above lambda = 30, where the two
 * solutions cancel, by the compound matrix method (their 2-form).  And the
 * divergence of the model without stiffening above lambda = lambda_1^2, and
 * the convergence test of `slewvop rotating-beam` (issue 26.1). */
#include "check.h"
#include "numerics/rotbeam.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TABLE "tests/data/rotating_beam_table.tsv"
#define RITZ_N 40 /* cantilever modes (the most rotbeam.h takes) for the table: 4 decimals of modes 1-3 up to
                    * lambda = 12, hub radius 0 and 1.  The cantilever basis converges slowly at delta = 1
                    * (omega_3 at lambda = 12: N = 32 is 9.9e-5 above the series, N = 40 3.5e-5); 13.1702 is
                    * 13.17015049 rounded, so any N leaves 4.9e-5 there */

typedef struct {
    double l2, hub, w2;
    int inplane;
} bvp;

static int rhs(double x, const double y[], double f[], void *p)
{
    const bvp *b = p;
    double T = b->hub * (1 - x) + 0.5 * (1 - x * x), dT = -b->hub - x;
    f[0] = y[1];
    f[1] = y[2];
    f[2] = y[3];
    f[3] = b->l2 * (T * y[2] + dT * y[1]) + (b->w2 + (b->inplane ? b->l2 : 0)) * y[0];
    return GSL_SUCCESS;
}

static double det_end(double w2, void *p)
{
    bvp *b = p;
    b->w2 = w2;
    double e[2][4];
    for (int k = 0; k < 2; k++) {
        double y[4] = {0, 0, k == 0, k == 1}, x = 0;
        gsl_odeiv2_system sys = {rhs, NULL, 4, b};
        gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-4, 1e-14, 1e-14);
        gsl_odeiv2_driver_apply(d, &x, 1.0, y);
        gsl_odeiv2_driver_free(d);
        memcpy(e[k], y, sizeof y);
    }
    return e[0][2] * e[1][3] - e[1][2] * e[0][3];
}

/* the root of det_end in [lo, hi]; NAN without a sign change */
/* GSL's Brent solver on F bracketed by [lo, hi], to 1e-13 in 200 steps at
   most: the root, or NAN if it did not converge. */
static double brent(gsl_function *F, double lo, double hi)
{
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, F, lo, hi);
    int st = GSL_CONTINUE;
    double x = lo;
    for (int it = 0; it < 200 && st == GSL_CONTINUE; it++) {
        gsl_root_fsolver_iterate(s);
        x = gsl_root_fsolver_root(s);
        st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-13);
    }
    gsl_root_fsolver_free(s);
    return st == GSL_SUCCESS ? x : NAN;
}

static double shoot(double rate, double hub, int inplane, double lo, double hi)
{
    bvp b = {rate * rate, hub, 0, inplane};
    gsl_function F = {det_end, &b};
    if (det_end(lo, &b) * det_end(hi, &b) > 0)
        return NAN;
    return brent(&F, lo, hi);
}

/* The same boundary-value problem by the compound matrix method, for rates
 * where the two shooting solutions grow like exp(lambda int sqrt(T)) and
 * their determinant cancels (lambda >= 30): the 2-form Phi = u v^T - v u^T
 * of the two solutions obeys Phi' = A Phi + Phi A^T (A the matrix of the
 * first-order system), starts at Phi_34 = 1 (u = e3, v = e4: y'' = 1, y''' = 1)
 * and the free end needs the minor of (y'', y''') = Phi_34(1) = 0.  Phi is
 * rescaled to max |Phi_ij| = 1 at each of 100 stations (a positive factor: the
 * sign of Phi_34(1) survives).  No mode shape, no Ritz matrix. */
static int rhs_phi(double x, const double p[], double f[], void *par)
{
    const bvp *b = par;
    double T = b->hub * (1 - x) + 0.5 * (1 - x * x), dT = -b->hub - x;
    double A[4][4] = {{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1},
                      {b->w2 + (b->inplane ? b->l2 : 0), b->l2 * dT, b->l2 * T, 0}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += A[i][k] * p[4 * k + j] + A[j][k] * p[4 * i + k];
            f[4 * i + j] = s;
        }
    return GSL_SUCCESS;
}

static double phi34_end(double w2, void *par)
{
    bvp *b = par;
    b->w2 = w2;
    double p[16] = {0};
    p[4 * 2 + 3] = 1;
    p[4 * 3 + 2] = -1;
    gsl_odeiv2_system sys = {rhs_phi, NULL, 16, b};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-5, 1e-13, 1e-13);
    double x = 0;
    for (int s = 1; s <= 100; s++) {
        if (gsl_odeiv2_driver_apply(d, &x, s / 100.0, p) != GSL_SUCCESS)
            break;
        double m = 0;
        for (int i = 0; i < 16; i++)
            m = fmax(m, fabs(p[i]));
        for (int i = 0; i < 16; i++)
            p[i] /= m;
    }
    gsl_odeiv2_driver_free(d);
    return p[4 * 2 + 3];
}

/* the lowest root omega of phi34_end below hi (the Ritz omega_1, an upper
   bound): a scan of omega over (0, hi] in 20 steps must find exactly one sign
   change (more: a second frequency below hi, NAN), then Brent in omega^2 */
static double compound_first(double rate, double hub, int inplane, double hi)
{
    bvp b = {rate * rate, hub, 0, inplane};
    gsl_function F = {phi34_end, &b};
    double f[21], w[21];
    int changes = 0, at = 0;
    for (int i = 0; i <= 20; i++) {
        w[i] = i ? hi * i / 20 : 1e-6 * hi;
        f[i] = phi34_end(w[i] * w[i], &b);
        if (i && f[i - 1] * f[i] <= 0)
            changes++, at = i;
    }
    if (changes != 1)
        return NAN;
    return sqrt(brent(&F, w[at - 1] * w[at - 1], w[at] * w[at]));
}

static void table(void)
{
    FILE *f = fopen(TABLE, "r");
    if (!f) {
        check_true("the published table", 0, TABLE, "cannot open");
        return;
    }
    char line[512];
    double worst = 0, worst3 = 0; /* over the rounded rows (4 and 3 decimals) */
    int rows = 0, hub1 = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n')
            continue;
        char src[32], cut[16];
        double lam, hub, pub;
        int mode;
        if (sscanf(line, "%31s %lf %lf %d %lf %15s", src, &lam, &hub, &mode, &pub, cut) != 6) {
            check_report(0, "a table row has 6 columns", TABLE, "%s", line);
            continue;
        }
        sv_rotbeam_result r;
        sv_error e;
        if (check_rc("sv_rotbeam", sv_rotbeam(lam, hub, RITZ_N, &r, &e), e.msg))
            continue;
        char name[200];
        double d = r.flap[mode - 1] - pub;
        if (!strcmp(cut, "rounded3") || !strcmp(cut, "rounded3of4")) {
            /* 3 decimals (WSTW1982 via Bir 2009): the beam rounds to them, or (rounded3of4) its
               4-decimal value does, as 79.6145 -> 79.615 where the beam has 79.614483 (it
               fails unless the beam's 4 decimals are 79.6145 to 79.6154) */
            double w = r.flap[mode - 1];
            if (!strcmp(cut, "rounded3of4")) { /* in integers: 4 decimals, then half up to 3 */
                long w4 = lround(w * 1e4), w3 = (w4 + 5) / 10, p3 = lround(pub * 1e3);
                snprintf(name, sizeof name, "flap omega_%d at lambda = %g, delta = %g (N = %d) to 4 decimals, %.4f, "
                         "rounds to the published %.3f", mode, lam, hub, RITZ_N, w4 / 1e4, pub);
                check_report(w3 == p3, name, src, "Ritz %.6f -> %.4f -> %.3f", w, w4 / 1e4, w3 / 1e3);
            } else {
                snprintf(name, sizeof name, "flap omega_%d at lambda = %g, delta = %g (N = %d) rounds to the published %.3f",
                         mode, lam, hub, RITZ_N, pub);
                check_abs(name, w, pub, 5e-4, src);
                worst3 = fmax(worst3, fabs(d));
            }
        } else if (!strcmp(cut, "truncated")) {
            /* the source cut the digits: the beam lies in [pub, pub + 1e-4) */
            snprintf(name, sizeof name, "flap omega_%d at lambda = %g, delta = %g (N = %d) truncates to the published %.4f",
                     mode, lam, hub, RITZ_N, pub);
            check_report(d >= 0 && d < 1e-4, name, src, "Ritz - published = %.3g", d);
        } else {
            snprintf(name, sizeof name, "flap omega_%d at lambda = %g, delta = %g (N = %d) rounds to the published %.4f",
                     mode, lam, hub, RITZ_N, pub);
            check_abs(name, r.flap[mode - 1], pub, 5e-5, src);
            worst = fmax(worst, fabs(d));
        }
        hub1 += hub == 1;
        rows++;
    }
    fclose(f);
    check_report(rows == 71, "the table has 71 rows", TABLE, "%d rows", rows);
    check_report(hub1 == 9, "the table has 9 rows at hub radius 1 (issue 19 point 3)", TABLE, "%d rows", hub1);
    printf("largest |Ritz (N = %d) - rounded table value| = %.2e (4 decimals: 5e-5), %.2e (3 decimals: 5e-4)\n",
           RITZ_N, worst, worst3);
}

/* the Ritz frequencies against the shooting, flap and in plane */
static void independent(void)
{
    const double rates[] = {0, 3, 6, 12}, hubs[] = {0, 1};
    double worst = 0;
    for (int i = 0; i < 4; i++)
        for (int h = 0; h < 2; h++) {
            sv_rotbeam_result r, r8;
            sv_error e;
            if (check_rc("sv_rotbeam", sv_rotbeam(rates[i], hubs[h], RITZ_N, &r, &e), e.msg) ||
                check_rc("sv_rotbeam", sv_rotbeam(rates[i], hubs[h], 8, &r8, &e), e.msg))
                continue;
            for (int ip = 0; ip < 2; ip++)
                for (int k = 0; k < 3; k++) {
                    double w = ip ? r.in_plane[k] : r.flap[k], w8 = ip ? r8.in_plane[k] : r8.flap[k];
                    double x = shoot(rates[i], hubs[h], ip, w * w * (1 - 2e-3), w * w * (1 + 1e-9));
                    char name[160];
                    snprintf(name, sizeof name, "%s omega_%d, lambda = %g, delta = %g: Ritz N = %d = shooting",
                             ip ? "in-plane" : "flap", k + 1, rates[i], hubs[h], RITZ_N);
                    check_rel(name, w, sqrt(x), 2e-6, "GSL rk8pd + Brent on the BVP");
                    if (x == x)
                        worst = fmax(worst, fabs(w - sqrt(x)) / sqrt(x));
                    snprintf(name, sizeof name, "%s omega_%d, lambda = %g, delta = %g: Ritz from above (N = 8 >= N = %d >= shooting)",
                             ip ? "in-plane" : "flap", k + 1, rates[i], hubs[h], RITZ_N);
                    check_true(name, w8 >= w - 1e-12 && w >= sqrt(x) * (1 - 1e-12), "Rayleigh's principle", "");
                }
        }
    printf("largest relative |Ritz (N = %d) - shooting| = %.2e\n", RITZ_N, worst);
}

static void divergence(void)
{
    sv_rotbeam_result a, b;
    sv_error e;
    if (check_rc("sv_rotbeam", sv_rotbeam(3.5, 0, 8, &a, &e), e.msg) ||
        check_rc("sv_rotbeam", sv_rotbeam(3.53, 0, 8, &b, &e), e.msg))
        return;
    check_true("without stiffening: stable at lambda = 3.5 < lambda_1^2 = 3.5160", a.stable, "omega^2 = lambda_1^4 - lambda^2", "");
    check_true("without stiffening: unstable at lambda = 3.53 > lambda_1^2", !b.stable, "omega^2 = lambda_1^4 - lambda^2", "");
    check_rel("without stiffening: omega_1^2 = lambda_1^4 - lambda^2 at lambda = 3.53", b.bare2[0],
              pow(1.8751040687119611, 4) - 3.53 * 3.53, 1e-9, "cantilever lambda_1 = 1.8751040687 (derive.py)");
    check_true("with stiffening: in-plane omega_1 > 0 at lambda = 3.53", b.in_plane[0] > 1, "rotbeam.h", "");
    sv_rotbeam_result c;
    if (check_rc("sv_rotbeam", sv_rotbeam(12, 0, 8, &c, &e), e.msg))
        return;
    int neg = 0;
    for (int k = 0; k < 8; k++)
        neg += c.bare2[k] < 0;
    check_int("without stiffening at lambda = 12: modes with omega^2 < 0 (lambda_k^2 < 12: k = 1 only)", neg, 1,
              "lambda_2^2 = 22.03 > 12");
    check_true("a rate above 1000 is refused", sv_rotbeam(1001, 0, 8, &c, &e) != 0, "rotbeam.h", "");
    check_true("41 modes are refused", sv_rotbeam(1, 0, 41, &c, &e) != 0, "rotbeam.h", "");
}

/* the command's convergence test (issue 26.1) against the compound-matrix
   shooting at hub radius 0: answered where the change from N/2 to N modes is
   below SV_ROTBEAM_TOL, and then within it of the shooting (the change bounds
   the error); refused where the basis cannot resolve the rate, and there the
   40-mode Ritz is indeed further than the tolerance from the shooting */
static void convergence(void)
{
    sv_rotbeam_result r, r8, r40;
    sv_error e;
    /* the top of the answered range at hub 0: bisection on the rate */
    double lo = 30, hi = 100;
    if (check_rc("rate 30 is answered", sv_rotbeam_converged(lo, 0, SV_ROTBEAM_ROWS, &r, &e), e.msg))
        return;
    check_report(sv_rotbeam_converged(hi, 0, SV_ROTBEAM_ROWS, &r, &e) != 0, "rate 100 is refused", "issue 26.1", "answered");
    check_report(strstr(e.msg, "--rate") && strstr(e.msg, "tolerance 0.001"), "the refusal names --rate and the tolerance",
                 "rotbeam.h", "%s", e.msg);
    while (hi - lo > 0.05) {
        double m = 0.5 * (lo + hi);
        *(sv_rotbeam_converged(m, 0, SV_ROTBEAM_ROWS, &r, &e) == 0 ? &lo : &hi) = m;
    }
    printf("the largest rate answered at hub radius 0: %.2f\n", lo);
    check_report(lo > 35 && lo < 40, "the answered range at hub 0 ends between 35 and 40", "measured: 39.5", "%.2f", lo);
    const double rates[] = {30, 100, 300, 1000, lo};
    for (int i = 0; i < 5; i++) {
        double rate = rates[i];
        if (check_rc("sv_rotbeam", sv_rotbeam(rate, 0, 8, &r8, &e), e.msg) ||
            check_rc("sv_rotbeam", sv_rotbeam(rate, 0, SV_RITZ_MAX, &r40, &e), e.msg))
            continue;
        int answered = sv_rotbeam_converged(rate, 0, SV_ROTBEAM_ROWS, &r, &e) == 0;
        char name[200];
        if (rate > 300) { /* the compound matrix loses the root there (its value moves with the tolerance) */
            sv_rotbeam_result r20;
            if (check_rc("sv_rotbeam", sv_rotbeam(rate, 0, SV_RITZ_MAX / 2, &r20, &e), e.msg))
                continue;
            double ch = (r20.in_plane[0] - r40.in_plane[0]) / r40.in_plane[0];
            printf("in-plane omega_1 at lambda = %g: 8 modes %.8g, 20 modes %.8g, 40 modes %.8g (refused)\n", rate,
                   r8.in_plane[0], r20.in_plane[0], r40.in_plane[0]);
            snprintf(name, sizeof name, "in-plane omega_1 at lambda = %g: 20 to 40 modes lower it by more than the "
                     "tolerance (Ritz decreases to the answer: 40 modes are that far above it)", rate);
            check_report(ch > SV_ROTBEAM_TOL, name, "Rayleigh's principle", "change %.3g", ch);
        }
        for (int ip = 0; ip < 2 && rate <= 300; ip++) {
            double w40 = ip ? r40.in_plane[0] : r40.flap[0], w8 = ip ? r8.in_plane[0] : r8.flap[0];
            double x = compound_first(rate, 0, ip, w40 * (1 + 1e-9));
            const char *kind = ip ? "in-plane" : "flap";
            printf("%s omega_1 at lambda = %g: 8 modes %.8g, 40 modes %.8g, shooting %.8g%s\n", kind, rate, w8, w40, x,
                   answered ? "" : " (refused)");
            if (answered) {
                double w = ip ? r.in_plane[0] : r.flap[0];
                snprintf(name, sizeof name, "%s omega_1 at lambda = %g: the converged Ritz (N = %d) is within the "
                         "tolerance %g of the shooting", kind, rate, r.n, SV_ROTBEAM_TOL);
                check_rel(name, w, x, SV_ROTBEAM_TOL, "compound-matrix shooting");
                snprintf(name, sizeof name, "%s omega_1 at lambda = %g: its error is below the change %.2g from N/2 modes",
                         kind, rate, r.change);
                check_report((w - x) / x <= r.change && w >= x * (1 - 1e-9), name, "rotbeam.h", "error %.3g", (w - x) / x);
            } else if (ip) { /* the in-plane omega_1 is what the basis cannot resolve */
                snprintf(name, sizeof name, "in-plane omega_1 at lambda = %g is refused: 40 modes are more than the "
                         "tolerance above the shooting", rate);
                check_report((w40 - x) / x > SV_ROTBEAM_TOL, name, "compound-matrix shooting",
                             "40 modes %.8g, shooting %.8g", w40, x);
            }
        }
        snprintf(name, sizeof name, "lambda = %g: %s", rate, i == 0 || i == 4 ? "answered" : "refused");
        check_report(answered == (i == 0 || i == 4), name, "issue 26.1", "%s", answered ? "answered" : e.msg);
    }
}

int main(void)
{
    check_plan(297);
    table();
    independent();
    divergence();
    convergence();
    return check_done("test_rotbeam");
}
