/* params.c -- derived constants of Section 3 and the angle conversion. */
#include "params.h"
#include <gsl/gsl_math.h>
#include <string.h>

void sv_consts_init(const sv_case *c, sv_consts *k)
{
    double e = c->eps;
    k->beta1 = SV_BETA1;
    k->beta2 = SV_BETA2;
    k->k = e / (1.0 + e);
    k->eps3 = 1.0 / 3.0 - e / (4.0 * (1.0 + e));
    k->eps4 = k->beta2 - e * k->beta1 / (2.0 * (1.0 + e));
}

double sv_deg_to_rad(double deg, sv_radians_mode mode)
{
    double r = deg * M_PI / 180.0;
    if (mode == SV_RAD_PAPER)
        r = round(r * 1e4) / 1e4;
    return r;
}

double sv_alpha_f(const sv_case *c) { return c->alpha0 + c->dalpha; }

static const char *const kind_names[] = {"paper", "derived", "full"};

const char *sv_eom_kind_name(sv_eom_kind k)
{
    return k >= SV_EOM_PAPER && k <= SV_EOM_FULL ? kind_names[k] : "?";
}

int sv_eom_kind_parse(const char *name, sv_eom_kind *k)
{
    for (int i = 0; i < 3; i++)
        if (name && strcmp(name, kind_names[i]) == 0) {
            *k = (sv_eom_kind)i;
            return 0;
        }
    return -1;
}
