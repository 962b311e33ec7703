/* SPDX-License-Identifier: GPL-3.0-or-later */
/* physical.c -- physical units -> nondimensional set (see physical.h). */
#include "physical.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include <stdio.h>

static double clamped_eq(double x, void *p)
{
    (void)p;
    return cos(x) * cosh(x) + 1.0;
}

double sv_clamped_lambda1(void)
{
    gsl_function F = {clamped_eq, NULL};
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    double r = 1.8751040687119611; /* fallback: never used unless alloc fails */
    if (s) {
        /* one sign change in [1.5, 2.5]: f(1.5) > 0 > f(2.5) */
        gsl_root_fsolver_set(s, &F, 1.5, 2.5);
        int st = GSL_CONTINUE;
        for (int it = 0; it < 200 && st == GSL_CONTINUE; it++) {
            gsl_root_fsolver_iterate(s);
            st = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-15);
        }
        r = gsl_root_fsolver_root(s);
        gsl_root_fsolver_free(s);
    }
    return r;
}

void sv_physical_derive(const sv_physical *p, sv_physical_derived *d)
{
    d->R = SV_R_EARTH + 1e3 * p->altitude;
    d->Omega = sqrt(SV_MU_EARTH / (d->R * d->R * d->R));
    d->period = 2 * M_PI / d->Omega;
    d->lambda1 = sv_clamped_lambda1();
    d->omega1 = p->f1_given ? 2 * M_PI * p->f1
                            : d->lambda1 * d->lambda1 * sqrt(p->EI / (p->m1 * p->l * p->l * p->l));
    d->tip_per_u = p->l;
}

int sv_physical_scale(const sv_case *c, sv_out_scale *k)
{
    k->Omega = k->l = 0;
    if (!c->phys.given)
        return 0;
    sv_physical_derived d;
    sv_physical_derive(&c->phys, &d);
    k->Omega = d.Omega;
    k->l = d.tip_per_u;
    return 1;
}

int sv_inertia_triangle(const double J[3], const char *unit, int *bad, char *why, size_t n)
{
    for (int i = 0; i < 3; i++) {
        double o = J[(i + 1) % 3] + J[(i + 2) % 3];
        if (J[i] > o * (1 + 1e-12)) {
            *bad = i;
            snprintf(why, n, "%.6g%s exceeds the sum of the other two (%.6g): not the principal moments of a rigid body",
                     J[i], unit, o);
            return -1;
        }
    }
    return 0;
}

#define BAD(k, ...) (*key = (k), snprintf(why, n, __VA_ARGS__), -1)

int sv_physical_to_case(const sv_physical *p, sv_case *c, sv_physical_derived *d,
                        const char **key, char *why, size_t n)
{
    static const char *jkey[3] = {"J01", "J02", "J03"};
    if (!(p->m0 > 0))
        return BAD("m0", "mass %.6g kg is not positive", p->m0);
    if (!(p->m1 > 0))
        return BAD("m1", "mass %.6g kg is not positive", p->m1);
    if (!(p->L > 0))
        return BAD("hinge_offset", "%.6g m is not positive (the hinge must sit off the body's mass centre)", p->L);
    if (!(p->l > 0))
        return BAD("beam_length", "%.6g m is not positive", p->l);
    for (int i = 0; i < 3; i++)
        if (!(p->J0[i] > 0))
            return BAD(jkey[i], "moment of inertia %.6g kg m^2 is not positive", p->J0[i]);
    int bad;
    if (sv_inertia_triangle(p->J0, " kg m^2", &bad, why, n))
        return *key = jkey[bad], -1;
    if (p->f1_given && !(p->f1 > 0))
        return BAD("clamped_frequency", "%.6g Hz is not positive", p->f1);
    if (!p->f1_given && !(p->EI > 0))
        return BAD("EI", "%.6g N m^2 is not positive", p->EI);
    if (!(p->altitude > 0))
        return BAD("altitude", "%.6g km is not above the Earth's surface", p->altitude);
    if (!(p->altitude <= SV_HILL_EARTH_KM))
        return BAD("altitude", "%.6g km is beyond the Earth's Hill sphere (%.6g km): no circular Earth orbit",
                   p->altitude, SV_HILL_EARTH_KM);
    sv_physical_derive(p, d);
    if (!((p->L + p->l) <= SV_SIZE_OVER_RADIUS_MAX * d->R))
        return BAD("beam_length", "hinge offset + beam length (%.6g m) is not small against the orbit radius (%.6g m): (5) needs it below 1e-3 of it",
                   p->L + p->l, d->R);
    c->phys = *p;
    c->phys.given = 1;
    if (p->f1_given)
        c->phys.EI = d->omega1 * d->omega1 * p->m1 * p->l * p->l * p->l / pow(d->lambda1, 4);
    else
        c->phys.f1 = d->omega1 / (2 * M_PI);
    c->eps = p->m1 / p->m0;
    c->eps_l = p->l / p->L;
    c->r_v = d->omega1 / d->Omega;
    c->J01 = p->J0[0] / (p->m0 * p->L * p->L);
    c->J02 = p->J0[1] / (p->m0 * p->L * p->L);
    c->J03 = p->J0[2] / (p->m0 * p->L * p->L);
    /* an overflow or underflow of the beam frequency, of the stiffness derived
       from it (EI = 0 printed for a tiny f1) or of r_v: blamed on the input of
       omega1 = lambda1^2 sqrt(EI/(m1 l^3)) with the most extreme order of
       magnitude (m1 = 1e-300 kg is at fault, not EI = 1.541) */
    double derived = p->f1_given ? c->phys.EI : c->phys.f1;
    if (!gsl_finite(derived) || !(derived > 0) || !gsl_finite(c->r_v) || !(c->r_v > 0)) {
        const char *k[3] = {p->f1_given ? "clamped_frequency" : "EI", "m1", "beam_length"};
        double v[3] = {p->f1_given ? p->f1 : p->EI, p->m1, p->l};
        int w = 0;
        for (int i = 1; i < 3; i++)
            if (fabs(log10(v[i])) > fabs(log10(v[w])))
                w = i;
        return BAD(k[w], "%.6g gives a beam frequency (omega1 = lambda1^2 sqrt(EI/(m1 l^3)), with %s = %.6g, "
                   "%s = %.6g, %s = %.6g) whose %s %s a double", v[w], k[0], v[0], k[1], v[1], k[2], v[2],
                   p->f1_given ? "EI" : !gsl_finite(c->phys.f1) || !(c->phys.f1 > 0) ? "f1" : "r_v",
                   (p->f1_given ? c->phys.EI : c->phys.f1) == 0 || c->r_v == 0 ? "underflows" : "overflows");
    }
    return 0;
}
