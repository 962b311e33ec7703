/* SPDX-License-Identifier: GPL-3.0-or-later */
/* butenin.c -- the variation-of-parameters solution (17)-(53).
 * Symbols as in the paper: k = eps/(1+eps), el = eps_l, e3 = eps3,
 * e4 = eps4, b1 = beta1, b2 = beta2, w = Dalpha/Dtheta, Om = 2pi/Dtheta.
 * Errata applied (paper-notes, "Equation errata"): (25)/(32) use
 * (J02 - J01 + k); (31) D14, D16, D18, D19 carry eps eps_l, D15 is
 * -eps eps_l^2 eps3 2pi Dalpha/Dtheta^2, D26 has beta1; (32) has eps_l (not
 * eps_l^2) in k eps_l sin(alpha) alpha' psi~'; (33) reads
 * sin(alpha)(2psi~' + alpha' psi~' + psi~'^2); (43) has omega_p in the
 * denominator of alpha_v; (50) gamma'_v has no stray "+ alpha_v C22".
 *
 * --model derived (issue 11 section 3): the same method on the Lagrange
 * equations of the stated model (stated.h), which differ from (12)-(15) in
 * three terms only (derive/README.md; our own SymPy derivation agrees):
 *   - the psi-u inertia coupling depends on alpha:
 *       C12(alpha) = (eps eps_l/2){beta1 cos(alpha)/(1+eps) + eps_l eps4},
 *       C21(alpha) = beta1 cos(alpha)/(1+eps) + eps_l eps4,
 *     taken at the slew average of cos(alpha) (19) as C11 is (the deviation
 *     (C12(alpha) - C12) u'' is dropped like (C11(alpha) - C11) psi~''),
 *     at cos(alpha_f) after the slew (C12*, C21*);
 *   - (12)'s u' term is -(eps eps_l/(1+eps)) beta1 sin(alpha) u'(1 + psi' +
 *     alpha') (the paper: alpha'/2), so f has (1 + alpha' + psi~');
 *   - (13) has no beta1 sin(alpha) alpha'(1 + psi')/(1+eps), so D24 =
 *     -(3/2) beta1/(1+eps), D28 = D29 = 0 and g has no alpha' psi~' term.
 * beta1, beta2 are the computed integrals of the mode (modes.h), as in the
 * derived numerics, not the printed 0.7830, 0.5688.
 *
 * --model consistent (issue 27): the same method on the consistent model
 * (stated.h).  Its equations linear in psi~, u are the derived ones except
 * for C24: the O(u^2) energy the derived model drops (the u^2 terms of T and
 * V, and the foreshortening) adds to the u equation, scaled as (13), the
 * stiffness (c = 1/2, mu = eps/(1+eps), nu = 1 - mu, W = 1 + alpha', phi =
 * psi0 + alpha)
 *   dC24 = (el/2)(1 - mu beta1^2)(-W^2 + (3/2) cos 2phi - 1/2)
 *        + (1/2)[3 nu F1 cos phi cos psi0 + el Q2 (W^2 - 1 + 3 cos^2 phi)],
 * F1 = fore1, Q2 = fore2 - mu fore1/2 of the mode (modes.h): the centrifugal
 * softening and gravity gradient of `full` and the centrifugal and
 * gravity-gradient tension of the foreshortened beam.  During the slew it is
 * taken at the slew means, as C13.. are: cos 2phi and cos phi cos psi0 by
 * (27)'s A, B, W^2 by the mean of (1 + alpha'(28))^2 = 1 + 2w + (3/2)w^2; after
 * it at alpha_f, W = 1 (stiffening()).  Its deviation from the mean times u
 * is dropped as (C11(alpha) - C11) psi~'' is; the terms of f, g are the
 * derived model's.  The psi equation and the u equation's forcing have no
 * term linear in psi~, u or free of them that differs (the foreshortening is
 * O(u^2) in the Lagrangian, P and Q of stated.h), so psi0, C11..C23 and
 * (30)-(31) are the derived model's.  tests/test_consistent.c checks C24*
 * against the model's own linearisation (model.h sv_eqs_linearise). */
#include "butenin.h"
#include "model/modes.h"
#include "model/slew.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <string.h>

/* ---------- the closed forms (butenin.h) ---------- */

static const sv_closed_terms closed_terms[] = {
    {SV_EOM_PAPER, 0, 0, 0, NULL},
    {SV_EOM_DERIVED, 1, 0, 0,
     "(model: derived -- the Lagrange equations of the stated model; C12, C21 with cos(alpha), "
     "D24 = -1.5 beta1/(1+eps), D28 = D29 = 0)"},
    /* issue 27 */
    {SV_EOM_CONSISTENT, 1, 1, 1,
     "(model: consistent -- the derived terms (C12, C21 with cos(alpha), D24 = -1.5 beta1/(1+eps), "
     "D28 = D29 = 0) and C24 with the linear u terms of the u^2 energy and the foreshortening)"},
};

const sv_closed_terms *sv_closed_terms_of(sv_eom_kind kind)
{
    for (size_t i = 0; i < sizeof closed_terms / sizeof closed_terms[0]; i++)
        if (closed_terms[i].kind == kind)
            return &closed_terms[i];
    return NULL;
}

/* the closed form takes the stated model's terms */
static int cf_stated(sv_eom_kind model)
{
    const sv_closed_terms *r = sv_closed_terms_of(model);
    return r && r->stated;
}

/* ---------- (17) and the C matrices (22), (27), (35)-(37) ---------- */

/* dC24 of the consistent model (the comment at the top): mean (during) or
   at alpha_f (after) of the stiffness its O(u^2) energy adds; A, B of (27),
   cbar the mean of cos(alpha) */
