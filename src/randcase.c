/* randcase.c -- random spacecraft (see randcase.h). */
#include "randcase.h"
#include "casekeys.h"
#include <gsl/gsl_math.h>
#include <gsl/gsl_rng.h>
#include <stdio.h>
#include <string.h>

static double uni(gsl_rng *r, double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(r); }
static double logu(gsl_rng *r, double lo, double hi) { return exp(uni(r, log(lo), log(hi))); }

static void set(sv_case *c, const char *key, double v, int is_deg, sv_radians_mode mode)
{
    const sv_case_key *k = sv_case_key_find(key);
    if (k->unit != SV_UNIT_ANGLE) /* inside the range whatever the rounding */
        v = fmin(fmax(v, k->lo_open ? nextafter(k->lo, k->hi) : k->lo), k->hi);
    sv_case_key_set(c, k, v, is_deg, mode);
}

void sv_random_case(unsigned long seed, long index, sv_radians_mode mode, sv_case *c)
{
    memset(c, 0, sizeof *c);
    snprintf(c->title, sizeof c->title, "random spacecraft %lu/%ld", seed, index);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    /* one stream per spacecraft: a splitmix-style hash of (seed, index) */
    unsigned long long h = (unsigned long long)seed * 0x9E3779B97F4A7C15ULL + (unsigned long long)index + 1;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 27;
    gsl_rng_set(r, (unsigned long)(h & 0xffffffffUL));
    int mild = gsl_rng_uniform(r) < 0.6;
    if (mild) {
        set(c, "epsilon", logu(r, 1e-3, 0.1), 0, mode);
        set(c, "length_ratio", logu(r, 0.5, 10), 0, mode);
        set(c, "r_v", logu(r, 10, 1e4), 0, mode);
        double j1 = logu(r, 0.05, 2);
        set(c, "J01", j1, 0, mode);
        set(c, "J02", j1 + logu(r, 0.05, 2), 0, mode); /* gravity-gradient stable: J02 > J01 */
        set(c, "J03", logu(r, 0.1, 10), 0, mode);
        set(c, "alpha0", uni(r, -180, 180), 1, mode);
        set(c, "delta_alpha", uni(r, -60, 60), 1, mode);
        set(c, "delta_theta", logu(r, 1, 30), 1, mode);
    } else {
        set(c, "epsilon", logu(r, 1e-3, 1), 0, mode);
        set(c, "length_ratio", logu(r, 0.3, 100), 0, mode);
        set(c, "r_v", logu(r, 3, 1e4), 0, mode);
        set(c, "J01", logu(r, 1e-2, 1e2), 0, mode);
        set(c, "J02", logu(r, 1e-2, 1e2), 0, mode);
        set(c, "J03", logu(r, 1e-2, 1e2), 0, mode);
        set(c, "alpha0", uni(r, -180, 180), 1, mode);
        set(c, "delta_alpha", uni(r, -180, 180), 1, mode);
        set(c, "delta_theta", logu(r, 1, 180), 1, mode);
    }
    double kind = gsl_rng_uniform(r), p = 0, dp = 0, u = 0, du = 0;
    if (kind >= 0.5 && kind < 0.9) { /* small, smaller still for the mild ones */
        double sc = mild ? 0.2 : 1;
        p = sc * uni(r, -0.3, 0.3);
        dp = sc * uni(r, -0.3, 0.3);
        u = sc * uni(r, -0.05, 0.05);
        du = sc * uni(r, -0.05, 0.05) * c->r_v;
    } else if (kind >= 0.9) {
        p = uni(r, -89.99, 89.99) * M_PI / 180;
        dp = uni(r, -100, 100);
        u = uni(r, -1, 1);
        du = uni(r, -1000, 1000);
    }
    set(c, "psi", p, 0, mode);
    set(c, "dpsi", dp, 0, mode);
    set(c, "u", u, 0, mode);
    set(c, "du", du, 0, mode);
    gsl_rng_free(r);
}
