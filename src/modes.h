/* modes.h -- cantilever beam modes Psi_j, j = 1..N, the mode shape (2)
 * generalised to N modes, with every constant computed, none typed in.
 *
 * Psi_j(xi) = cosh(l xi) - cos(l xi) - s_j {sinh(l xi) - sin(l xi)},
 * l = lambda_j the j-th root of the clamped-free characteristic equation
 * cos(lambda) cosh(lambda) = -1 (GSL Brent on [(j-1) pi, j pi]),
 * s_j = sigma_j = (sinh l - sin l)/(cosh l + cos l).  This normalisation is
 * the one of (2): int_0^1 Psi_j^2 = 1 and Psi_j(1) = 2 (-1)^(j+1), so that
 * with w = (l/2) sum Psi_j u_j the tip deflection over l is sum tip_j u_j,
 * tip_j = Psi_j(1)/2 = +-1.  The integrals are GSL quadratures of Psi_j:
 *   beta1_j = int Psi_j, beta2_j = int xi Psi_j, gram_ij = int Psi_i Psi_j.
 * The clamped beam's j-th frequency is lambda_j^2 sqrt(EI/(m1 l^3)), so
 * r_v,j = r_v (lambda_j/lambda_1)^2.  Psi_j is evaluated in a form without
 * the cancellation of cosh - sigma sinh. */
#ifndef SV_MODES_H
#define SV_MODES_H

#include "error.h"

#define SV_MODES_MAX 4

typedef struct {
    int n;
    double lambda[SV_MODES_MAX], sigma[SV_MODES_MAX];
    double beta1[SV_MODES_MAX], beta2[SV_MODES_MAX];
    double tip[SV_MODES_MAX];                        /* Psi_j(1)/2 */
    double gram[SV_MODES_MAX][SV_MODES_MAX];         /* int Psi_i Psi_j */
} sv_modes;

/* Fills m for n = 1..SV_MODES_MAX modes; returns 0 or -1 with err. */
int sv_modes_init(sv_modes *m, int n, sv_error *err);

/* Psi_j(xi), j = 0-based index, 0 <= xi <= 1. */
double sv_mode_shape(const sv_modes *m, int j, double xi);

#endif