static double stiffening(const sv_case *c, const sv_consts *K, int after, double A, double B, double cbar)
{
    const double mu = K->k, nu = 1 - mu, el = c->eps_l, b1 = K->beta1_mass;
    const double q2 = K->fore2 - mu * K->fore1 / 2;
    const double w = c->dalpha / c->dtheta;
    const double W2 = after ? 1.0 : 1 + 2 * w + 1.5 * w * w;  /* mean of (1 + alpha')^2, (28) */
    const double cc = (A + cbar) / 2, c2 = (1 + B) / 2;       /* cos phi cos psi0, cos^2 phi */
    return 0.5 * el * (1 - mu * b1 * b1) * (-W2 + 1.5 * B - 0.5)
         + 0.5 * (3 * nu * K->fore1 * cc + el * q2 * (W2 - 1 + 3 * c2));
}

static void coefficients(const sv_case *c, const sv_consts *K, int after, int derived, sv_linear *L)
{
    const double e = c->eps, el = c->eps_l, k = K->k, e3 = K->eps3, e4 = K->eps4;
    const double b1 = K->beta1, b2 = K->beta2, dJ = c->J02 - c->J01;
    sv_means av;
    sv_slew_means(c, after, &av);
    /* (17): tan 2psi0 = -num/den; atan2 picks the branch with C13 > 0 */
    double num = k * el * av.s + e * el * el * e3 * av.s2;
    double den = dJ + k * (1 + el * av.c) + e * el * el * e3 * av.c2;
    L->psi0 = 0.5 * atan2(-num, den);
    double A, B;
    sv_slew_phase_means(c, after, L->psi0, &A, &B);
    /* (22) / (35); the mass matrix takes beta1 as K->beta1_mass (params.h) */
    const double bm = K->beta1_mass;
    L->C11 = c->J03 + e * e3 * el * el + k * (1 + el * av.c);
    if (derived) {
        L->C21 = bm * av.c / (1 + e) + el * e4;
        L->C12 = e * el / 2 * L->C21;
    } else {
        L->C12 = e * el / 2 * (el * b2 + bm * (1 - e * el) / (1 + e));
        L->C21 = bm / (1 + e) + el * (b2 - k * bm);
    }
    L->C22 = 0.5 * el * (1 - k * bm * bm);
    /* (27) / (36)-(37) */
    L->C13 = 3 * ((dJ + k) * cos(2 * L->psi0) + k * el * A + e * el * el * e3 * B);
    L->C14 = 1.5 * (k * el * b1 * A + e * el * el * e4 * B);
    L->C23 = 3 * (b1 / (1 + e) * A + el * e4 * B);
    L->C24 = 0.5 * el * c->r_v * c->r_v;
    if (K->stiff)
        L->C24 += stiffening(c, K, after, A, B, av.c);
}

/* ---------- (41)-(43), (48) ---------- */


int sv_linear_modes(sv_linear *L, sv_error *err)
{
    L->detM = L->C11 * L->C22 - L->C12 * L->C21;
    double scale = fabs(L->C11 * L->C22) + fabs(L->C12 * L->C21);
    /* nearly singular: |det M| within sqrt(eps) of its terms, so that
       inverting M loses half the digits (and omega_v grows as det^-1/2) */
    if (!(fabs(L->detM) > GSL_SQRT_DBL_EPSILON * scale))
        return sv_fail(err, NULL, 0, "C11C22-C12C21", "mass matrix determinant vanishes (%.6g): singular or nearly so (%.3g of |C11 C22| + |C12 C21|, below sqrt(eps))",
                       L->detM, scale > 0 ? fabs(L->detM) / scale : 0.0);
    /* det(K - w^2 M) = detM w^4 - b w^2 + c0 = 0 */
    double b = L->C11 * L->C24 + L->C13 * L->C22 - L->C12 * L->C23 - L->C14 * L->C21;
    double c0 = L->C13 * L->C24 - L->C14 * L->C23;
    double disc = b * b - 4 * L->detM * c0;
    if (!(disc > 0))
        return sv_fail(err, NULL, 0, "discriminant", "of (41)-(42) is not positive (%.6g): no two distinct modes", disc);
    double x0, x1;
    int n = gsl_poly_solve_quadratic(L->detM, -b, c0, &x0, &x1);
    if (n != 2)
        return sv_fail(err, NULL, 0, "omega^2", "(41)-(42) have no two real roots");
    if (!(x0 > 0))
        return sv_fail(err, NULL, 0, "omega_p^2", "is %.6g <= 0: the pitch mode is not oscillatory (unstable equilibrium)", x0);
    L->omega_p = sqrt(x0);                                        /* (41) */
    L->omega_v = sqrt(x1);                                        /* (42) */
    double dp = L->C13 - x1 * L->C11, dv = L->C24 - x0 * L->C22;
    if (fabs(dp) < SV_SHAPE_DENOM_REL * (fabs(L->C13) + fabs(x1 * L->C11)) || fabs(dv) < SV_SHAPE_DENOM_REL * (fabs(L->C24) + fabs(x0 * L->C22)))
        return sv_fail(err, NULL, 0, "alpha_p/alpha_v", "(43) denominator vanishes (%.6g, %.6g)", dp, dv);
    L->alpha_p = -(L->C14 - x1 * L->C12) / dp;                    /* (43) */
    L->alpha_v = -(L->C23 - x0 * L->C21) / dv;                    /* (43), corrected */
    L->Delta = L->detM * (1 - L->alpha_p * L->alpha_v);           /* (48) */
    /* nearly dependent modes (issue 17.12: the limit was 1e-12, which no
       input reaches: the quadratic's own guards fire first, and at
       1 - alpha_p alpha_v = 1.8e-8 a constructed pair came out with omega_p^2
       50 % off and no error).  Measured: >= 0.99 on 6482 random spacecraft
       (sweep --random's generator, seeds 1-4, 2000 each) and on Cases 1-8;
       tests/test_degenerate.c builds the near-dependent pairs. */
    if (!(fabs(1 - L->alpha_p * L->alpha_v) > SV_MODES_INDEPENDENT))
        return sv_fail(err, NULL, 0, "1-alpha_p*alpha_v", "(48) is %.3g, within %g of 0: the two modes are not independent",
                       1 - L->alpha_p * L->alpha_v, SV_MODES_INDEPENDENT);
    return 0;
}

