/* SPDX-License-Identifier: GPL-3.0-or-later */
/* afterslew.c -- the improved form's building blocks (see afterslew.h). */
#include "afterslew.h"
#include "numerics/exact.h"
#include "model/slew.h"
#include "improved_torus.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static void residual(const sv_solution *s, double th, int alpha_linear, double *f, double *g)
{
    const sv_linear *L = &s->d.lin;
    double y[4];
    sv_linear_form(s, th, y);
    /* y'' of (40) from C y'' = sum D sin - K y~ (the linear (23)-(26)) */
    double r1 = -L->C13 * (y[0] - L->psi0) - L->C14 * y[2], r2 = -L->C23 * (y[0] - L->psi0) - L->C24 * y[2];
    for (int i = 0; i < SV_NFORCE; i++) {
        double sn = sin(s->d.f[i].omega * th + s->d.f[i].gamma);
        r1 += s->d.f[i].D1 * sn;
        r2 += s->d.f[i].D2 * sn;
    }
    double ddp = (L->C22 * r1 - L->C12 * r2) / L->detM, ddu = (L->C11 * r2 - L->C21 * r1) / L->detM;
    sv_exact m;
    sv_error e;
    sv_exact_init_model(&m, &s->c, s->opts.model, &e); /* cannot fail: sv_solve set up the same model */
    sv_slew_state sl;
    sv_slew_eval(&s->c, th, &sl);
    double M[2][2], R[2];
    sv_exact_parts(&m, alpha_linear ? sv_slew_alpha_linear(&s->c, th) : sl.a, sl.da, sl.dda, y, M, R);
    *f = -(M[0][0] * ddp + M[0][1] * ddu + R[0]);
    *g = -(M[1][0] * ddp + M[1][1] * ddu + R[1]);
}

void sv_residual_during(const sv_solution *s, double th, double *f, double *g)
{
    residual(s, th, 0, f, g);
}

static void residual_alpha29(const sv_solution *s, double th, double *f, double *g)
{
    residual(s, th, 1, f, g);
}

/* The linear gyroscopic terms of (38)-(39), f* = c1 u' + ..., g* = -c2 psi' + ...
 * (c1 = k eps_l beta1 sin alpha_f, c2 = 2 beta1 sin alpha_f/(1+eps)), drive each
 * mode at the other's frequency.  The forced displacement is small (order
 * c/omega_v) but its velocity is not (order c A): at the hand-over it must not
 * be read as free motion.  Returns the forced state at theta = Dtheta of the
 * amplitudes and phases of A. */
void sv_gyro_forced(const sv_solution *s, const sv_after *A, double x[4])
{
    const sv_linear *L = &A->lin;
    const double sa = sin(sv_alpha_f(&s->c)), th = s->c.dtheta;
    const double c1 = s->k.k * s->c.eps_l * s->k.beta1 * sa, c2 = 2 * s->k.beta1 / (1 + s->c.eps) * sa;
    const double P = L->C22 + L->alpha_p * L->C21, Q = L->C12 + L->alpha_p * L->C11;
    const double R = L->C21 + L->alpha_v * L->C22, S = L->C11 + L->alpha_v * L->C12;
    const double wp = L->omega_p, wv = L->omega_v;
    double tp = (wp + A->dgamma_p) * th + A->gamma_p, tv = (wv + A->dgamma_v) * th + A->gamma_v;
    /* pitch mode -> vibration coordinate q_v; vibration mode -> pitch coordinate q_p */
    double Fv = -(R * c1 * L->alpha_v + S * c2) * A->A_p * wp / L->Delta;
    double Fp = (P * c1 + Q * c2 * L->alpha_p) * A->A_v * wv / L->Delta;
    double qv = Fv / (wv * wv - wp * wp) * cos(tp), dqv = -Fv * wp / (wv * wv - wp * wp) * sin(tp);
    double qp = Fp / (wp * wp - wv * wv) * cos(tv), dqp = -Fp * wv / (wp * wp - wv * wv) * sin(tv);
    /* the same mechanism one order up: f* also carries c1 (psi' u)', whose fast
       part (frequencies 2 omega_v, omega_v +- omega_p) the slow pitch mode feels
       as a velocity P c1 (psi' u)_fast / Delta */
    double dpsi = A->A_p * wp * cos(tp) + L->alpha_p * A->A_v * wv * cos(tv);
    double u = L->alpha_v * A->A_p * sin(tp) + A->A_v * sin(tv) + A->A23;
    double slow = L->alpha_v * A->A_p * A->A_p * wp * cos(tp) * sin(tp) + A->A23 * A->A_p * wp * cos(tp);
    dqp += P * c1 / L->Delta * (dpsi * u - slow);
    x[0] = qp + L->alpha_p * qv;
    x[1] = dqp + L->alpha_p * dqv;
    x[2] = L->alpha_v * qp + qv;
    x[3] = L->alpha_v * dqp + dqv;
}

