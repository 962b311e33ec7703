/* exact.c -- the exact equations of the closed form's model (see exact.h). */
#include "exact.h"
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <string.h>

int sv_exact_init_model(sv_exact *x, const sv_case *c, sv_eom_kind model, sv_error *err)
{
    memset(x, 0, sizeof *x);
    sv_model_init(&x->paper, c);
    if (model == SV_EOM_PAPER)
        return 0;
    x->stated = 1;
    return sv_stated_init(&x->st, c, model, 1, err);
}

int sv_exact_init(sv_exact *x, const sv_solution *s, sv_error *err)
{
    return sv_exact_init_model(x, &s->c, s->opts.model, err);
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

/* R at rest and its Jacobian in (psi, u) by central differences */
static void rest(const sv_exact *x, double a, double psi, double u, double R[2], double J[2][2], double M[2][2])
{
    double y[4] = {psi, 0, u, 0};
    sv_exact_parts(x, a, 0, 0, y, M, R);
    for (int col = 0; col < 2; col++) {
        double h = col ? 1e-7 : 1e-6, yp[4] = {psi, 0, u, 0}, ym[4] = {psi, 0, u, 0}, Rp[2], Rm[2], Mx[2][2];
        yp[2 * col] += h;
        ym[2 * col] -= h;
        sv_exact_parts(x, a, 0, 0, yp, Mx, Rp);
        sv_exact_parts(x, a, 0, 0, ym, Mx, Rm);
        J[0][col] = (Rp[0] - Rm[0]) / (2 * h);
        J[1][col] = (Rp[1] - Rm[1]) / (2 * h);
    }
}

int sv_exact_equilibrium(const sv_exact *x, double a, double *psi, double *u, sv_error *err)
{
    for (int it = 0; it < 50; it++) {
        double R[2], J[2][2], M[2][2];
        rest(x, a, *psi, *u, R, J, M);
        if (fabs(R[0]) + fabs(R[1]) < 1e-14)
            return 0;
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        if (!(fabs(det) > 0) || !gsl_finite(det))
            break;
        *psi -= (R[0] * J[1][1] - R[1] * J[0][1]) / det;
        *u -= (J[0][0] * R[1] - J[1][0] * R[0]) / det;
    }
    return sv_fail(err, NULL, 0, NULL, "no static equilibrium found near psi = %.6g", *psi);
}

int sv_exact_after_linear(const sv_exact *x, const sv_case *c, double psi_guess, sv_exact_linear *o, sv_error *err)
{
    const double af = sv_alpha_f(c);
    o->psi_e = psi_guess;
    o->u_e = 0;
    if (sv_exact_equilibrium(x, af, &o->psi_e, &o->u_e, err))
        return -1;
    double R[2];
    rest(x, af, o->psi_e, o->u_e, R, o->K, o->M);
    const double (*M)[2] = o->M, (*K)[2] = o->K;
    /* det(K - w^2 M) = detM w^4 - b w^2 + c0 */
    double dM = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    double b = M[0][0] * K[1][1] + K[0][0] * M[1][1] - M[0][1] * K[1][0] - K[0][1] * M[1][0];
    double c0 = K[0][0] * K[1][1] - K[0][1] * K[1][0];
    double x0, x1;
    if (gsl_poly_solve_quadratic(dM, -b, c0, &x0, &x1) != 2 || !(x0 > 0))
        return sv_fail(err, NULL, 0, "omega^2", "the linearised equations have no two oscillatory modes");
    o->omega_p = sqrt(x0);
    o->omega_v = sqrt(x1);
    return 0;
}