/* ---------- (44)-(45) ---------- */

double sv_forced_amplitudes(const sv_linear *L, sv_forcing *f)
{
    double w2 = f->omega * f->omega;
    double a = L->C13 - w2 * L->C11, b = L->C14 - w2 * L->C12;
    double c = L->C23 - w2 * L->C21, d = L->C24 - w2 * L->C22;
    f->Delta = a * d - b * c;
    f->A1 = (f->D1 * d - f->D2 * b) / f->Delta;   /* (44) */
    f->A2 = (a * f->D2 - c * f->D1) / f->Delta;   /* (45) */
    return fabs(f->Delta) / (fabs(a * d) + fabs(b * c));
}

/* ---------- (30)-(31) ---------- */

static void forcing_table(const sv_case *c, const sv_consts *K, double psi0, int derived, sv_forcing f[SV_NFORCE])
{
    const double e = c->eps, el = c->eps_l, k = K->k, e3 = K->eps3, e4 = K->eps4, b1 = K->beta1;
    const double w = c->dalpha / c->dtheta, Om = 2 * M_PI / c->dtheta, a0 = c->alpha0;
    const double kb = b1 / (1 + e), dJ = c->J02 - c->J01;
    const double pd = M_PI / c->dtheta;
    sv_forcing t[SV_NFORCE] = {
        /* i  omega        gamma              D1                                D2 */
        {3, 0.0,     2 * psi0,          -1.5 * (dJ + k),                  0.0,                    0, 0, 0},
        {4, w,       a0,                k * el * w * (1 + 0.75 * w),      -kb * (1.5 + w),        0, 0, 0},
        {5, Om,      0.0,               -e * el * el * e3 * Om * w,       -el * e4 * Om * w,      0, 0, 0},
        {6, w,       2 * psi0 + a0,     -1.5 * k * el,                    -1.5 * kb,              0, 0, 0},
        {7, 2 * w,   2 * (psi0 + a0),   -1.5 * e * el * el * e3,          -1.5 * el * e4,         0, 0, 0},
        {8, Om + w,  a0,                -0.5 * k * el * w * (1 + w + pd), 0.5 * kb * w,           0, 0, 0},
        {9, Om - w,  -a0,               0.5 * k * el * w * (1 + w - pd),  -0.5 * kb * w,          0, 0, 0},
    };
    if (derived) { /* no beta1 sin(alpha) alpha' in (13) */
        t[1].D2 = -1.5 * kb;
        t[5].D2 = t[6].D2 = 0.0;
    }
    memcpy(f, t, sizeof t);
}

/* ---------- the one evaluator of the closed forms (40), (51), (52) ---------- */

typedef struct {
    double p, dp, ddp, u, du, ddu; /* psi, psi', psi'', u, u', u'' */
} lin_state;

/* A free mode: amplitude A + dA theta, phase w theta + g. */
typedef struct {
    double A, dA, w, g;
} mode_term;

/* A closed form:
 *   psi = c_psi + P_p + alpha_p P_v + sum_i A1i sin(omega_i theta + gamma_i)
 *   u   = c_u + alpha_v P_p + P_v   + sum_i A2i sin(omega_i theta + gamma_i)
 *   P_m = (A_m + A'_m theta) sin(w_m theta + g_m).
 * (40): A' = 0, w = omega; (51): A', w = omega + gamma' of (50); (52): no
 * forcing, constants psi0* + A13*, A23*.  c_psi = 0 gives psi~. */
typedef struct {
    const sv_linear *L;     /* alpha_p, alpha_v */
    double c_psi, c_u;
    mode_term m[2];         /* pitch, vibration */
    const sv_forcing *f;    /* SV_NFORCE forced terms, or NULL */
    const sv_after *tor;    /* (52)'s forced torus terms (nt of them), or NULL */
} closed_form;

/* the phase of free mode k at theta */
static double form_phase(const closed_form *F, int k, double th)
{
    return F->m[k].w * th + F->m[k].g;
}

/* form_eval with the sine and cosine of each free mode's phase given
   (sn[k], cs[k] of form_phase(F, k, th)): the one place the closed form is
   put together; form_eval and the phase averages' f*, g* call it. */