/* One pass of the hand-over map (improved.h): (52) read off the free state
   fr.  With the torus of s->sf (sf.torus_ok) the rates and constants are the
   torus's instead of the first-order phase averages of (38)-(39) and the
   constants of (53): gamma'_m = Omega_m - omega_m of (41)-(42); the
   amplitudes and phases read about the torus's mean state (the mean offset
   of the quadratic terms, second order), which becomes the constant of (52):
   shift = mean state - (psi0* + A13*, A23* of (53)). */
int sv_improved_after_pass(const sv_solution *s, const double fr[4], sv_after *A, sv_error *err)
{
    const sv_slowform *F = &s->sf;
    /* with the torus only the constants of (53) of this first reading are
       used (the second starts afresh): no phase averages for it */
    if (sv_after_from_state(s, fr, !F->torus_ok, A, err))
        return -1;
    if (!F->torus_ok)
        return 0;
    const double shift[2] = {F->torus_center[0] - (A->lin.psi0 + A->A13), F->torus_center[1] - A->A23};
    /* the amplitudes read with the frequencies (52) runs at: the state's
       modal velocities v_m = A_m Omega_m cos tau_m, and sv_after_from_state
       divides by omega_m of (41)-(42) (Butenin's velocity form), so each is
       scaled by omega_m / Omega_m first.  Read with omega_m, the pitch
       amplitude was off by up to (Omega_p/omega_p - 1) = 4e-3 (Case 2), and
       the torus's Omega_p(A) with it by 1.5e-6 .. 2.6e-6 (issue 26 item 9). */
    const sv_linear *L = &A->lin;
    const double det = 1 - L->alpha_p * L->alpha_v;
    double vp = (fr[1] - L->alpha_p * fr[3]) / det, vv = (fr[3] - L->alpha_v * fr[1]) / det;
    vp *= L->omega_p / F->torus_omega[0];
    vv *= L->omega_v / F->torus_omega[1];
    const double rd[4] = {fr[0] - shift[0], vp + L->alpha_p * vv, fr[2] - shift[1], L->alpha_v * vp + vv};
    if (sv_after_from_state(s, rd, 1, A, err))
        return -1;
    const double T = s->c.dtheta, dgp = F->torus_omega[0] - A->lin.omega_p, dgv = F->torus_omega[1] - A->lin.omega_v;
    A->gamma_p = remainder(A->gamma_p + (A->dgamma_p - dgp) * T, 2 * M_PI);
    A->gamma_v = remainder(A->gamma_v + (A->dgamma_v - dgv) * T, 2 * M_PI);
    A->dgamma_p = dgp;
    A->dgamma_v = dgv;
    A->A13 += shift[0];
    A->A23 += shift[1];
    memcpy(A->start, fr, sizeof A->start);
    return 0;
}

