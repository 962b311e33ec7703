/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowfreq.c -- the slowly varying frequency step (see slowfreq.h). */
#define _POSIX_C_SOURCE 200809L /* pthread_once */
#include "slowfreq.h"
#include "afterslew.h"
#include "model/slew.h"
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_poly.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

int sv_slowfreq_modes_at(const sv_exact *x, const sv_case *c, double a, double *psi, double *u, double omega[2],
                         double N[2], double shape[2], sv_error *err)
{
    /* the table's solver (hybrids, finite-difference Jacobian with steps
       relative to |x|) makes no progress from a guess of 1e-43: start such
       a guess from 0, where the steps are absolute */
    if (fabs(*psi) < SV_SLOW_GUESS_ZERO)
        *psi = 0;
    if (fabs(*u) < SV_SLOW_GUESS_ZERO)
        *u = 0;
    if (sv_exact_equilibrium(x, a, psi, u, err))
        return -1;
    /* the model row's linearisation (model.h): M, C, K at rest at fixed alpha;
       C (the gyroscopic velocity terms) is left to the residual */
    double xe[2] = {*psi, *u}, Mf[4], Cf[4], Kf[4];
    sv_eqs_linearise(x, a, xe, NULL, Mf, Cf, Kf);
    const double M[2][2] = {{Mf[0], Mf[1]}, {Mf[2], Mf[3]}}, K[2][2] = {{Kf[0], Kf[1]}, {Kf[2], Kf[3]}};
    /* det(K - l M) = dM l^2 - b l + c0 */
    double dM = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    double b = M[0][0] * K[1][1] + K[0][0] * M[1][1] - M[0][1] * K[1][0] - K[0][1] * M[1][0];
    double c0 = K[0][0] * K[1][1] - K[0][1] * K[1][0], l0, l1;
    if (gsl_poly_solve_quadratic(dM, -b, c0, &l0, &l1) != 2 || !(l0 > 0))
        return sv_fail(err, NULL, 0, "omega(alpha)", "the linearised equations at alpha = %.6g have no two oscillatory modes", a);
    omega[0] = sqrt(l0);
    omega[1] = sqrt(l1);
    double av = -(K[1][0] - l0 * M[1][0]) / (K[1][1] - l0 * M[1][1]);
    double ap = -(K[0][1] - l1 * M[0][1]) / (K[0][0] - l1 * M[0][0]);
    /* the Lagrange (symmetric) mass matrix: the u row of (13) times eps eps_l/2 */
    const double sg = c->eps * c->eps_l / 2;
    double m01 = 0.5 * (M[0][1] + sg * M[1][0]), m11 = sg * M[1][1];
    double mp = M[0][0] + 2 * m01 * av + m11 * av * av, mv = M[0][0] * ap * ap + 2 * m01 * ap + m11;
    if (!(mp > 0) || !(mv > 0) || !gsl_finite(av) || !gsl_finite(ap))
        return sv_fail(err, NULL, 0, "modal mass", "not positive at alpha = %.6g", a);
    N[0] = mp * omega[0];
    N[1] = mv * omega[1];
    shape[0] = av;
    shape[1] = ap;
    return 0;
}

/* least squares fit of v(s_j) by sum_{k = k0..deg} out[k] s^k (out[k < k0] = 0) */
static int fit(const double *sn, const double *v, int n, int k0, int deg, double *out, sv_error *err)
{
    const size_t m = (size_t)(deg - k0 + 1);
    gsl_matrix *X = gsl_matrix_alloc((size_t)n, m), *cov = gsl_matrix_alloc(m, m);
    gsl_vector *yv = gsl_vector_alloc((size_t)n), *cv = gsl_vector_alloc(m);
    gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc((size_t)n, m);
    int rc = -1;
    if (X && cov && yv && cv && w) {
        for (int j = 0; j < n; j++) {
            double p = gsl_pow_int(sn[j], k0);
            for (size_t k = 0; k < m; k++, p *= sn[j])
                gsl_matrix_set(X, (size_t)j, k, p);
            gsl_vector_set(yv, (size_t)j, v[j]);
        }
        double chi2;
        if (gsl_multifit_linear(X, yv, cv, cov, &chi2, w) == 0) {
            for (int k = 0; k < k0; k++)
                out[k] = 0;
            for (size_t k = 0; k < m; k++)
                out[(size_t)k0 + k] = gsl_vector_get(cv, k);
            rc = 0;
        }
    }
    gsl_matrix_free(X); gsl_matrix_free(cov); gsl_vector_free(yv); gsl_vector_free(cv);
    gsl_multifit_linear_free(w);
    if (rc)
        sv_fail(err, NULL, 0, "omega(alpha)", "least-squares fit failed");
    return rc;
}

/* a polynomial in s = theta/T and its first two theta-derivatives */
static void poly_theta(const double *c, int n, double th, double T, double v[3])
{
    sv_poly_eval3(c, n, th / T, v);
    v[1] /= T;
    v[2] /= T * T;
}