static void form_eval_sc(const closed_form *F, double th, int velocity, const double sn[2], const double cs[2],
                         lin_state *x)
{
    const sv_linear *L = F->L;
    double P[2], dP[2], ddP[2];
    for (int k = 0; k < 2; k++) {
        const mode_term *m = &F->m[k];
        double A = m->dA * th + m->A;
        double w = velocity ? (k ? L->omega_v : L->omega_p) : m->w;
        P[k] = A * sn[k];
        dP[k] = velocity ? A * w * cs[k] : m->dA * sn[k] + A * w * cs[k];
        ddP[k] = velocity ? -(A * w * w * sn[k]) : 2 * m->dA * w * cs[k] - A * w * w * sn[k];
    }
    x->p = F->c_psi + P[0] + L->alpha_p * P[1];
    x->dp = dP[0] + L->alpha_p * dP[1];
    x->ddp = ddP[0] + L->alpha_p * ddP[1];
    x->u = F->c_u + L->alpha_v * P[0] + P[1];
    x->du = L->alpha_v * dP[0] + dP[1];
    x->ddu = L->alpha_v * ddP[0] + ddP[1];
    if (F->tor)
        for (int t = 0; t < F->tor->nt; t++) {
            const sv_after *A = F->tor;
            const double w = A->tw[t], pp = w * th + A->tg[0][t], pu = w * th + A->tg[1][t];
            const double sp = sin(pp), sq = sin(pu), cp = cos(pp), cq = cos(pu);
            x->p += A->ta[0][t] * sp;  x->dp += A->ta[0][t] * w * cp;  x->ddp -= A->ta[0][t] * w * w * sp;
            x->u += A->ta[1][t] * sq;  x->du += A->ta[1][t] * w * cq;  x->ddu -= A->ta[1][t] * w * w * sq;
        }
    if (!F->f)
        return;
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &F->f[i];
        double ph = f->omega * th + f->gamma, sn = sin(ph), cs = cos(ph), w = f->omega;
        x->p += f->A1 * sn;  x->dp += f->A1 * w * cs;  x->ddp -= f->A1 * w * w * sn;
        x->u += f->A2 * sn;  x->du += f->A2 * w * cs;  x->ddu -= f->A2 * w * w * sn;
    }
}

/* The closed form and its theta-derivatives at theta.  velocity = 1:
 * Butenin's velocity form (A' and gamma' frozen: the derivatives of the
 * free modes with the linear omega_p, omega_v of L); else the full
 * derivatives. */
static void form_eval(const closed_form *F, double th, int velocity, lin_state *x)
{
    double sn[2], cs[2];
    for (int k = 0; k < 2; k++) {
        const double tau = form_phase(F, k, th);
        sn[k] = sin(tau);
        cs[k] = cos(tau);
    }
    form_eval_sc(F, th, velocity, sn, cs, x);
}

/* During the slew: (51) (corrected = 1) or (40) (corrected = 0), psi~ (c_psi
 * = 0) or the total pitch (c_psi = psi0). */
static closed_form form_during(const sv_during *d, int corrected, double c_psi)
{
    const sv_linear *L = &d->lin;
    double dAp = corrected ? d->dA_p : 0, dgp = corrected ? d->dgamma_p : 0;
    double dAv = corrected ? d->dA_v : 0, dgv = corrected ? d->dgamma_v : 0;
    closed_form F = {L, c_psi, 0.0,
                     {{d->A_p0, dAp, L->omega_p + dgp, d->gamma_p0}, {d->A_v0, dAv, L->omega_v + dgv, d->gamma_v0}},
                     d->f, NULL};
    return F;
}

/* After the slew: (52) in absolute theta. */
static closed_form form_after(const sv_after *A)
{
    const sv_linear *L = &A->lin;
    closed_form F = {L, L->psi0 + A->A13, A->A23,
                     {{A->A_p, 0.0, L->omega_p + A->dgamma_p, A->gamma_p}, {A->A_v, 0.0, L->omega_v + A->dgamma_v, A->gamma_v}},
                     NULL, A->nt > 0 ? A : NULL};
    return F;
}

/* Invert (40) at one theta: given the free part x = psi~ - forced, y = u -
 * forced and their velocities, find A_p, tau_p, A_v, tau_v (velocity form). */
static int invert_modes(const sv_linear *L, double x, double y, double xd, double yd,
                        double *Ap, double *taup, double *Av, double *tauv, sv_error *err)
{
    double det = 1 - L->alpha_p * L->alpha_v;
    if (!(fabs(det) > SV_MODES_INDEPENDENT))
        return sv_fail(err, NULL, 0, "1-alpha_p*alpha_v", "vanishes (%.6g)", det);
    double Sp = (x - L->alpha_p * y) / det, Sv = (y - L->alpha_v * x) / det;
    double Cp = (xd - L->alpha_p * yd) / det / L->omega_p, Cv = (yd - L->alpha_v * xd) / det / L->omega_v;
    *Ap = hypot(Sp, Cp);
    *Av = hypot(Sv, Cv);
    *taup = (*Ap > 0) ? atan2(Sp, Cp) : 0.0;
    *tauv = (*Av > 0) ? atan2(Sv, Cv) : 0.0;
    return 0;
}

int sv_initial_amplitudes(const sv_linear *L, const sv_forcing f[SV_NFORCE], const sv_case *c,
                          double *Ap, double *gp, double *Av, double *gv, sv_error *err)
{
    closed_form F = {L, 0.0, 0.0, {{0, 0, 0, 0}, {0, 0, 0, 0}}, f, NULL}; /* the forced part alone */
    lin_state fz;
    form_eval(&F, 0.0, 1, &fz);
    return invert_modes(L, c->psi_init - L->psi0 - fz.p, c->u_init - fz.u, c->dpsi_init - fz.dp,
                        c->du_init - fz.du, Ap, gp, Av, gv, err);
}

/* ---------- f, g (32)-(33) ---------- */