/* (52) from the state st at Dtheta with the gyroscopically forced part
   removed (fixed point: the forced part depends on the free amplitudes).
   Iterated to the floating-point fixed point (a pass that changes nothing),
   and accepted when the last pass changed the free state by at most
   SV_GYRO_FP_TOL of the state's largest component (a cycle in the last
   bits); otherwise an error, never a silent result (issue 17.12: this was a
   count of 8 passes, and 3 passed every test).  Measured on Cases 1-8: each
   pass shrinks the change by a factor 80-3000 (Case 8 slowest: 1.2e-3,
   1.5e-5, 2.0e-7, ...); the fixed point in 6-8 passes.
   The torus (improved_torus.h) is solved again at the amplitudes of each
   pass while the change is above SV_TORUS_FREEZE of the state, then kept
   (its own iteration ends within rounding, which would otherwise keep the
   last bits cycling); where it does not converge, sf.torus_ok = 0 and the
   first-order rates of (38)-(39) stay. */
/* With a converged torus the forced part is the torus's: its Fourier terms
   other than the free ones (slowform.h sv_torus_shape: the gyroscopic terms
   at the other mode's frequency, the quadratic terms at the sums and
   differences and at twice the frequencies -- the foreshortening's pitch
   velocity at 2 omega_v is one) at the phases of (52) at Dtheta, and the
   difference of the free terms' shapes (the torus's Phi about the exact
   equilibrium, (52)'s alpha_p, alpha_v of (43)): (52) plus it is the torus
   at Dtheta. */
static void torus_forced_at(const sv_solution *s, const sv_after *A, double th, double x[4])
{
    const sv_torus_shape *T = &s->sf.torus_shape;
    const sv_linear *L = &A->lin;
    const double tau[2] = {(L->omega_p + A->dgamma_p) * th + A->gamma_p, (L->omega_v + A->dgamma_v) * th + A->gamma_v};
    const double amp[2] = {A->A_p, A->A_v}, w[2] = {L->omega_p + A->dgamma_p, L->omega_v + A->dgamma_v};
    const double own[2][2] = {{1, L->alpha_p}, {L->alpha_v, 1}}; /* (52): psi, u (rows) of each mode (columns) */
    sv_torus_shape_state(T, tau[0], tau[1], x);
    for (int m = 0; m < 2; m++) {
        const double q = amp[m] * sin(tau[m]), dq = amp[m] * w[m] * cos(tau[m]);
        for (int i = 0; i < 2; i++) {
            x[2 * i] += (T->phi[i][m] - own[i][m]) * q;
            x[2 * i + 1] += (T->phi[i][m] - own[i][m]) * dq;
        }
    }
}

void sv_torus_forced_at(const sv_solution *s, double th, double x[4])
{
    torus_forced_at(s, &s->a, th, x);
}

void sv_handover_forced(const sv_solution *s, const sv_after *A, double x[4])
{
    if (s->sf.torus_ok && s->sf.torus_shape.on)
        torus_forced_at(s, A, s->c.dtheta, x);
    else
        sv_gyro_forced(s, A, x);
}