/* the free part of state st at theta in the mode coordinates of (40): q, q' */
static void modal(const sv_slowform *F, double th, const double st[4], double q[2], double dq[2])
{
    sv_slowform G = *F;
    memset(G.S, 0, sizeof G.S); /* the forced part alone */
    memset(G.C, 0, sizeof G.C);
    G.nfd = 0; /* the fast terms are part of the modes */
    double f[4];
    sv_slowform_eval(&G, th, f, NULL);
    const double e[2] = {st[0] - f[0], st[2] - f[2]}, de[2] = {st[1] - f[1], st[3] - f[3]};
    sv_slowform_to_modes(F, th, e, de, q, dq);
}

/* the coefficients of s^j of S_m and C_m (P, Q for j = 0) such that mode m
   takes the value q and theta-derivative dq at theta, the rest fixed
   (2x2, GSL LU) */
static int match(sv_slowform *F, int m, int j, double th, double q, double dq, sv_error *err)
{
    sv_slowform B = *F;
    B.S[m][j] = B.C[m][j] = 0;
    double b0[3];
    sv_slowform_mode(&B, m, th, b0);
    double A[4], rhs[2] = {q - b0[0], dq - b0[1]};
    for (int c = 0; c < 2; c++) {
        sv_slowform G = B;
        memset(G.S[m], 0, sizeof G.S[m]);
        memset(G.C[m], 0, sizeof G.C[m]);
        G.nfd = 0;
        (c ? G.C[m] : G.S[m])[j] = 1;
        double a[3];
        sv_slowform_mode(&G, m, th, a);
        A[c] = a[0];
        A[2 + c] = a[1];
    }
    double det = A[0] * A[3] - A[1] * A[2];
    double x0 = (rhs[0] * A[3] - A[1] * rhs[1]) / det, x1 = (A[0] * rhs[1] - A[2] * rhs[0]) / det;
    if (!(fabs(det) > 0) || !gsl_finite(x0) || !gsl_finite(x1))
        return sv_fail(err, NULL, 0, "elements", "the continuity conditions of mode %s are singular", m ? "v" : "p");
    F->S[m][j] = x0;
    F->C[m][j] = x1;
    return 0;
}

enum { NGL = 20 };

/* step 3: the correction of the zeroth-order form F by the slowly varying
   Green's function, iterated (Picard: y_{k+1} = y_k + G r(y_k), r the
   residual of the exact equations; SV_SLOW_PASSES passes, the first is the
   first-order correction).  Within a Gauss-Legendre panel the cumulative
   integrals X_m, Y_m at the nodes come from the integration matrix of the
   panel's interpolating polynomial, so that the corrected state, its
   velocity and acceleration are known at every node (eta'' from the
   Green's function itself, not from a fit).  At the end: the cumulative
   X_m, Y_m at the panel ends fitted by polynomials in s and added to S_m,
   C_m (a mode whose phase stays below SV_SLOW_SLOWPHASE, the pitch mode:
   eta_m/(W_m cos phi_m) fitted and added to C_m alone, since the fast parts
   of X_m, Y_m cancel in eta_m); st the corrected state at Dtheta (exact end
   values, not the fits). */
#define SV_SLOW_EDEG 12
#define SV_SLOW_SLOWPHASE 1.0
#define SV_SLOW_CONTRACT 0.5

/* a free mode's phase and WKB factor at a point, and sin, cos of the phase
   (the latter by basis_trig, or as sv_slowform_eval_ex computed them) */
typedef sv_slowform_basis mode_basis;

static void basis_at(const sv_slowform *F, int m, double th, mode_basis *b)
{
    poly_theta(F->phi[m], F->nphi, th, F->T, b->ph);
    poly_theta(F->w[m], F->nw, th, F->T, b->W);
}

static void basis_trig(mode_basis *b)
{
    b->sn = sin(b->ph[0]);
    b->cs = cos(b->ph[0]);
}

/* eta, eta', eta'' of one mode from X, Y (and rho) at a point */
static void eta_of(const mode_basis *b, double X, double Y, double rho, double e[3])
{
    const double sn = b->sn, cs = b->cs, w = b->ph[1], dw = b->ph[2];
    const double E = X * sn - Y * cs, Q = X * cs + Y * sn;
    const double dE = w * Q, ddE = dw * Q + rho / b->W[0] - w * w * E;
    e[0] = b->W[0] * E;
    e[1] = b->W[1] * E + b->W[0] * dE;
    e[2] = b->W[2] * E + 2 * b->W[1] * dE + b->W[0] * ddE;
}

/* The Gauss-Legendre rule on [0, 1] and its integration matrix
   S[i][j] = int_0^{x_i} l_j(t) dt, l_j the Lagrange basis on the nodes
   (degree 19: the same 20-point rule on [0, x_i] is exact); the same for
   every case, computed once per process (pthread_once: sweep's threads). */
static struct {
    int ok;
    double xg[NGL], wg[NGL], S[NGL][NGL];
} gl_rule;
static pthread_once_t gl_once = PTHREAD_ONCE_INIT;

