/* randcase.h -- random spacecraft for the measured warning rule (issue 9).
 *
 * Contract: sv_random_case fills c with spacecraft number `index` of the
 * sequence `seed` (the same bytes for the same seed and index, whatever the
 * order or thread that asks), every key inside its allowed range of
 * sv_case_keys[], angles given in degrees and converted with `mode`.
 * Two families (log-uniform: uniform in the logarithm):
 *   mild (60 %), around the paper's spacecraft: epsilon log-uniform on
 *     [1e-3, 0.1], length_ratio on [0.5, 10], r_v on [10, 1e4], J01 on
 *     [0.05, 2], J02 = J01 + log-uniform on [0.05, 2] (gravity-gradient
 *     stable), J03 on [0.1, 10]; alpha0 uniform on [-180, 180] deg,
 *     delta_alpha on [-60, 60] deg, delta_theta log-uniform on [1, 30] deg;
 *   wide (40 %): epsilon log-uniform on [1e-3, 1], length_ratio on
 *     [0.3, 100], r_v on [3, 1e4], J01, J02, J03 on [1e-2, 1e2];
 *     delta_alpha uniform on [-180, 180] deg, delta_theta log-uniform on
 *     [1, 180] deg.
 *   Initial state: at rest for half of them (as in the paper's Cases 1-2);
 *     small for 40 % (psi, dpsi uniform on [-0.3, 0.3], u on [-0.05, 0.05],
 *     du on [-0.05, 0.05] r_v, all five times smaller for the mild family);
 *     anywhere in the allowed ranges (psi in [-90, 90] deg, dpsi in
 *     [-100, 100], u in [-1, 1], du in [-1000, 1000]) for 10 %.
 * The title is "random spacecraft SEED/INDEX". */
#ifndef SV_RANDCASE_H
#define SV_RANDCASE_H

#include "params.h"

void sv_random_case(unsigned long seed, long index, sv_radians_mode mode, sv_case *c);

#endif
