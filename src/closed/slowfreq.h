/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowfreq.h -- the slowly varying frequency step of the improved closed
 * form during the slew (issue 18; derivation in report/method.tex).
 *
 * sv_slowfreq_build fills s->sf (slowform.h) for the model of s->opts and
 * restarts (52) (s->a) from its first-order end state:
 *  1. the free modes of the model's equations linearised at the current
 *     slew angle (exact.h: static equilibrium at fixed alpha, mass matrix
 *     there, stiffness by central differences; alpha' = alpha'' = 0):
 *     omega_m(alpha) from det(K - omega^2 M) = 0, modal mass m_m = phi^T M phi
 *     (u row scaled back by eps eps_l/2: the symmetric Lagrange form) and the
 *     mode shapes alpha_v(s) (u of the pitch mode), alpha_p(s) (psi of the
 *     vibration mode), on SV_SLOW_NODES Chebyshev-Lobatto nodes of
 *     [0, Dtheta]; omega_m, the WKB factor W_m = sqrt(N_m(0)/N_m),
 *     N_m = m_m omega_m, and the shapes (sf.shp, sf.nsh) fitted by least
 *     squares (GSL) with polynomials of degree SV_SLOW_DEG in s = theta/Dtheta;
 *     phi_m is the exact integral of the fitted omega_m; the forced terms of
 *     (40) keep the slew-mean shapes alpha_p, alpha_v of (43);
 *  2. zeroth order: the WKB free modes with the elements P, Q from the
 *     initial state (full derivatives), p = k = 0, plus the forced terms of (40);
 *  3. the correction: the residual r of the exact equations (with alpha of
 *     (16)) on the form, in modal coordinates rho = Phi(s)^-1 M^-1 r (the
 *     shapes of step 1), through the slowly varying Green's function
 *       eta_m(theta) = W_m(theta) int_0^theta rho_m(t) sin(phi_m(theta) - phi_m(t)) / (W_m(t) omega_m(t)) dt
 *     (Gauss-Legendre panels as (49)), iterated (Picard: up to SV_SLOW_PASSES
 *     passes, slowform.h; the first is the first-order correction; the
 *     passes kept and their corrections in sf.passes, sf.correction), gives
 *     S_m, C_m and the state at Dtheta (the consistent model: eta and
 *     eta' at every node fitted with the fast terms of slowform.h nfd as
 *     well, the harmonics of phi_v that the foreshortening forces);
 *  4. (52) from that state by sv_improved_after (afterslew.h, improved.h item 3: the
 *     gyroscopically forced part removed; the rates and constants of the
 *     invariant torus of the exact after-slew equations, improved_torus.h,
 *     sf.torus_*, or the first-order rates of (38)-(39) where it does not
 *     converge or cannot be set up);
 *  5. continuity: per mode, P, Q (the s^0 coefficients of S_m, C_m) meet the
 *     initial state and the s^2 coefficients the right limit of (52) at
 *     Dtheta, in value and full derivative (2x2 systems, GSL LU), so that
 *     the jump at Dtheta is round-off.
 * Every coefficient comes from the model's linearisation and quadratures of
 * known functions; the equations of motion are never integrated.
 * Returns 0, or -1 with err (out of memory, no equilibrium, a non-oscillatory
 * mode, a singular matching system, a hand-over fixed point that does not
 * settle, a non-finite coefficient; sv_improve turns all but out of memory
 * into the fallback to (51)).  The 20-point Gauss-Legendre rule and its
 * integration matrix are set up once per process (pthread_once, on the first
 * call): when that set-up runs out of memory (GSL's table), it is not tried
 * again, and every later call in the process fails with "out of memory". */
#ifndef SV_SLOWFREQ_H
#define SV_SLOWFREQ_H

#include "butenin.h"
#include "numerics/exact.h"

#define SV_SLOW_DEG 8
#define SV_SLOW_NODES 25

int sv_slowfreq_build(sv_solution *s, sv_error *err);

/* The linear free modes of the model at fixed slew angle a (alpha' =
   alpha'' = 0) about its static equilibrium (start guess *psi, *u, updated):
   omega[2] (pitch, vibration), N[2] = modal mass times omega, shape[2] =
   alpha_v (u of the pitch mode), alpha_p (psi of the vibration mode). */
int sv_slowfreq_modes_at(const sv_exact *x, const sv_case *c, double a, double *psi, double *u, double omega[2], double N[2],
                         double shape[2], sv_error *err);

/* SV_SLOW_GUESS_ZERO: an equilibrium guess smaller than this starts from 0
   (the solver's relative steps make no progress from 1e-43; every
   equilibrium of the cases is 0 or above 1e-6 in size).
   SV_SLOW_MAX_PANELS: the residual's quadrature panels over the slew (four
   per period of the fastest frequency, at least 64): above 2e5 the set-up
   would take seconds and the form is refused with its reason. */
#define SV_SLOW_GUESS_ZERO 1e-9
#define SV_SLOW_MAX_PANELS 2e5

#endif