static void gl_rule_init(void)
{
    gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(NGL);
    if (!tab)
        return; /* gl_rule.ok = 0: out of memory, for the rest of the process (slowfreq.h) */
    double *xg = gl_rule.xg, *wg = gl_rule.wg;
    for (int i = 0; i < NGL; i++)
        gsl_integration_glfixed_point(0, 1, (size_t)i, &xg[i], &wg[i], tab);
    gsl_integration_glfixed_table_free(tab);
    /* l_j(x_i x_k) for all k side by side (each product in the order of q) */
    for (int i = 0; i < NGL; i++)
        for (int j = 0; j < NGL; j++) {
            double t[NGL], l[NGL], sum = 0;
            for (int k = 0; k < NGL; k++) {
                t[k] = xg[i] * xg[k];
                l[k] = 1;
            }
            for (int q = 0; q < NGL; q++)
                if (q != j)
                    for (int k = 0; k < NGL; k++)
                        l[k] *= (t[k] - xg[q]) / (xg[j] - xg[q]);
            for (int k = 0; k < NGL; k++)
                sum += wg[k] * l[k];
            gl_rule.S[i][j] = xg[i] * sum;
        }
    gl_rule.ok = 1;
}

/* What a node of the Green's function quadrature needs of the form itself:
   the same in every pass (the form F does not change during the passes).
   Its trigonometric part (the form's value, which holds the forced terms,
   sin and cos of the free phases, and alpha of (16)) is computed once per
   node and kept where the nodes are few enough (SV_SLOW_KEEP_NODES; else
   computed again in each pass); the polynomials (mode shapes, phases, WKB
   factors) are evaluated again, as sv_slowform_eval_ex evaluates them: the
   same values either way.  (Kept small: in a single run fresh memory costs
   about as much as evaluating it again.) */
#define SV_SLOW_KEEP_NODES 65536
typedef struct {
    double y[4], acc[2];  /* the form (sv_slowform_eval) */
    double sn[2], cs[2];  /* sin, cos of each free mode's phase */
    sv_slew_state sl;     /* alpha, alpha', alpha'' of (16) */
} node_trig;

typedef struct {
    node_trig t;
    double av[3], ap[3]; /* the mode shapes */
    mode_basis b[2];     /* phase and WKB factor of each free mode */
} node_form;

static void node_form_at(const sv_slowform *F, const sv_case *c, double th, node_form *v)
{
    sv_slowform_eval_ex(F, th, v->t.y, v->t.acc, v->b, v->av, v->ap);
    for (int m = 0; m < 2; m++) {
        v->t.sn[m] = v->b[m].sn;
        v->t.cs[m] = v->b[m].cs;
    }
    sv_slew_eval(c, th, &v->t.sl);
}

static void node_form_kept(const sv_slowform *F, double th, const node_trig *t, node_form *v)
{
    v->t = *t;
    sv_slowform_shapes(F, th, v->av, v->ap);
    for (int m = 0; m < 2; m++) {
        basis_at(F, m, th, &v->b[m]);
        v->b[m].sn = t->sn[m];
        v->b[m].cs = t->cs[m];
    }
}

/* One panel kp of a pass: at each of its Gauss-Legendre nodes the form plus
   the correction eta so far, the exact residual of the equations on it in
   modal coordinates (rh), the integrands of the elements X, Y (ix, iy) and
   the modes' basis (mb); the form at the nodes is computed on the first
   pass and kept (keep, when not NULL). */
static void panel_residual(const sv_solution *s, const sv_exact *x, const sv_slowform *F, node_trig *keep, int first,
                           const double *eta, long kp, double h, double rh[2][NGL], double ix[2][NGL], double iy[2][NGL],
                           mode_basis mb[2][NGL])
{
    const double *xg = gl_rule.xg;
    for (int i = 0; i < NGL; i++) {
        const long node = kp * NGL + i;
        double th = h * ((double)kp + xg[i]), M[2][2], R[2];
        node_form here, *v = &here;
        if (!keep || first) {
            node_form_at(F, &s->c, th, v);
            if (keep)
                keep[node] = v->t;
        } else
            node_form_kept(F, th, keep + node, v);
        double y[4] = {v->t.y[0], v->t.y[1], v->t.y[2], v->t.y[3]}, acc[2] = {v->t.acc[0], v->t.acc[1]};
        const double *ep = eta + node * 6, *ev = ep + 3, *av = v->av, *ap = v->ap;
        const double det = 1 - ap[0] * av[0];
        y[0] += ep[0] + ap[0] * ev[0];
        y[1] += ep[1] + ap[0] * ev[1] + ap[1] * ev[0];
        acc[0] += ep[2] + ap[0] * ev[2] + 2 * ap[1] * ev[1] + ap[2] * ev[0];
        y[2] += av[0] * ep[0] + ev[0];
        y[3] += av[0] * ep[1] + av[1] * ep[0] + ev[1];
        acc[1] += av[0] * ep[2] + 2 * av[1] * ep[1] + av[2] * ep[0] + ev[2];
        sv_exact_parts(x, v->t.sl.a, v->t.sl.da, v->t.sl.dda, y, M, R);
        double r0 = -(M[0][0] * acc[0] + M[0][1] * acc[1] + R[0]);
        double r1 = -(M[1][0] * acc[0] + M[1][1] * acc[1] + R[1]);
        double dm = M[0][0] * M[1][1] - M[0][1] * M[1][0];
        double z0 = (M[1][1] * r0 - M[0][1] * r1) / dm, z1 = (M[0][0] * r1 - M[1][0] * r0) / dm;
        rh[0][i] = (z0 - ap[0] * z1) / det;
        rh[1][i] = (z1 - av[0] * z0) / det;
        for (int m = 0; m < 2; m++) {
            mb[m][i] = v->b[m];
            double g = rh[m][i] / (mb[m][i].W[0] * mb[m][i].ph[1]);
            ix[m][i] = g * mb[m][i].cs;
            iy[m][i] = g * mb[m][i].sn;
        }
    }
}

