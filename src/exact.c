/* exact.c -- the exact equations of the closed form's model (see exact.h). */
#include "exact.h"
#include <string.h>

int sv_exact_init(sv_exact *x, const sv_solution *s, sv_error *err)
{
    memset(x, 0, sizeof *x);
    sv_model_init(&x->paper, &s->c);
    if (s->opts.model == SV_EOM_PAPER)
        return 0;
    x->stated = 1;
    return sv_stated_init(&x->st, &s->c, SV_EOM_DERIVED, 1, err);
}

void sv_exact_parts(const sv_exact *x, double a, double da, double dda, const double y[4],
                    double M[2][2], double R[2])
{
    if (!x->stated) {
        sv_eom_slew_parts(&x->paper, a, da, dda, y, M, R);
        return;
    }
    double m[4];
    sv_stated_parts(&x->st, a, da, dda, y, m, R);
    M[0][0] = m[0]; M[0][1] = m[1]; M[1][0] = m[2]; M[1][1] = m[3];
}
