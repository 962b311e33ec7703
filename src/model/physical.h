/* SPDX-License-Identifier: GPL-3.0-or-later */
/* physical.h -- a spacecraft in physical units -> the nondimensional set of
 * Section 3 (issue 11 section 5).
 *
 * Definitions (established by the derivation of (12)-(13) from the model of
 * Sections 2-3; see README "A spacecraft in physical units"):
 *   epsilon  = m1/m0                 eps_l = l/L (L: hinge offset from the
 *   J~0i     = J0i/(m0 L^2)                    body's mass centre, l: beam)
 *   r_v      = omega1/Omega, omega1 = lambda1^2 sqrt(EI/(rhoA l^4)), rhoA = m1/l
 *              the clamped (cantilever) beam's first bending frequency, lambda1
 *              the first root of cos(lambda) cosh(lambda) = -1 (GSL Brent)
 *   Omega    = sqrt(mu/R^3), R = R_E + altitude (circular orbit, Earth's mu)
 *   u        = tip deflection / l   (w = (l/2) Psi1(xi) u, Psi1(1) = 2)
 * Either EI or the clamped first frequency f1 (Hz, omega1 = 2 pi f1) is given;
 * the other follows.
 *
 * sv_physical_to_case checks that the values are physical and consistent
 * (positive masses, lengths, inertias, stiffness; an orbit above the
 * surface and inside the Earth's Hill sphere; principal moments obeying the
 * triangle inequality; a spacecraft much smaller than its orbit), fills
 * c->eps, eps_l, r_v, J01..J03 and c->phys (EI and f1 both), and returns 0;
 * or -1 with *key the [physical] key at fault and why the reason.  The
 * nondimensional ranges of the case reader are checked by the caller. */
#ifndef SV_PHYSICAL_H
#define SV_PHYSICAL_H

#include "params.h"
#include "units.h"
#include <stddef.h>

#define SV_MU_EARTH 3.986004418e14 /* m^3 s^-2 (IERS 2010 / WGS 84) */
#define SV_R_EARTH 6378137.0       /* m, WGS 84 equatorial radius */
#define SV_HILL_EARTH_KM 1.5e6     /* km, the Earth's Hill sphere (about) */
/* the gravity-gradient expansion (5) needs L + l much smaller than R */
#define SV_SIZE_OVER_RADIUS_MAX 1e-3

typedef struct {
    double R;        /* orbit radius, m */
    double Omega;    /* orbit rate, rad/s */
    double period;   /* 2 pi / Omega, s */
    double lambda1;  /* first root of cos l cosh l = -1 */
    double omega1;   /* clamped beam first frequency, rad/s */
    double tip_per_u;/* tip deflection for u = 1, m (= l) */
} sv_physical_derived;

/* The first root of cos(l) cosh(l) = -1 (1.8751040687...). */
double sv_clamped_lambda1(void);

/* The one rule of a rigid body's principal moments (issue 26.4: [physical]
 * and [spacecraft] alike): each at most the sum of the other two (within
 * 1e-12).  Returns -1 with *bad the index 0..2 of the first that exceeds it
 * and why "J exceeds the sum of the other two (S): not the principal
 * moments of a rigid body" (J written with unit, "" or " kg m^2"), else 0. */
int sv_inertia_triangle(const double J[3], const char *unit, int *bad, char *why, size_t n);

int sv_physical_to_case(const sv_physical *p, sv_case *c, sv_physical_derived *d,
                        const char **key, char *why, size_t whylen);

/* The derived quantities of a case read from [physical] (c->phys.given). */
void sv_physical_derive(const sv_physical *p, sv_physical_derived *d);

/* The scale of units out (units.h) of case c: 1 and *k (Omega, l) for a
   [physical] case, else 0 and *k zero. */
int sv_physical_scale(const sv_case *c, sv_out_scale *k);

#endif