/* The slowly varying Green's function over one panel: the elements X, Y
   integrated from the panel's start to each node (hS) and to its end (hw),
   the pass's correction at the nodes added to eta (the panel's 6 NGL
   values).  Returns the pass's largest correction of psi~ or u there. */
static double panel_green(const double hS[NGL][NGL], const double hw[NGL], const double rh[2][NGL],
                          const double ix[2][NGL], const double iy[2][NGL], const mode_basis mb[2][NGL], double X[2],
                          double Y[2], double *eta)
{
    double etn[NGL][6]; /* the pass's correction at the panel's nodes */
    for (int m = 0; m < 2; m++) {
        for (int i = 0; i < NGL; i++) {
            double Xi = X[m], Yi = Y[m];
            for (int j = 0; j < NGL; j++) {
                Xi += hS[i][j] * ix[m][j];
                Yi += hS[i][j] * iy[m][j];
            }
            eta_of(&mb[m][i], Xi, Yi, rh[m][i], etn[i] + 3 * m);
        }
        for (int j = 0; j < NGL; j++) {
            X[m] += hw[j] * ix[m][j];
            Y[m] += hw[j] * iy[m][j];
        }
    }
    double big = 0;
    for (int i = 0; i < NGL; i++) {
        double *ep = eta + i * 6;
        big = fmax(big, fmax(fabs(etn[i][0]), fabs(etn[i][3])));
        for (int k = 0; k < 6; k++)
            ep[k] += etn[i][k];
    }
    return big;
}

/* The corrected state at Delta theta: the form plus the elements' total
   correction XT, YT of the kept passes. */
static void corrected_end_state(const sv_slowform *F, double T, const double XT[2], const double YT[2], double st[4])
{
    double y0[4];
    sv_slowform_eval(F, T, y0, NULL);
    double e[2][3];
    for (int m = 0; m < 2; m++) {
        mode_basis b;
        basis_at(F, m, T, &b);
        basis_trig(&b);
        eta_of(&b, XT[m], YT[m], 0.0, e[m]);
    }
    double avT[3], apT[3];
    sv_slowform_shapes(F, T, avT, apT);
    st[0] = y0[0] + e[0][0] + apT[0] * e[1][0];
    st[1] = y0[1] + e[0][1] + apT[0] * e[1][1] + apT[1] * e[1][0];
    st[2] = y0[2] + avT[0] * e[0][0] + e[1][0];
    st[3] = y0[3] + avT[0] * e[0][1] + avT[1] * e[0][0] + e[1][1];
}

/* The elements' corrections at the panel ends (cx, cy over sn) fitted by
   polynomials of degree SV_SLOW_EDEG and added to F's S, C (a slow phase:
   C alone, of eta/(W cos phi)); F->fit_e the fits' largest error.
   Returns 0, or -1 with err. */
static int fit_corrections(sv_slowform *F, double T, long n, const double *sn, double *cx[2], double *cy[2], sv_error *err)
{
    for (int m = 0; m < 2; m++) {
        double px[SV_SLOW_NC], py[SV_SLOW_NC];
        mode_basis b;
        basis_at(F, m, T, &b);
        const int slow = fabs(b.ph[0]) < SV_SLOW_SLOWPHASE;
        if (slow)
            for (long j = 0; j <= n; j++) {
                basis_at(F, m, sn[j] * T, &b);
                cy[m][j] = cx[m][j] * tan(b.ph[0]) - cy[m][j]; /* eta/(W cos phi) */
            }
        if ((!slow && fit(sn, cx[m], (int)n + 1, 1, SV_SLOW_EDEG, px, err)) ||
            fit(sn, cy[m], (int)n + 1, 2, SV_SLOW_EDEG, py, err))
            return -1;
        for (int k = 1; k <= SV_SLOW_EDEG; k++) {
            if (!slow)
                F->S[m][k] += px[k];
            F->C[m][k] += slow ? py[k] : -py[k];
        }
        double ef = 0, v[3];
        for (long j = 0; j <= n; j++) {
            if (!slow) {
                sv_poly_eval3(px, SV_SLOW_EDEG + 1, sn[j], v);
                ef = fmax(ef, fabs(v[0] - cx[m][j]));
            }
            sv_poly_eval3(py, SV_SLOW_EDEG + 1, sn[j], v);
            ef = fmax(ef, fabs(v[0] - cy[m][j]));
        }
        F->fit_e[m] = ef;
    }
    return 0;
}