#define SV_GYRO_FP_TOL 1e-14
#define SV_GYRO_FP_MAXIT 60
#define SV_TORUS_FREEZE 1e-10
int sv_improved_after(sv_solution *s, const double st[4], sv_error *err)
{
    sv_after *A = &s->a;
    sv_slowform *F = &s->sf;
    double free_st[4] = {st[0], st[1], st[2], st[3]}, x[4], scale = 0, change = HUGE_VAL;
    for (int k = 0; k < 4; k++)
        scale = fmax(scale, fabs(st[k]));
    sv_exact eq;
    if (sv_exact_init_model(&eq, &s->c, s->opts.model, err))
        return -1;
    F->torus_ok = 0;
    F->torus_passes = 0;
    F->torus_shape.on = 0;
    int frozen = 0; /* 1: the torus is kept (converged, or given up: a pass where it did not converge) */
    for (int it = 0; it < SV_GYRO_FP_MAXIT && change != 0; it++) {
        if (sv_improved_after_pass(s, free_st, A, err))
            return -1;
        sv_handover_forced(s, A, x);
        change = 0;
        for (int k = 0; k < 4; k++) {
            change = fmax(change, fabs(st[k] - x[k] - free_st[k]));
            free_st[k] = st[k] - x[k];
        }
        if (!frozen) {
            frozen = change <= SV_TORUS_FREEZE * scale;
            const double amp[2] = {A->A_p, A->A_v}, old[4] = {F->torus_omega[0], F->torus_omega[1], F->torus_center[0], F->torus_center[1]};
            sv_torus_info info;
            sv_error te;
            /* rc < 0 (no exact equilibrium, singular shapes) as rc == 1: the
               torus is not used and the first-order rates of (38)-(39) stay */
            int rc = sv_torus_frequencies(&eq, &s->c, A->lin.psi0, amp, F->torus_omega, &info, &te);
            if (rc < 0 && sv_error_is_oom(&te)) { /* the one failure that is an error */
                *err = te;
                return -1;
            }
            if (rc < 0)
                memset(&info, 0, sizeof info);
            F->torus_ok = rc == 0;
            F->torus_first[0] = info.omega_first[0];
            F->torus_first[1] = info.omega_first[1];
            if (!F->torus_ok) {
                /* not at these amplitudes: the first-order rates for good
                   (switching between the two from pass to pass would not settle);
                   no passes of a torus that is not used */
                F->torus_passes = 0;
                frozen = 1;
                change = HUGE_VAL;
                continue;
            }
            F->torus_passes = info.passes;
            F->torus_shape = info.shape;
            F->torus_center[0] = info.center[0];
            F->torus_center[1] = info.center[1];
            change = fmax(change, fmax(fmax(fabs(old[0] - F->torus_omega[0]), fabs(old[1] - F->torus_omega[1])),
                                           fmax(fabs(old[2] - F->torus_center[0]), fabs(old[3] - F->torus_center[1]))));
        }
    }
    if (!(change <= SV_GYRO_FP_TOL * scale))
        return sv_fail(err, NULL, 0, "improved form",
                       "the hand-over fixed point (free state + forced part = the state at Dtheta) did not converge in %d "
                       "passes (last change %.3g of a state of size %.3g)",
                       SV_GYRO_FP_MAXIT, change, scale);
    memcpy(A->start, st, sizeof A->start);
    const sv_closed_terms *row = sv_closed_terms_of(s->opts.model);
    if (row && row->fast && F->torus_ok && F->torus_shape.on)
        sv_after_torus_terms(s, A);
    return 0;
}

/* The torus's forced part (torus_forced_at: its Fourier terms other than
   (52)'s free ones, and the difference of the mode shapes) as sines of
   theta: for each harmonic k = (k1, k2) of the half plane (k1 > 0, or k1 = 0
   and k2 > 0), frequency w_k = k1 Omega_p + k2 Omega_v, phase k1 gamma_p +
   k2 gamma_v of (52), and in coordinate i (psi, u)
     Re(Z e^{i (w_k theta + k1 gamma_p + k2 gamma_v)}),
     Z = sum_m Phi[i][m] (Q_m[k] + conj Q_m[-k]) (- i (Phi[i][m] - (52)'s shape) A_m at k = e_m),
   = |Z| sin(w_k theta + phase + arg Z + pi/2).  So (52) with them is the
   torus at every theta, not only at Dtheta. */
