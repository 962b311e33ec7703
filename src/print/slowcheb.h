/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowcheb.h -- the corrected (improved) during-slew closed form of
 * slowform.h as Chebyshev series, for a reader to check by hand
 * (`solve --format cheb`, issue 30).
 *
 * The slow functions phi_m, W_m, S_m, C_m (m = p, v) and the mode shapes
 * alpha_p(s), alpha_v(s) are polynomials in s = theta/Dtheta of degree <= 12
 * whose monomial coefficients are large and cancel; on 0 <= s <= 1 their
 * Chebyshev coefficients
 *     f(s) = sum_k a_k T_k(2s - 1)
 * are small and decay.  GSL's gsl_cheb_init interpolates f at the n Chebyshev
 * nodes of the order n - 1 series (exact for a polynomial of degree n - 1;
 * GSL's c_0 is halved here into a_0).  Printed as TSV with `dec` decimals
 * (6 unless solve --digits), each row up to its last coefficient that does
 * not round to zero; then the constants and the forced terms of (40)
 * (omega_i, gamma_i, A1i, A2i, i = 4..9) with the same decimals, so that the
 * printed lines are the whole form:
 *   psi = c_psi + q_p + alpha_p(s) q_v + sum_i A1i sin(omega_i theta + gamma_i)
 *   u   = c_u + alpha_v(s) q_p + q_v + sum_i A2i sin(omega_i theta + gamma_i)
 *   q_m = W_m(s) [S_m(s) sin phi_m(s) + C_m(s) cos phi_m(s)],
 * and where the form has fast terms (the consistent model, slowform.h nfd)
 * q_m gains F_m(s) = sum_j B_mj(s) sin(j phi_v) + D_mj(s) cos(j phi_v)
 * (rows B_mj, D_mj; j = 1, 2 for p, 0, 2 for v, no B_v0).
 * Contract: formatting only; s->sf.on (the caller refuses the format
 * otherwise).  Same input, same bytes. */
#ifndef SV_SLOWCHEB_H
#define SV_SLOWCHEB_H

#include "closed/butenin.h"
#include "base/output.h"

#define SV_CHEB_DECIMALS 6 /* default decimals of the printed coefficients */

/* The Chebyshev coefficients a_0..a_{n-1} of sum_k c[k] s^k on [0, 1]
   (x = 2s - 1), by gsl_cheb_init; n <= SV_SLOW_NC.  Returns 0, or -1 if GSL
   could not allocate or gsl_cheb_init failed (the row then prints
   "unavailable", never a NaN). */
int sv_cheb_of_poly(const double *c, int n, double *a);

void sv_slow_cheb(sv_buf *b, const sv_solution *s, int dec);

#endif