#define SV_SLOW_FDEG 8 /* the degree in s of the fast terms' amplitudes (fit_nodes) */
/* fit_nodes's two rows r0 (eta_m) and r0 + 1 (eta_m' / wref) of the design
   matrix X at theta th: the slow basis W_m s^k {sin, cos} phi_m (cos alone
   for a slow phase), then the fast one s^k {sin, cos}(j phi_v), j = harm[h] */
static void fit_rows(const sv_slowform *F, int m, int slow, const int harm[SV_SLOW_NH], double T, double th,
                     double wref, gsl_matrix *X, size_t r0)
{
    const double sv = th / T;
    mode_basis b, bv;
    basis_at(F, m, th, &b);
    basis_trig(&b);
    basis_at(F, 1, th, &bv);
    size_t c = 0, r1 = r0 + 1;
    double p = 1, dp = 0; /* s^k and its theta-derivative */
    for (int k = 0; k <= SV_SLOW_EDEG; k++) {
        /* W s^k sin phi, W s^k cos phi */
        const double g = b.W[0] * p, dg = b.W[1] * p + b.W[0] * dp;
        if (!slow) {
            gsl_matrix_set(X, r0, c, g * b.sn);
            gsl_matrix_set(X, r1, c++, (dg * b.sn + g * b.ph[1] * b.cs) / wref);
        }
        gsl_matrix_set(X, r0, c, g * b.cs);
        gsl_matrix_set(X, r1, c++, (dg * b.cs - g * b.ph[1] * b.sn) / wref);
        dp = (double)(k + 1) * p / T;
        p *= sv;
    }
    for (int hh = 0; hh < SV_SLOW_NH; hh++) {
        const double j = harm[hh], P = j * bv.ph[0], dP = j * bv.ph[1];
        const double sn = sin(P), cs = cos(P);
        p = 1;
        dp = 0;
        for (int k = 0; k <= SV_SLOW_FDEG; k++) {
            gsl_matrix_set(X, r0, c, p * sn);
            gsl_matrix_set(X, r1, c++, (dp * sn + p * dP * cs) / wref);
            gsl_matrix_set(X, r0, c, p * cs);
            gsl_matrix_set(X, r1, c++, (dp * cs - p * dP * sn) / wref);
            dp = (double)(k + 1) * p / T;
            p *= sv;
        }
    }
}

/* The consistent model's corrections fitted at every node, with fast terms
   (slowform.h nfd).  The foreshortening makes the residual quadratic in the
   vibration: the kinetic energy's u'^2, u u'' terms of the inextensible
   beam (stated.h, the O(u^2) terms of T and V) give the pitch equation a
   forcing at 2 omega_v (and its mean), and the gyroscopic c1 u' of
   (38)-(39) one at omega_v; the vibration equation gets its own u u'',
   u'^2 terms at 2 omega_v and 0.  The Green's function carries them in
   eta (the correction at the nodes, exact there to the passes' convergence),
   but the elements X_m, Y_m of a mode then oscillate at the difference of
   the frequencies, which the polynomials of degree SV_SLOW_EDEG in s do not
   follow: fitted as they were (fit_corrections), eta's velocity at Delta
   theta was off by the fast part's 2 omega_v B (Case 6: 2e-3 in psi'), and
   the continuity step (5) spread that over the whole slew as s^2 terms
   (0.022 of the response over 1/12 orbit).  Here eta_m and eta_m' at every
   node are fitted jointly (least squares, the velocity rows divided by
   omega_v) by the slow basis W_m s^k {sin, cos} phi_m (cos alone for a slow
   phase, as fit_corrections) and the fast one s^k {sin, cos}(j phi_v),
   j = 1, 2 (pitch), 0, 2 (vibration), k <= SV_SLOW_FDEG: the forced response
   of q_m'' + omega_m^2 q_m = rho_m to rho_m's harmonics of phi_v, whose
   amplitudes vary with the slow vibration elements and mode shapes.
   The split between the fast terms and the elements is the least-squares
   one, not the physical forced response: over a slew of few vibration
   cycles (Case 6: 1.8) the two bases nearly overlap, and at Delta theta
   the fitted |B_p2, D_p2| are 40-940 times the torus's 2 Omega_v term of
   (52) in Cases 1-8 (the sum q_m + F_m is what is right: the form against
   the numerics, tests/cli_consistent_accuracy.sh; the physical 2 Omega_v
   terms are (52)'s, checked there against the numerics' harmonic).
   F->fit_e[m] the fit's largest error of eta_m.  Returns 0, or -1 with err. */
/* Measured, Cases 1-8: with 1e-13 the same errors against the numerics (to
   two digits) but Chebyshev coefficients of S_m, C_m up to 78 (Case 8) that
   cancel; with 1e-8 at most 2.2; 1e-6 loses accuracy (Case 6 1.9e-6 ->
   7.8e-6 of the response) */
