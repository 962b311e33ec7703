/* validity.h -- when the assumptions of Butenin's method are strained.
 *
 * Contract: sv_validity_warnings fills up to max one-line warnings (no
 * trailing newline), each naming the quantity and its value:
 *  - a forcing frequency omega_i within SV_NEAR_RESONANCE (relative) of
 *    omega_p or omega_v (a small Delta_i: the forced and free terms are large
 *    and nearly cancel, as in Case 8);
 *  - |psi~| or |u| of the closed form leaving SV_SMALL_MAX during the slew
 *    (the expansions (24) assume small values);
 *  - Delta theta/2 pi above SV_SLEW_FRACTION_MAX (the linearisation (29)).
 * Returns the number of warnings. */
#ifndef SV_VALIDITY_H
#define SV_VALIDITY_H

#include "butenin.h"

#define SV_NEAR_RESONANCE 0.05
#define SV_SMALL_MAX 0.2
#define SV_SLEW_FRACTION_MAX 0.1

int sv_validity_warnings(const sv_solution *s, char out[][256], int max);

#endif