static void fg_eval(const sv_case *c, const sv_consts *K, double psi0, int derived, double a, double da, double dda,
                    const lin_state *x, double *f, double *g)
{
    const double du_a = derived ? da : da / 2; /* alpha' in the u' term of (12) */
    const double dp_a = derived ? 0.0 : da;    /* alpha' psi~' in (13) */
    const double e = c->eps, el = c->eps_l, k = K->k, e3 = K->eps3, e4 = K->eps4, b1 = K->beta1;
    const double dJ = c->J02 - c->J01, kb = b1 / (1 + e);
    const double s = sin(a), co = cos(a);
    const double s1 = sin(2 * psi0 + a), c1 = cos(2 * psi0 + a), sA = sin(2 * psi0 + 2 * a), cA = cos(2 * psi0 + 2 * a);
    const double p = x->p, dp = x->dp, ddp = x->ddp, u = x->u, du = x->du;
    double V = k * el * b1 * s1 + e * el * el * e4 * sA;
    double S0 = dJ * sin(2 * psi0) + k * sin(2 * psi0) + k * el * s1 + e * el * el * e3 * sA;
    double U = k * el * b1 * c1 + e * el * el * e4 * cA;
    double W = (dJ + k) * cos(2 * psi0) + k * el * c1 + e * el * el * e3 * cA;
    /* (32) */
    *f = 3 * V * p * u + 3 * S0 * p * p + 3 * U * p * p * u + 2 * W * p * p * p
       + k * el * s * da * dp
       + k * el * b1 * ((1 + da / 2) * co * da + 0.5 * s * dda + s * ddp) * u
       + k * el * b1 * (1 + du_a + dp) * s * du
       + k * el * b1 * co * da * dp * u;
    /* (33) */
    double S2 = kb * s1 + el * e4 * sA, W2 = kb * c1 + el * e4 * cA;
    *g = 3 * S2 * p * p + 2 * W2 * p * p * p - kb * s * (2 * dp + dp_a * dp + dp * dp);
}

void sv_fg_at(const sv_solution *s, double th, const double x[5], double *f, double *g)
{
    lin_state st = {x[0], x[1], x[2], x[3], x[4], 0};
    sv_slew_state sl;
    sv_slew_eval(&s->c, th, &sl);
    fg_eval(&s->c, &s->k, s->d.lin.psi0, cf_stated(s->opts.model), sv_slew_alpha_linear(&s->c, th), sl.da, sl.dda, &st, f, g);
}

void sv_fg_during(const sv_solution *s, double th, double *f, double *g)
{
    const sv_during *d = &s->d;
    closed_form F = form_during(d, 0, 0.0);     /* psi~ of (40) */
    lin_state x;
    form_eval(&F, th, 1, &x);
    sv_slew_state st;
    sv_slew_eval(&s->c, th, &st);
    /* alpha linearised as in (29); alpha', alpha'' from (28) */
    fg_eval(&s->c, &s->k, d->lin.psi0, cf_stated(s->opts.model), sv_slew_alpha_linear(&s->c, th), st.da, st.dda, &x, f, g);
}

/* ---------- (49): averages over the slew by GSL quadrature ---------- */

/* The integrand f, g (32)-(33) on (40) is a trigonometric polynomial in
 * theta: f, g are at most cubic in psi~, u, whose components have the
 * frequencies omega_p, omega_v, |omega_i|, times sin, cos of alpha (w, 2w)
 * and the slew rates (2pi/Dtheta), times sin, cos of one free phase.  Its
 * fastest component is below W = 4 max(omega_p, omega_v, |omega_i|) +
 * 2|w| + 2 (2pi/Dtheta).  The averages are taken with GSL's 20-point
 * Gauss-Legendre rule on panels of at most one period 2pi/W: for e^{iWx} on
 * a panel of length h the rule's error is about (hW/2)^40 (20!)^4 /
 * ((40!)^3 41) < 1e-50, so the sum is exact to round-off however many
 * periods the slew holds (a stiff beam, r_v up to 1e4, has thousands; an
 * adaptive rule (QAG) stalls there on round-off).  The eight averages share
 * the nodes, so f, g are evaluated once per node.  The improved residual
 * (improved.h) is smooth, not polynomial, with the same frequencies: the
 * same panels resolve it. */
enum { NGL = 20 };

static double fastest_component(const sv_solution *s)
{
    const sv_during *d = &s->d;
    double wmax = fmax(d->lin.omega_p, d->lin.omega_v);
    for (int i = 0; i < SV_NFORCE; i++)
        wmax = fmax(wmax, fabs(d->f[i].omega));
    return 4 * wmax + 2 * fabs(s->c.dalpha / s->c.dtheta) + 4 * M_PI / s->c.dtheta;
}

int sv_slew_averages(const sv_solution *s, sv_fg_fn fg, double F[4], double G[4], sv_error *err)
{
    const sv_during *d = &s->d;
    const double T = s->c.dtheta;
    double np = ceil(fastest_component(s) * T / (2 * M_PI));
    if (!(np >= 1 && np <= SV_QUAD_MAX_PANELS))
        return sv_fail(err, NULL, 0, "F", "quadrature of (49): %.6g panels of one period do not fit", np);
    gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(NGL);
    if (!tab)
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    double x[NGL], w[NGL];
    for (int i = 0; i < NGL; i++)
        gsl_integration_glfixed_point(0, 1, (size_t)i, &x[i], &w[i], tab);
    gsl_integration_glfixed_table_free(tab);
    long n = (long)np;
    double h = T / (double)n, sum[8] = {0};
    for (long k = 0; k < n; k++) {
        double part[8] = {0};
        for (int i = 0; i < NGL; i++) {
            double th = h * ((double)k + x[i]), f, g;
            fg(s, th, &f, &g);
            double t1 = d->lin.omega_p * th + d->gamma_p0, t2 = d->lin.omega_v * th + d->gamma_v0;
            double m[4] = {sin(t1), cos(t1), sin(t2), cos(t2)};
            for (int j = 0; j < 4; j++) {
                part[j] += w[i] * f * m[j];
                part[4 + j] += w[i] * g * m[j];
            }
        }
        for (int j = 0; j < 8; j++)
            sum[j] += part[j];
    }
    for (int j = 0; j < 8; j++) {
        double r = sum[j] / (double)n; /* the average: h sum / T */
        if (!gsl_finite(r))
            return sv_fail(err, NULL, 0, j < 4 ? "F" : "G", "quadrature of (49) is not finite");
        (j < 4 ? F : G)[j & 3] = r;
    }
    return 0;
}