#define SV_SLOW_FAST_TSVD 1e-8
#define SV_SLOW_FIT_NODES 1024 /* at most this many nodes in the fit */
static int fit_nodes(sv_slowform *F, double T, long n, const double *eta, sv_error *err)
{
    static const int harm[2][SV_SLOW_NH] = {{1, 2}, {0, 2}};
    /* every node, or every stride-th where there are more than
       SV_SLOW_FIT_NODES (the basis functions are exact at each node, so the
       nodes need not resolve the fast phases: they only pin the slowly
       varying coefficients; the residual's panels follow the fastest
       frequency and a stiff beam has up to 4e6 nodes) */
    const long nn = n * NGL, stride = (nn + SV_SLOW_FIT_NODES - 1) / SV_SLOW_FIT_NODES, nf_nodes = (nn + stride - 1) / stride;
    const double h = T / (double)n, wref = fmax(F->omega0[1], F->omega1[1]);
    F->nfd = SV_SLOW_FDEG + 1;
    for (int m = 0; m < 2; m++) {
        mode_basis bT;
        basis_at(F, m, T, &bT);
        const int slow = fabs(bT.ph[0]) < SV_SLOW_SLOWPHASE;
        const int ns = (slow ? 1 : 2) * (SV_SLOW_EDEG + 1), nf = 2 * SV_SLOW_NH * (SV_SLOW_FDEG + 1);
        const size_t rows = (size_t)(2 * nf_nodes), cols = (size_t)(ns + nf);
        gsl_matrix *X = gsl_matrix_alloc(rows, cols), *cov = gsl_matrix_alloc(cols, cols);
        gsl_vector *yv = gsl_vector_alloc(rows), *cv = gsl_vector_alloc(cols), *res = gsl_vector_alloc(rows);
        gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(rows, cols);
        int rc = -1;
        if (X && cov && yv && cv && res && w) {
            for (long node = 0; node < nn; node += stride) {
                const long kp = node / NGL, i = node % NGL;
                const double th = h * ((double)kp + gl_rule.xg[i]);
                const size_t r0 = (size_t)(2 * (node / stride)), r1 = r0 + 1;
                fit_rows(F, m, slow, harm[m], T, th, wref, X, r0);
                gsl_vector_set(yv, r0, eta[node * 6 + 3 * m]);
                gsl_vector_set(yv, r1, eta[node * 6 + 3 * m + 1] / wref);
            }
            double chi2;
            size_t rank;
            /* the j = 0 sine columns are zero, and where the slew holds few
               vibration cycles (Case 6: 1.8) the slow and fast bases nearly
               overlap: the truncated SVD drops the directions below
               SV_SLOW_FAST_TSVD of the largest singular value */
            if (gsl_multifit_linear_tsvd(X, yv, SV_SLOW_FAST_TSVD, cv, cov, &chi2, &rank, w) == 0 &&
                gsl_multifit_linear_residuals(X, yv, cv, res) == 0) {
                size_t c = 0;
                for (int k = 0; k <= SV_SLOW_EDEG; k++) {
                    if (!slow)
                        F->S[m][k] += gsl_vector_get(cv, c++);
                    F->C[m][k] += gsl_vector_get(cv, c++);
                }
                for (int hh = 0; hh < SV_SLOW_NH; hh++) {
                    F->fj[m][hh] = harm[m][hh];
                    for (int k = 0; k <= SV_SLOW_FDEG; k++) {
                        F->fs[m][hh][k] = harm[m][hh] ? gsl_vector_get(cv, c) : 0;
                        F->fc[m][hh][k] = gsl_vector_get(cv, c + 1);
                        c += 2;
                    }
                }
                double ef = 0;
                for (long r = 0; r < nf_nodes; r++)
                    ef = fmax(ef, fabs(gsl_vector_get(res, (size_t)(2 * r))));
                F->fit_e[m] = ef;
                rc = 0;
            }
        }
        gsl_matrix_free(X); gsl_matrix_free(cov); gsl_vector_free(yv); gsl_vector_free(cv); gsl_vector_free(res);
        gsl_multifit_linear_free(w);
        if (rc)
            return sv_fail(err, NULL, 0, "residual", "the fit of the corrections with fast terms failed");
    }
    return 0;
}

/* The residual's quadrature panels over the slew: four per period of the
   fastest frequency of the form (free, slew and forcing), at least 64. */
static double residual_panels(const sv_solution *s, const sv_slowform *F)
{
    const double T = s->c.dtheta;
    double wmax = fmax(F->omega0[1], F->omega1[1]);
    wmax = fmax(wmax, fmax(F->omega0[0], F->omega1[0]));
    for (int i = 0; i < SV_SLOW_NF; i++)
        wmax = fmax(wmax, fabs(F->fw[i]));
    double np = ceil((4 * wmax + 2 * fabs(s->c.dalpha / T) + 4 * M_PI / T) * T / (2 * M_PI));
    return fmax(np, 64);
}

