/* validity.c -- assumption checks (see validity.h). */
#include "validity.h"
#include <gsl/gsl_math.h>
#include <stdio.h>

int sv_validity_warnings(const sv_solution *s, char out[][256], int max)
{
    int n = 0;
    const sv_linear *L = &s->d.lin;
    for (int i = 0; i < SV_NFORCE && n < max; i++) {
        const sv_forcing *f = &s->d.f[i];
        if (f->omega <= 0)
            continue;
        double dp = fabs(f->omega / L->omega_p - 1), dv = fabs(f->omega / L->omega_v - 1);
        if (dp < SV_NEAR_RESONANCE || dv < SV_NEAR_RESONANCE)
            snprintf(out[n++], 256, "near resonance: omega_%d = %.6g is within %.2g%% of %s = %.6g (Delta_%d = %.4g; forced and free terms nearly cancel)",
                     f->i, f->omega, 100 * fmin(dp, dv), dp < dv ? "omega_p" : "omega_v", dp < dv ? L->omega_p : L->omega_v,
                     f->i, f->Delta);
    }
    double mp = 0, mu = 0;
    for (int j = 0; j <= 400; j++) {
        double y[4];
        sv_closed_form(s, s->c.dtheta * j / 400, y);
        mp = fmax(mp, fabs(y[0] - L->psi0));
        mu = fmax(mu, fabs(y[2]));
    }
    if (mp > SV_SMALL_MAX && n < max)
        snprintf(out[n++], 256, "large pitch: max |psi~| = %.4g rad during the slew exceeds %.2g (expansions (24) assume small psi~)", mp, SV_SMALL_MAX);
    if (mu > SV_SMALL_MAX && n < max)
        snprintf(out[n++], 256, "large vibration: max |u| = %.4g during the slew exceeds %.2g", mu, SV_SMALL_MAX);
    double fr = s->c.dtheta / (2 * M_PI);
    if (fr > SV_SLEW_FRACTION_MAX && n < max)
        snprintf(out[n++], 256, "long slew: Delta theta/2pi = %.4g exceeds %.2g (the linearisation (29) assumes it small)", fr, SV_SLEW_FRACTION_MAX);
    return n;
}
