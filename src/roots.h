/* roots.h -- static equilibria by GSL's hybrid root finder (hybrids).
 *
 * Contract: sv_hybrids_root solves F(x) = 0 in n unknowns from the guess in
 * x[0..n-1], at most 200 iterations, until |F| < tol (residual test); on
 * return x holds the last iterate.  Returns 0 when converged, 1 when not
 * (the iteration stalled or ran out), -1 when out of memory.  Used by the
 * equilibria of (14)-(15) (eom.c) and of the N-mode model (truncation.c). */
#ifndef SV_ROOTS_H
#define SV_ROOTS_H

#include <gsl/gsl_multiroots.h>

int sv_hybrids_root(gsl_multiroot_function *F, double *x, double tol);

#endif