static int first_order(const sv_solution *s, const sv_exact *x, sv_slowform *F, double st[4], sv_error *err)
{
    const sv_closed_terms *row = sv_closed_terms_of(s->opts.model);
    const int fast = row && row->fast;
    const double T = s->c.dtheta;
    const double np = residual_panels(s, F);
    if (!(np <= SV_SLOW_MAX_PANELS))
        return sv_fail(err, NULL, 0, "residual", "quadrature: %.6g panels do not fit", np);
    const long n = (long)np, nn = n * NGL;
    pthread_once(&gl_once, gl_rule_init);
    /* per node and mode: the accumulated correction eta (3; each pass adds
       its own to a node once it has used the node's: eta is not read after
       the passes, so neither does a pass that is not kept need undoing);
       per panel end and mode: the accumulated X, Y */
    double *buf = malloc(((size_t)nn * 6 + (size_t)(n + 1) * 9) * sizeof *buf);
    if (!gl_rule.ok || !buf) {
        free(buf);
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    }
    /* the form at the nodes, kept over the passes (NULL: too many nodes, or
       no memory for them: computed in each pass) */
    node_trig *keep = nn <= SV_SLOW_KEEP_NODES ? malloc((size_t)nn * sizeof *keep) : NULL;
    double *eta = buf, *sn = buf + (size_t)nn * 6;
    double *cx[2] = {sn + (n + 1), sn + 2 * (n + 1)}, *cy[2] = {sn + 3 * (n + 1), sn + 4 * (n + 1)};
    double *tx[2] = {sn + 5 * (n + 1), sn + 6 * (n + 1)}, *ty[2] = {sn + 7 * (n + 1), sn + 8 * (n + 1)};
    memset(eta, 0, (size_t)nn * 6 * sizeof *eta);
    for (long j = 0; j <= n; j++) {
        sn[j] = (double)j / (double)n;
        cx[0][j] = cx[1][j] = cy[0][j] = cy[1][j] = 0;
    }
    const double h = T / (double)n;
    double hS[NGL][NGL], hw[NGL]; /* h S[i][j], h wg[j] */
    for (int i = 0; i < NGL; i++) {
        hw[i] = h * gl_rule.wg[i];
        for (int j = 0; j < NGL; j++)
            hS[i][j] = h * gl_rule.S[i][j];
    }
    double XT[2] = {0, 0}, YT[2] = {0, 0}, prev = 0;
    F->passes = 0;
    for (int pass = 0; pass < SV_SLOW_PASSES; pass++) {
        double X[2] = {0, 0}, Y[2] = {0, 0}, big = 0; /* big: the pass's largest correction */
        tx[0][0] = tx[1][0] = ty[0][0] = ty[1][0] = 0;
        for (long kp = 0; kp < n; kp++) {
            double ix[2][NGL], iy[2][NGL], rh[2][NGL];
            mode_basis mb[2][NGL];
            panel_residual(s, x, F, keep, pass == 0, eta, kp, h, rh, ix, iy, mb);
            big = fmax(big, panel_green(hS, hw, rh, ix, iy, mb, X, Y, eta + kp * NGL * 6));
            for (int m = 0; m < 2; m++) {
                tx[m][kp + 1] = X[m];
                ty[m][kp + 1] = Y[m];
            }
        }
        /* a pass is kept only while the iteration contracts: its largest
           correction below SV_SLOW_CONTRACT of the previous pass's */
        if (!gsl_finite(big) || (pass > 0 && big > SV_SLOW_CONTRACT * prev))
            break;
        prev = big;
        F->passes = pass + 1;
        F->correction[pass] = big;
        for (long j = 1; j <= n; j++)
            for (int m = 0; m < 2; m++) {
                cx[m][j] += tx[m][j];
                cy[m][j] += ty[m][j];
            }
        for (int m = 0; m < 2; m++) {
            XT[m] += X[m];
            YT[m] += Y[m];
        }
    }
    corrected_end_state(F, T, XT, YT, st);
    int rc = 0;
    for (int k = 0; k < 4; k++)
        if (!gsl_finite(st[k]))
            rc = sv_fail(err, NULL, 0, "residual", "the corrected state at Delta theta is not finite");
    if (!rc)
        rc = fast ? fit_nodes(F, T, n, eta, err) : fit_corrections(F, T, n, sn, cx, cy, err);
    F->ne = SV_SLOW_EDEG + 1;
    free(keep);
    free(buf);
    return rc;
}

/* Step 1: the free modes of the model linearised at the slew angle of
   each node (Chebyshev nodes in s = theta/Dtheta) and halfway between
   them (to measure the fits): the phases phi_m(s) = T int omega_m, the WKB
   factors W_m = sqrt(N_m(0)/N_m), the mode shapes alpha_v(s), alpha_p(s)
   as polynomials in s.  Returns 0, or -1 with err. */
