/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowform.h -- the during-slew closed form with slowly varying frequencies
 * (issue 18), as data and its evaluation only.
 *
 * During the slew (0 <= theta <= Dtheta) the improved form is
 *   psi = c_psi + q_p + alpha_p(s) q_v + sum_i A1i sin(omega_i theta + gamma_i)
 *   u   = c_u + alpha_v(s) q_p + q_v   + sum_i A2i sin(omega_i theta + gamma_i)
 *   q_m = W_m(s) [S_m(s) sin phi_m(s) + C_m(s) cos phi_m(s)],   s = theta / Dtheta,
 * with polynomials in s:
 *   phi_m(theta) = int_0^theta omega_m(alpha(t)) dt   (phase; phi_m(0) = 0),
 *   W_m(theta)   = sqrt(N_m(0) / N_m(theta))          (WKB amplitude factor,
 *                  N_m = m_m omega_m, m_m the modal mass at alpha(theta)),
 *   alpha_p(s), alpha_v(s)                           (the mode shapes at alpha(theta)),
 * the free modes of the model's linear system at the current slew angle
 * (slowfreq.h builds the coefficients), and the Cartesian elements S_m, C_m
 * (the form is linear in them; their constant and linear coefficients make
 * the form meet the initial state and (52) at Dtheta).  The forced terms and constants are
 * those of (40) (the model's (30)-(31), (44)-(45)).
 *
 * Contract: pure evaluation of known functions; no equations of motion.
 * sv_slowform_eval returns psi, u and their first and second theta-
 * derivatives (full derivatives): y = {psi, psi', u, u'}, acc = {psi'', u''}
 * (acc may be NULL). */
#ifndef SV_SLOWFORM_H
#define SV_SLOWFORM_H

#define SV_SLOW_NF 7    /* forced terms, i = 3..9 */
#define SV_SLOW_NC 14   /* polynomial coefficients, s^0 .. s^13 */
#define SV_SLOW_PASSES 3 /* at most: Picard passes of the Green's function (slowfreq.h) */
#define SV_SLOW_NH 2     /* fast harmonics per mode (slowform.h nfd) */
#define SV_TORUS_K 3     /* harmonics of the torus's shape kept: |k1|, |k2| <= SV_TORUS_K */

/* The shape of the invariant torus after the slew (improved_torus.h): in the
 * free modes q = (q_p, q_v) of the exact linearisation (y = y_e + Phi q,
 * Phi's pitch column psi = 1, vibration column u = 1), the Fourier terms of
 *   q_m(tau_p, tau_v) = A_m sin tau_m + mean_m + sum_k Q_m[k] e^{i (k1 tau_p + k2 tau_v)}
 * other than the first harmonic of its own mode and the mean (those are
 * (52)'s free terms and constants): what the free modes force at the other
 * mode's frequency (the gyroscopic coupling), at the sums and differences
 * and at twice the frequencies (the quadratic terms: the foreshortening's
 * angular momentum at 2 omega_v, ...).  re, im [m][k1 + K][k2 + K]; on = 0: none. */
typedef struct {
    int on;
    double re[2][2 * SV_TORUS_K + 1][2 * SV_TORUS_K + 1], im[2][2 * SV_TORUS_K + 1][2 * SV_TORUS_K + 1];
    double phi[2][2];   /* Phi: psi, u (rows) of the pitch and vibration modes (columns) */
    double omega[2];    /* the torus frequencies Omega_p, Omega_v */
} sv_torus_shape;

/* That part of the state {psi, psi', u, u'} at the phases tau_p, tau_v. */
void sv_torus_shape_state(const sv_torus_shape *T, double tp, double tv, double x[4]);

typedef struct {
    int on;                              /* 1: the improved during-slew form is this */
    char off[240];                       /* --form improved and on = 0: why the slow form was not built
                                            (improved.h; validity.h's warning slow-form), else "" */
    double T;                            /* Dtheta: s = theta / T */
    int nphi, nw, ne;                    /* number of coefficients of phi_m, W_m, S_m and C_m */
    double c_psi, c_u;                   /* psi0 (the constants of (40)) and 0 */
    double alpha_p, alpha_v;             /* mode shapes (43) of the slew-mean system */
    double phi[2][SV_SLOW_NC];           /* phi_m = sum phi[m][k] s^k; pitch (0), vibration (1) */
    double w[2][SV_SLOW_NC];             /* W_m = sum w[m][k] s^k */
    double S[2][SV_SLOW_NC], C[2][SV_SLOW_NC]; /* S_m = sum S[m][k] s^k, C_m likewise */
    double fw[SV_SLOW_NF], fg[SV_SLOW_NF], f1[SV_SLOW_NF], f2[SV_SLOW_NF]; /* omega_i, gamma_i, A1i, A2i */
    /* the fast terms of each mode's correction (nfd > 0; the consistent
       model, slowfreq.h step 3): harmonics j = fj[m][h] of the vibration
       phase phi_v with polynomial amplitudes,
         q_m += sum_h fs[m][h](s) sin(j phi_v) + fc[m][h](s) cos(j phi_v),
       j = 1, 2 (pitch), 0, 2 (vibration; j = 0: fc alone): the basis for
       what the foreshortening's terms quadratic in the vibration (and the
       gyroscopic ones) force at those frequencies, fitted with the elements
       (slowfreq.c fit_nodes: the split between the two is the fit's) */
    int nfd;                             /* coefficients of each amplitude; 0: no fast terms */
    int fj[2][SV_SLOW_NH];
    double fs[2][SV_SLOW_NH][SV_SLOW_NC], fc[2][SV_SLOW_NH][SV_SLOW_NC];
    double shp[2][SV_SLOW_NC];           /* the mode shapes along the slew (nsh > 0): shp[0] = alpha_v(s)
                                            (u of the pitch mode), shp[1] = alpha_p(s) (psi of the vibration mode) */
    /* diagnostics (not part of the form): the frequencies at both ends,
       the largest fit error of omega_m and W_m, the residual quadrature */
    double omega0[2], omega1[2], fit_omega[2], fit_w[2], fit_e[2];
    int passes;                          /* Green's function passes kept (slowfreq.h) */
    int nsh;                             /* coefficients of shp; 0: the constants alpha_v, alpha_p */
    double correction[SV_SLOW_PASSES];   /* the largest correction of each pass kept */
    /* after the slew (improved.h, improved_torus.h): the torus frequencies
       and mean state that set the rates and constants of (52) */
    int torus_ok, torus_passes;
    double torus_omega[2], torus_center[2];
    double torus_first[2];               /* its first pass: the first-order phase average */
    sv_torus_shape torus_shape;          /* its forced terms, read off the hand-over state (afterslew.c) */
} sv_slowform;

/* Polynomial value and its first two derivatives at x (Horner). */
void sv_poly_eval3(const double *c, int n, double x, double v[3]);

/* One free mode q_m and its two derivatives. */
void sv_slowform_mode(const sv_slowform *F, int m, double theta, double q[3]);

/* The mode shapes at theta and their first two theta-derivatives:
   av = alpha_v(s) (u of the pitch mode), ap = alpha_p(s). */
void sv_slowform_shapes(const sv_slowform *F, double theta, double av[3], double ap[3]);

/* The state <-> modes conversion of the slow form at theta, the one used by
   the form (slowfreq.c) and by its error estimate (validity.c):
   e = (psi, u), de their theta-derivatives, e = Phi(s) q with Phi(s) =
   [1 alpha_p(s); alpha_v(s) 1], so de = Phi dq + Phi' q (the alpha' q
   terms).  Phi is invertible where (48) holds (det = 1 - alpha_p alpha_v). */
void sv_slowform_to_modes(const sv_slowform *F, double theta, const double e[2], const double de[2], double q[2],
                          double dq[2]);
void sv_slowform_from_modes(const sv_slowform *F, double theta, const double q[2], const double dq[2], double e[2],
                            double de[2]);

void sv_slowform_eval(const sv_slowform *F, double theta, double y[4], double acc[2]);

/* sv_slowform_eval with what it computes on the way, for a caller that needs
   it too (slowfreq.c's Green's function): per free mode its phase phi_m and
   WKB factor W_m (value and two theta-derivatives) and sin, cos of phi_m;
   the mode shapes av, ap as sv_slowform_shapes gives them.  The same values,
   bit for bit, as computing each again. */
typedef struct {
    double ph[3], W[3], sn, cs;
} sv_slowform_basis;
void sv_slowform_eval_ex(const sv_slowform *F, double theta, double y[4], double acc[2], sv_slowform_basis b[2],
                         double av[3], double ap[3]);

#endif