/* ---------- (50) ---------- */

void sv_rates(const sv_linear *L, const double F[4], const double G[4], double Ap, double Av,
                  double *dAp, double *dgp, double *dAv, double *dgv)
{
    double P = L->C22 + L->alpha_p * L->C21, Q = L->C12 + L->alpha_p * L->C11;
    double R = L->C21 + L->alpha_v * L->C22, S = L->C11 + L->alpha_v * L->C12;
    *dAp = (P * F[1] - Q * G[1]) / (L->Delta * L->omega_p);
    *dgp = Ap > 0 ? -(P * F[0] - Q * G[0]) / (L->Delta * L->omega_p * Ap) : 0.0;
    *dAv = -(R * F[3] - S * G[3]) / (L->Delta * L->omega_v);
    *dgv = Av > 0 ? (R * F[2] - S * G[2]) / (L->Delta * L->omega_v * Av) : 0.0;
}

/* ---------- after the slew: phase averages of f*, g* (38)-(39) ---------- */

/* f*, g* (38)-(39) on (52): what does not depend on the free phases,
   computed once per phase average (the same expressions as per node) */
typedef struct {
    closed_form F;            /* (52) at theta = 0, the phases set per node */
    double V3, U3, W2x, kfs;  /* 3V, 3U, 2W, k el b1 sin(alpha_f) of (38) */
    double S23, W22, kbs;     /* 3 S2, 2 W2, kb sin(alpha_f) of (39) */
} fg_after_ctx;

static void fg_after_init(const sv_solution *s, const sv_after *A, fg_after_ctx *C)
{
    const sv_case *c = &s->c;
    const sv_consts *K = &s->k;
    const sv_linear *L = &A->lin;
    const double e = c->eps, el = c->eps_l, k = K->k, e3 = K->eps3, e4 = K->eps4, b1 = K->beta1;
    const double dJ = c->J02 - c->J01, kb = b1 / (1 + e), af = sv_alpha_f(c), ps = L->psi0;
    /* psi~ = psi - psi0*, u of (52); the free phases t1, t2 (m[].g) per node */
    closed_form F = {L, A->A13, A->A23, {{A->A_p, 0.0, L->omega_p, 0.0}, {A->A_v, 0.0, L->omega_v, 0.0}}, NULL, NULL};
    C->F = F;
    double s1 = sin(2 * ps + af), c1 = cos(2 * ps + af), sA = sin(2 * ps + 2 * af), cA = cos(2 * ps + 2 * af);
    double V = k * el * b1 * s1 + e * el * el * e4 * sA;
    double U = k * el * b1 * c1 + e * el * el * e4 * cA;
    double W = (dJ + k) * cos(2 * ps) + k * el * c1 + e * el * el * e3 * cA;
    C->V3 = 3 * V;
    C->U3 = 3 * U;
    C->W2x = 2 * W;
    C->kfs = k * el * b1 * sin(af);
    double S2 = kb * s1 + el * e4 * sA, W2 = kb * c1 + el * e4 * cA;
    C->S23 = 3 * S2;
    C->W22 = 2 * W2;
    C->kbs = kb * sin(af);
}

/* f*, g* at the free phases whose sin, cos are sn, cs (form_phase of C->F
   with m[].g = t1, t2 at theta = 0) */
static void fg_after(const fg_after_ctx *C, const double sn[2], const double cs[2], double *f, double *g)
{
    /* form_eval(&C->F, 0.0, 1, &x) with the sin, cos of its phases given
       (no forcing: C->F.f is NULL; u'' not used) */
    lin_state x;
    form_eval_sc(&C->F, 0.0, 1, sn, cs, &x);
    /* (38) */
    *f = C->V3 * x.p * x.u + C->U3 * x.p * x.p * x.u + C->W2x * x.p * x.p * x.p
       + C->kfs * (x.du + x.dp * x.du + x.ddp * x.u);
    /* (39) */
    *g = C->S23 * x.p * x.p + C->W22 * x.p * x.p * x.p - C->kbs * (2 * x.dp + x.dp * x.dp);
}

/* Averages over both free phases tau1, tau2 in [0, 2pi)^2 (the long-time
 * average for incommensurate omega_p, omega_v).  f*, g* are trigonometric
 * polynomials of degree <= 4 in each phase, so GSL's 32-point
 * Gauss-Legendre rule in each dimension (exact for algebraic degree 63) is
 * accurate to round-off.  The eight averages share the nodes, so f*, g* are
 * evaluated once per node (nodes and weights from
 * gsl_integration_glfixed_point). */
static int phase_averages_FG(const sv_solution *s, sv_after *A, sv_error *err)
{
    enum { NG = 32 };
    gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(NG);
    if (!tab)
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    double x[NG], w[NG], sum[8] = {0};
    for (int i = 0; i < NG; i++)
        gsl_integration_glfixed_point(0, 2 * M_PI, (size_t)i, &x[i], &w[i], tab);
    gsl_integration_glfixed_table_free(tab);
    /* sin, cos of each node, and of each free mode's phase there, computed
       as form_eval does (at theta = 0 the phase w 0 + x[i] is x[i] itself:
       the same call as sx[i], cx[i]) */
    fg_after_ctx C;
    fg_after_init(s, A, &C);
    double sx[NG], cx[NG], sp[2][NG], cp[2][NG];
    for (int i = 0; i < NG; i++) {
        sx[i] = sin(x[i]);
        cx[i] = cos(x[i]);
        for (int k = 0; k < 2; k++) {
            closed_form F = C.F;
            F.m[k].g = x[i];
            const double tau = form_phase(&F, k, 0.0);
            sp[k][i] = sin(tau);
            cp[k][i] = cos(tau);
        }
    }
    for (int j = 0; j < NG; j++) {
        double s2 = sx[j], c2 = cx[j];
        for (int i = 0; i < NG; i++) {
            double f, g, s1 = sx[i], c1 = cx[i], ww = w[i] * w[j];
            const double sn[2] = {sp[0][i], sp[1][j]}, cs[2] = {cp[0][i], cp[1][j]};
            fg_after(&C, sn, cs, &f, &g);
            double m[4] = {s1, c1, s2, c2};
            for (int k = 0; k < 4; k++) {
                sum[k] += ww * f * m[k];
                sum[4 + k] += ww * g * m[k];
            }
        }
    }
    for (int k = 0; k < 4; k++) {
        A->F[k] = sum[k] / (4 * M_PI * M_PI);
        A->G[k] = sum[4 + k] / (4 * M_PI * M_PI);
    }
    return 0;
}