static int modes_along_slew(const sv_solution *s, const sv_exact *xp, sv_slowform *F, sv_error *err)
{
    const sv_case *c = &s->c;
    const double T = c->dtheta;
    enum { NN = SV_SLOW_NODES };
    double sn[NN], om[2][NN], W[2][NN], shape[2][NN], psi = s->d.lin.psi0, u = 0;
    for (int j = 0; j < NN; j++) {
        sn[j] = 0.5 * (1 - cos(M_PI * j / (NN - 1)));
        sv_slew_state sl;
        sv_slew_eval(c, sn[j] * T, &sl);
        double w[2], N[2], sh[2];
        if (sv_slowfreq_modes_at(xp, c, sl.a, &psi, &u, w, N, sh, err))
            return -1;
        for (int m = 0; m < 2; m++) {
            om[m][j] = w[m];
            W[m][j] = N[m]; /* N for now */
            shape[m][j] = sh[m];
        }
    }
    /* the same halfway between the nodes, to measure the fits */
    double omid[2][NN - 1], Nmid[2][NN - 1];
    psi = s->d.lin.psi0;
    u = 0;
    for (int j = 0; j + 1 < NN; j++) {
        sv_slew_state sl;
        sv_slew_eval(c, 0.5 * (sn[j] + sn[j + 1]) * T, &sl);
        double w[2], N[2], sh[2];
        if (sv_slowfreq_modes_at(xp, c, sl.a, &psi, &u, w, N, sh, err))
            return -1;
        for (int m = 0; m < 2; m++) {
            omid[m][j] = w[m];
            Nmid[m][j] = N[m];
        }
    }
    F->nphi = SV_SLOW_DEG + 2;
    F->nw = SV_SLOW_DEG + 1;
    for (int m = 0; m < 2; m++) {
        double N0 = W[m][0], co[SV_SLOW_NC];
        for (int j = 0; j < NN; j++)
            W[m][j] = sqrt(N0 / W[m][j]);
        if (fit(sn, om[m], NN, 0, SV_SLOW_DEG, co, err) || fit(sn, W[m], NN, 0, SV_SLOW_DEG, F->w[m], err))
            return -1;
        /* phi(s) = T int_0^s omega */
        F->phi[m][0] = 0;
        for (int k = 0; k <= SV_SLOW_DEG; k++)
            F->phi[m][k + 1] = T * co[k] / (k + 1);
        F->omega0[m] = om[m][0];
        F->omega1[m] = om[m][NN - 1];
        for (int j = 0; j + 1 < NN; j++) {
            double th = 0.5 * (sn[j] + sn[j + 1]) * T, v[3], vw[3];
            poly_theta(F->phi[m], F->nphi, th, T, v);
            poly_theta(F->w[m], F->nw, th, T, vw);
            F->fit_omega[m] = fmax(F->fit_omega[m], fabs(v[1] - omid[m][j]));
            F->fit_w[m] = fmax(F->fit_w[m], fabs(vw[0] - sqrt(N0 / Nmid[m][j])));
        }
    }
    /* the mode shapes along the slew (alpha_v(s), alpha_p(s)); alpha_p,
       alpha_v keep the slew-mean (43) of (40) */
    for (int m = 0; m < 2; m++)
        if (fit(sn, shape[m], NN, 0, SV_SLOW_DEG, F->shp[m], err))
            return -1;
    F->nsh = SV_SLOW_DEG + 1;
    return 0;
}

int sv_slowfreq_build(sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const double T = c->dtheta;
    sv_slowform *F = &s->sf;
    memset(F, 0, sizeof *F);
    F->T = T;
    sv_exact x;
    if (sv_exact_init_model(&x, &s->c, s->opts.model, err))
        return -1;
    /* 1. the free modes along the slew */
    if (modes_along_slew(s, &x, F, err))
        return -1;
    /* the forced terms and constants of (40) */
    const sv_during *d = &s->d;
    F->c_psi = d->lin.psi0;
    F->c_u = 0;
    F->alpha_p = d->lin.alpha_p;
    F->alpha_v = d->lin.alpha_v;
    for (int i = 0; i < SV_SLOW_NF; i++) {
        F->fw[i] = d->f[i].omega;
        F->fg[i] = d->f[i].gamma;
        F->f1[i] = d->f[i].A1;
        F->f2[i] = d->f[i].A2;
    }
    /* 2. zeroth order: the free modes from the initial state, constant elements */
    const double init[4] = {c->psi_init, c->dpsi_init, c->u_init, c->du_init};
    double q0[2], dq0[2];
    F->ne = 3;
    modal(F, 0.0, init, q0, dq0);
    for (int m = 0; m < 2; m++)
        if (match(F, m, 0, 0.0, q0[m], dq0[m], err))
            return -1;
    /* 3. first order; 4. (52) from its end state */
    double st[4];
    if (first_order(s, &x, F, st, err))
        return -1;
    for (int m = 0; m < 2; m++)
        if (match(F, m, 0, 0.0, q0[m], dq0[m], err))
            return -1;
    if (sv_improved_after(s, st, err))
        return -1;
    /* 5. continuity: P, Q meet the initial state; the s^2 coefficients (zero
       value and slope at s = 0) make the form end where (52) starts */
    double r[4], q1[2], dq1[2];
    sv_after_form(&s->a, T, r);
    modal(F, T, r, q1, dq1);
    for (int m = 0; m < 2; m++)
        if (match(F, m, 0, 0.0, q0[m], dq0[m], err) || match(F, m, 2, T, q1[m], dq1[m], err))
            return -1;
    const double *all = &F->c_psi; /* every double of the form, c_psi .. f2 */
    for (const double *v = all; v < F->omega0; v++)
        if (!gsl_finite(*v))
            return sv_fail(err, NULL, 0, "improved form", "a coefficient of the slowly varying form is not finite");
    F->on = 1;
    return 0;
}
