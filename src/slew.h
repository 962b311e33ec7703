/* slew.h -- the prescribed slew maneuver alpha(theta).
 *
 * (16): alpha = alpha0 + (Dalpha/Dtheta) {theta - (Dtheta/2pi) sin(2pi theta/Dtheta)}
 * (28): alpha'  = (Dalpha/Dtheta) {1 - cos(2pi theta/Dtheta)}
 *       alpha'' = (2pi Dalpha/Dtheta^2) sin(2pi theta/Dtheta)
 * (29): the linearised alpha ~ alpha0 + (Dalpha/Dtheta) theta used by the
 *       transformation of Section 4.
 * For theta >= Dtheta the beam is fixed: alpha = alpha_f, alpha' = alpha'' = 0.
 * Derivatives are with respect to the true anomaly theta. */
#ifndef SV_SLEW_H
#define SV_SLEW_H

#include "params.h"

typedef struct {
    double a, da, dda; /* alpha, alpha', alpha'' */
} sv_slew_state;

void sv_slew_eval(const sv_case *c, double theta, sv_slew_state *s);   /* (16), (28) */
double sv_slew_alpha_linear(const sv_case *c, double theta);          /* (29) */

#endif
