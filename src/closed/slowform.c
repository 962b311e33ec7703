/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowform.c -- evaluation of the slowly varying frequency form (see slowform.h). */
#include "slowform.h"
#include <math.h>
#include <stddef.h>

void sv_poly_eval3(const double *c, int n, double x, double v[3])
{
    double p = 0, dp = 0, ddp = 0;
    for (int i = n - 1; i >= 0; i--) {
        ddp = ddp * x + 2 * dp;
        dp = dp * x + p;
        p = p * x + c[i];
    }
    v[0] = p;
    v[1] = dp;
    v[2] = ddp;
}

/* a polynomial in s and its first two theta-derivatives */
static void poly_theta(const double *c, int n, double th, double T, double v[3])
{
    sv_poly_eval3(c, n, th / T, v);
    v[1] /= T;
    v[2] /= T * T;
}

/* the fast terms of mode m (slowform.h nfd) added to q, q', q'' */
static void fast_add(const sv_slowform *F, int m, double th, double q[3])
{
    double pv[3];
    poly_theta(F->phi[1], F->nphi, th, F->T, pv);
    for (int h = 0; h < SV_SLOW_NH; h++) {
        const double j = F->fj[m][h], P = j * pv[0], dP = j * pv[1], ddP = j * pv[2];
        double B[3], D[3];
        poly_theta(F->fs[m][h], F->nfd, th, F->T, B);
        poly_theta(F->fc[m][h], F->nfd, th, F->T, D);
        const double sn = sin(P), cs = cos(P);
        const double Ec = B[0] * cs - D[0] * sn, dEc = B[1] * cs - D[1] * sn, E = B[0] * sn + D[0] * cs;
        q[0] += E;
        q[1] += B[1] * sn + D[1] * cs + dP * Ec;
        q[2] += B[2] * sn + D[2] * cs + 2 * dP * dEc + ddP * Ec - dP * dP * E;
    }
}

/* one free mode q_m and its two derivatives, and its basis (b may be NULL) */
static void mode_eval(const sv_slowform *F, int m, double th, double q[3], sv_slowform_basis *b)
{
    double ph[3], W[3], a[3], bb[3];
    poly_theta(F->phi[m], F->nphi, th, F->T, ph);
    poly_theta(F->w[m], F->nw, th, F->T, W);
    poly_theta(F->S[m], F->ne, th, F->T, a);
    poly_theta(F->C[m], F->ne, th, F->T, bb);
    double sn = sin(ph[0]), cs = cos(ph[0]);
    /* E = S sin phi + C cos phi */
    double E = a[0] * sn + bb[0] * cs, Ec = a[0] * cs - bb[0] * sn;
    double dE = a[1] * sn + bb[1] * cs + ph[1] * Ec;
    double ddE = a[2] * sn + bb[2] * cs + 2 * ph[1] * (a[1] * cs - bb[1] * sn) + ph[2] * Ec - ph[1] * ph[1] * E;
    q[0] = W[0] * E;
    q[1] = W[1] * E + W[0] * dE;
    q[2] = W[2] * E + 2 * W[1] * dE + W[0] * ddE;
    if (F->nfd > 0)
        fast_add(F, m, th, q);
    if (b) {
        for (int k = 0; k < 3; k++) {
            b->ph[k] = ph[k];
            b->W[k] = W[k];
        }
        b->sn = sn;
        b->cs = cs;
    }
}

void sv_slowform_mode(const sv_slowform *F, int m, double th, double q[3])
{
    mode_eval(F, m, th, q, NULL);
}

void sv_slowform_shapes(const sv_slowform *F, double th, double av[3], double ap[3])
{
    if (F->nsh > 0) {
        poly_theta(F->shp[0], F->nsh, th, F->T, av);
        poly_theta(F->shp[1], F->nsh, th, F->T, ap);
        return;
    }
    av[0] = F->alpha_v;
    ap[0] = F->alpha_p;
    av[1] = av[2] = ap[1] = ap[2] = 0;
}