/* ---------- after the slew, from a start state at Dtheta ---------- */

int sv_after_from_state(const sv_solution *s, const double st[4], int with_rates, sv_after *A, sv_error *err)
{
    const sv_case *c = &s->c;
    memset(A, 0, sizeof *A);
    coefficients(c, &s->k, 1, cf_stated(s->opts.model), &A->lin);
    if (sv_linear_modes(&A->lin, err))
        return -1;
    const sv_linear *L = &A->lin;
    const double e = c->eps, el = c->eps_l, e4 = s->k.eps4, b1 = s->k.beta1, af = sv_alpha_f(c);
    /* (37) */
    A->D23 = -1.5 * (b1 / (1 + e) * sin(2 * L->psi0 + af) + el * e4 * sin(2 * L->psi0 + 2 * af))
             - 3 * b1 / (2 * (1 + e)) * sin(af);
    /* (53) */
    double det = L->C13 * L->C24 - L->C23 * L->C14;
    if (!(fabs(det) > SV_STATIC_DET_REL * (fabs(L->C13 * L->C24) + fabs(L->C23 * L->C14))))
        return sv_fail(err, NULL, 0, "C13*C24-C23*C14", "determinant of (53) vanishes (%.6g)", det);
    A->A13 = -A->D23 * L->C14 / det;
    A->A23 = L->C13 * A->D23 / det;
    memcpy(A->start, st, sizeof A->start);
    double taup, tauv;
    if (invert_modes(L, st[0] - L->psi0 - A->A13, st[2] - A->A23, st[1], st[3], &A->A_p, &taup, &A->A_v, &tauv, err))
        return -1;
    if (with_rates) {
        if (phase_averages_FG(s, A, err))
            return -1;
        sv_rates(L, A->F, A->G, A->A_p, A->A_v, &A->dA_p, &A->dgamma_p, &A->dA_v, &A->dgamma_v);
    }
    /* absolute theta: tau(Dtheta) = (omega + gamma') Dtheta + gamma */
    A->gamma_p = remainder(taup - (L->omega_p + A->dgamma_p) * c->dtheta, 2 * M_PI);
    A->gamma_v = remainder(tauv - (L->omega_v + A->dgamma_v) * c->dtheta, 2 * M_PI);
    return 0;
}

/* ---------- finiteness of every coefficient ---------- */

static int lin_finite(const sv_linear *L)
{
    double v[] = {L->psi0, L->C11, L->C12, L->C13, L->C14, L->C21, L->C22, L->C23, L->C24,
                  L->detM, L->omega_p, L->omega_v, L->alpha_p, L->alpha_v, L->Delta};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!gsl_finite(v[i]))
            return 0;
    return 1;
}

static int after_finite(const sv_after *a)
{
    double v[] = {a->D23, a->A13, a->A23, a->start[0], a->start[1], a->start[2], a->start[3], a->A_p,
                  a->gamma_p, a->A_v, a->gamma_v, a->F[0], a->F[1], a->F[2], a->F[3], a->G[0], a->G[1],
                  a->G[2], a->G[3], a->dA_p, a->dA_v, a->dgamma_p, a->dgamma_v};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!gsl_finite(v[i]))
            return 0;
    return lin_finite(&a->lin);
}

int sv_solution_check_finite(const sv_solution *s, sv_error *err)
{
    const sv_during *d = &s->d;
    double v[] = {d->A_p0, d->gamma_p0, d->A_v0, d->gamma_v0, d->F[0], d->F[1], d->F[2], d->F[3], d->G[0],
                  d->G[1], d->G[2], d->G[3], d->dA_p, d->dgamma_p, d->dA_v, d->dgamma_v};
    int ok = lin_finite(&d->lin);
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        ok = ok && gsl_finite(v[i]);
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        ok = ok && gsl_finite(f->omega) && gsl_finite(f->gamma) && gsl_finite(f->D1) && gsl_finite(f->D2) &&
             gsl_finite(f->Delta) && gsl_finite(f->A1) && gsl_finite(f->A2);
    }
    if (!ok)
        return sv_fail(err, NULL, 0, "solution", "a during-slew coefficient is not finite");
    if (!after_finite(&s->a) || !after_finite(&s->a_lin))
        return sv_fail(err, NULL, 0, "solution", "an after-slew coefficient is not finite");
    return 0;
}

void sv_handover_state(const sv_solution *s, double st[4])
{
    const sv_during *d = &s->d;
    sv_closed_form(s, s->c.dtheta, st);
    if (s->opts.state == SV_STATE_VELOCITY) {
        closed_form F = form_during(d, 1, d->lin.psi0);
        lin_state x;
        form_eval(&F, s->c.dtheta, 1, &x);
        st[1] = x.dp;
        st[3] = x.du;
    }
}

/* ---------- the whole solution ---------- */