void sv_after_torus_terms(const sv_solution *s, sv_after *A)
{
    enum { K = SV_TORUS_K };
    const sv_torus_shape *T = &s->sf.torus_shape;
    const sv_linear *L = &A->lin;
    const double own[2][2] = {{1, L->alpha_p}, {L->alpha_v, 1}}, amp[2] = {A->A_p, A->A_v};
    const double w[2] = {L->omega_p + A->dgamma_p, L->omega_v + A->dgamma_v}, g[2] = {A->gamma_p, A->gamma_v};
    A->nt = 0;
    for (int k1 = 0; k1 <= K; k1++)
        for (int k2 = -K; k2 <= K; k2++) {
            if (k1 == 0 && k2 <= 0)
                continue;
            double zr[2] = {0, 0}, zi[2] = {0, 0};
            for (int m = 0; m < 2; m++) {
                const double qr = T->re[m][k1 + K][k2 + K] + T->re[m][K - k1][K - k2];
                const double qi = T->im[m][k1 + K][k2 + K] - T->im[m][K - k1][K - k2];
                const int em = (m == 0 && k1 == 1 && k2 == 0) || (m == 1 && k1 == 0 && k2 == 1);
                for (int i = 0; i < 2; i++) {
                    zr[i] += T->phi[i][m] * qr;
                    zi[i] += T->phi[i][m] * qi - (em ? (T->phi[i][m] - own[i][m]) * amp[m] : 0);
                }
            }
            if (zr[0] == 0 && zi[0] == 0 && zr[1] == 0 && zi[1] == 0)
                continue;
            const int t = A->nt++;
            /* a negative frequency (Omega_p - Omega_v) as a positive one:
               sin(w th + g) = sin(-w th + pi - g) */
            const double wk = k1 * w[0] + k2 * w[1], sg = wk < 0 ? -1 : 1;
            A->tw[t] = sg * wk;
            for (int i = 0; i < 2; i++) {
                const double g0 = k1 * g[0] + k2 * g[1] + atan2(zi[i], zr[i]) + M_PI / 2;
                A->ta[i][t] = hypot(zr[i], zi[i]);
                A->tg[i][t] = remainder(wk < 0 ? M_PI - g0 : g0, 2 * M_PI);
            }
        }
}

int sv_first_order_state(const sv_solution *s, sv_residual_kind kind, double st[4], sv_error *err)
{
    static const sv_fg_fn fn[] = {sv_fg_during, residual_alpha29, sv_residual_during};
    sv_solution *w = malloc(sizeof *w);
    if (!w)
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    *w = *s;
    sv_during *d = &w->d;
    if (sv_slew_averages(w, fn[kind], d->F, d->G, err)) {
        free(w);
        return -1;
    }
    /* first-order variation of parameters in Cartesian elements: with unit
       amplitude, sv_rates gives a' = <r cos tau>/omega and c = -<r sin tau>/omega,
       so q(Dtheta) = A sin T + Dtheta (a' sin T + c cos T) and
       q'(Dtheta)/omega = A cos T + Dtheta (a' cos T - c sin T), T = omega Dtheta + gamma:
       linear in the residual, whatever A.  The secant A', gamma' through that
       state give it in (51)'s layout (sv_handover_state reads it off). */
    double ap, cp, av, cv;
    sv_rates(&d->lin, d->F, d->G, 1.0, 1.0, &ap, &cp, &av, &cv);
    const double th = w->c.dtheta;
    double amp[2] = {d->A_p0, d->A_v0}, gam[2] = {d->gamma_p0, d->gamma_v0}, om[2] = {d->lin.omega_p, d->lin.omega_v};
    double a1[2] = {ap, av}, c1[2] = {cp, cv}, dA[2], dg[2];
    for (int m = 0; m < 2; m++) {
        double T = om[m] * th + gam[m];
        double q = amp[m] * sin(T) + th * (a1[m] * sin(T) + c1[m] * cos(T));
        double qd = amp[m] * cos(T) + th * (a1[m] * cos(T) - c1[m] * sin(T));
        double A1 = hypot(q, qd), tau = A1 > 0 ? atan2(q, qd) : T;
        dA[m] = (A1 - amp[m]) / th;
        dg[m] = remainder(tau - T, 2 * M_PI) / th;
    }
    d->dA_p = dA[0]; d->dgamma_p = dg[0]; d->dA_v = dA[1]; d->dgamma_v = dg[1];
    w->opts.state = SV_STATE_VELOCITY;
    sv_handover_state(w, st);
    free(w);
    return 0;
}
