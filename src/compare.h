/* compare.h -- the closed form against the numerical solution.
 *
 * Contract: sv_compare samples theta evenly on [0, end] (n points), solves
 * the exact equations with the integrator and evaluates the corrected
 * closed form (51)/(52) and the linear solution (40) (after the slew: (52)
 * with zero rates, started from (40)).  For psi and u it reports the max and
 * RMS error over the span, the max during (theta <= Dtheta) and after the
 * slew, the response amplitude (half the peak-to-peak of the numerical
 * response) and max / amplitude.  Optionally keeps the series. */
#ifndef SV_COMPARE_H
#define SV_COMPARE_H

#include "butenin.h"
#include "integrator.h"

typedef struct {
    double max, rms, max_during, max_after, amplitude, relative;
} sv_err_stats;

typedef struct {
    sv_err_stats psi, u;         /* corrected (51)/(52) */
    sv_err_stats lin_psi, lin_u; /* linear (40) */
    size_t n;
    double *theta;               /* if keep: n values each */
    double (*num)[4], (*ana)[4], (*lin)[4];
    /* set by the caller (compare --handover, handover.h), printed in JSON:
       the state error of the hand-over at Dtheta, closed form minus numerics */
    int has_handover, handover_exact;
    double handover[4];          /* psi, psi', u, u' */
} sv_comparison;

int sv_compare(const sv_solution *s, const sv_integ_opts *o, double end, size_t n, int keep,
               sv_comparison *out, sv_error *err);
void sv_comparison_free(sv_comparison *c);

#endif