int sv_solve_consts(const sv_case *c, sv_eom_kind model, sv_consts *k, sv_error *err)
{
    sv_consts_init(c, k);
    const sv_closed_terms *r = sv_closed_terms_of(model);
    if (!r || !r->stated)
        return 0;
    sv_modes m;
    if (sv_modes_init(&m, 1, err))
        return -1;
    k->beta1 = k->beta1_mass = m.beta1[0]; /* the stated model's own mode integrals */
    k->beta2 = m.beta2[0];
    k->eps4 = k->beta2 - c->eps * k->beta1 / (2.0 * (1.0 + c->eps));
    if (r->stiff) {
        k->stiff = 1;
        k->fore1 = m.fore1[0][0];
        k->fore2 = m.fore2[0][0];
    }
    return 0;
}

int sv_solve(const sv_case *c, const sv_solve_opts *o, sv_solution *s, sv_error *err)
{
    memset(s, 0, sizeof *s);
    const sv_closed_terms *row = sv_closed_terms_of(o ? o->model : SV_EOM_PAPER);
    if (!row)
        return sv_fail(err, NULL, 0, "--model", "the closed form is built on the model of (12)-(15): paper, derived or "
                       "consistent");
    s->c = *c;
    if (o)
        s->opts = *o;
    const int derived = row->stated;
    if (sv_solve_consts(c, s->opts.model, &s->k, err))
        return -1;
    sv_during *d = &s->d;
    coefficients(c, &s->k, 0, derived, &d->lin);        /* (17)-(19), (22), (27) */
    if (sv_linear_modes(&d->lin, err))                  /* (41)-(43) */
        return -1;
    forcing_table(c, &s->k, d->lin.psi0, derived, d->f); /* (30)-(31) */
    for (int i = 0; i < SV_NFORCE; i++) {
        double rel = sv_forced_amplitudes(&d->lin, &d->f[i]);   /* (44)-(45) */
        const sv_forcing *f = &d->f[i];
        if (!(rel > SV_RESONANCE_REL) || !gsl_finite(f->A1) || !gsl_finite(f->A2))
            return sv_fail(err, NULL, 0, "Delta_i", "resonance: Delta_%d = %.6g of (44)-(45) vanishes (omega_%d = %.6g, omega_p = %.6g, omega_v = %.6g)",
                           f->i, f->Delta, f->i, f->omega, d->lin.omega_p, d->lin.omega_v);
    }
    /* initial amplitudes and phases: invert (40) at theta = 0 */
    if (sv_initial_amplitudes(&d->lin, d->f, c, &d->A_p0, &d->gamma_p0, &d->A_v0, &d->gamma_v0, err))
        return -1;
    if (sv_slew_averages(s, sv_fg_during, s->d.F, s->d.G, err))                       /* (49) */
        return -1;
    sv_rates(&d->lin, d->F, d->G, d->A_p0, d->A_v0, &d->dA_p, &d->dgamma_p, &d->dA_v, &d->dgamma_v); /* (50) */
    return sv_solve_after(s, err);
}

int sv_solve_after(sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    s->sf.on = 0; /* sv_improve sets it again */
    /* the state of (51) at theta = Dtheta starts (52) */
    double st[4], stl[4];
    sv_handover_state(s, st);
    sv_linear_form(s, c->dtheta, stl);
    if (sv_after_from_state(s, st, 1, &s->a, err))
        return -1;
    if (sv_after_from_state(s, stl, 0, &s->a_lin, err))
        return -1;
    return sv_solution_check_finite(s, err);
}

/* ---------- evaluation of the closed forms ---------- */

static void state4(const lin_state *x, double y[4])
{
    y[0] = x->p; y[1] = x->dp; y[2] = x->u; y[3] = x->du;
}

void sv_closed_form(const sv_solution *s, double th, double y[4])
{
    if (s->sf.on && th <= s->c.dtheta) {
        sv_slowform_eval(&s->sf, th, y, NULL);
        return;
    }
    closed_form F = th <= s->c.dtheta ? form_during(&s->d, 1, s->d.lin.psi0) : form_after(&s->a);
    lin_state x;
    form_eval(&F, th, 0, &x);
    state4(&x, y);
}

void sv_closed_form_acc(const sv_solution *s, double th, double acc[2])
{
    if (s->sf.on && th <= s->c.dtheta) {
        double y[4];
        sv_slowform_eval(&s->sf, th, y, acc);
        return;
    }
    closed_form F = th <= s->c.dtheta ? form_during(&s->d, 1, s->d.lin.psi0) : form_after(&s->a);
    lin_state x;
    form_eval(&F, th, 0, &x);
    acc[0] = x.ddp;
    acc[1] = x.ddu;
}

void sv_after_form(const sv_after *A, double th, double y[4])
{
    closed_form F = form_after(A);
    lin_state x;
    form_eval(&F, th, 0, &x);
    state4(&x, y);
}

void sv_closed_form_jump(const sv_solution *s, double jump[4])
{
    double l[4], r[4];
    sv_closed_form(s, s->c.dtheta, l);
    sv_after_form(&s->a, s->c.dtheta, r);
    for (int k = 0; k < 4; k++)
        jump[k] = r[k] - l[k];
}

void sv_linear_form(const sv_solution *s, double th, double y[4])
{
    closed_form F = th <= s->c.dtheta ? form_during(&s->d, 0, s->d.lin.psi0) : form_after(&s->a_lin);
    lin_state x;
    form_eval(&F, th, 0, &x);
    state4(&x, y);
}

double sv_const_psi_during(const sv_solution *s)
{
    return s->d.lin.psi0 + s->d.f[0].A1 * sin(s->d.f[0].gamma);
}

double sv_const_u_during(const sv_solution *s)
{
    return s->d.f[0].A2 * sin(s->d.f[0].gamma);
}