void sv_slowform_to_modes(const sv_slowform *F, double th, const double e[2], const double de[2], double q[2],
                          double dq[2])
{
    double av[3], ap[3];
    sv_slowform_shapes(F, th, av, ap);
    const double det = 1 - ap[0] * av[0];
    double dx = de[0], dy = de[1];
    q[0] = (e[0] - ap[0] * e[1]) / det;
    q[1] = (e[1] - av[0] * e[0]) / det;
    /* x' = q_p' + alpha_p q_v' + alpha_p' q_v, y' = alpha_v q_p' + alpha_v' q_p + q_v' */
    dx -= ap[1] * q[1];
    dy -= av[1] * q[0];
    dq[0] = (dx - ap[0] * dy) / det;
    dq[1] = (dy - av[0] * dx) / det;
}

void sv_slowform_from_modes(const sv_slowform *F, double th, const double q[2], const double dq[2], double e[2],
                            double de[2])
{
    double av[3], ap[3];
    sv_slowform_shapes(F, th, av, ap);
    e[0] = q[0] + ap[0] * q[1];
    e[1] = av[0] * q[0] + q[1];
    de[0] = dq[0] + ap[0] * dq[1] + ap[1] * q[1];
    de[1] = av[0] * dq[0] + av[1] * q[0] + dq[1];
}

void sv_slowform_eval_ex(const sv_slowform *F, double th, double y[4], double acc[2], sv_slowform_basis b[2],
                         double av[3], double ap[3])
{
    double qp[3], qv[3];
    mode_eval(F, 0, th, qp, &b[0]);
    mode_eval(F, 1, th, qv, &b[1]);
    sv_slowform_shapes(F, th, av, ap);
    /* products: (a q)' = a q' + a' q, (a q)'' = a q'' + 2 a' q' + a'' q */
    double p[3] = {F->c_psi + qp[0] + ap[0] * qv[0], qp[1] + ap[0] * qv[1] + ap[1] * qv[0],
                   qp[2] + ap[0] * qv[2] + 2 * ap[1] * qv[1] + ap[2] * qv[0]};
    double u[3] = {F->c_u + av[0] * qp[0] + qv[0], av[0] * qp[1] + av[1] * qp[0] + qv[1],
                   av[0] * qp[2] + 2 * av[1] * qp[1] + av[2] * qp[0] + qv[2]};
    for (int i = 0; i < SV_SLOW_NF; i++) {
        double w = F->fw[i], ph = w * th + F->fg[i], sn = sin(ph), cs = cos(ph);
        p[0] += F->f1[i] * sn; p[1] += F->f1[i] * w * cs; p[2] -= F->f1[i] * w * w * sn;
        u[0] += F->f2[i] * sn; u[1] += F->f2[i] * w * cs; u[2] -= F->f2[i] * w * w * sn;
    }
    y[0] = p[0]; y[1] = p[1]; y[2] = u[0]; y[3] = u[1];
    if (acc) {
        acc[0] = p[2];
        acc[1] = u[2];
    }
}

void sv_slowform_eval(const sv_slowform *F, double th, double y[4], double acc[2])
{
    sv_slowform_basis b[2];
    double av[3], ap[3];
    sv_slowform_eval_ex(F, th, y, acc, b, av, ap);
}

void sv_torus_shape_state(const sv_torus_shape *T, double tp, double tv, double x[4])
{
    enum { K = SV_TORUS_K };
    double q[2] = {0, 0}, dq[2] = {0, 0};
    for (int m = 0; m < 2; m++)
        for (int k1 = -K; k1 <= K; k1++)
            for (int k2 = -K; k2 <= K; k2++) {
                const double re = T->re[m][k1 + K][k2 + K], im = T->im[m][k1 + K][k2 + K];
                if (re == 0 && im == 0)
                    continue;
                const double ph = k1 * tp + k2 * tv, w = k1 * T->omega[0] + k2 * T->omega[1];
                const double c = cos(ph), s = sin(ph);
                q[m] += re * c - im * s;       /* Re(Q e^{i ph}) */
                dq[m] += -w * (re * s + im * c); /* Re(i w Q e^{i ph}) */
            }
    x[0] = T->phi[0][0] * q[0] + T->phi[0][1] * q[1];
    x[1] = T->phi[0][0] * dq[0] + T->phi[0][1] * dq[1];
    x[2] = T->phi[1][0] * q[0] + T->phi[1][1] * q[1];
    x[3] = T->phi[1][0] * dq[0] + T->phi[1][1] * dq[1];
}
