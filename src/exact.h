/* exact.h -- the exact equations of the model a closed form is built on, in
 * the 2x2 form M(theta, y) {psi'', u''} + R(theta, y) = 0 of (12)-(13).
 *
 * Contract: the analytic side (butenin.c) never calls it; the modules that
 * check or improve it (selfcheck.c, improved.c) do, so that each closed form
 * is held against its own equations: --model paper -> (12)-(15) as printed
 * (eom.h), --model derived -> the Lagrange equations of the stated model
 * with one mode (stated.h; its u equation scaled as (13)).  State y = {psi,
 * psi', u, u'}; a, da, dda the slew angle and its theta-derivatives. */
#ifndef SV_EXACT_H
#define SV_EXACT_H

#include "butenin.h"
#include "eom.h"
#include "stated.h"

typedef struct {
    sv_model paper;
    sv_stated st;
    int stated; /* 1: the derived model */
} sv_exact;

/* For the model of s->opts (paper or derived); returns 0 or -1 with err. */
int sv_exact_init(sv_exact *x, const sv_solution *s, sv_error *err);

void sv_exact_parts(const sv_exact *x, double a, double da, double dda, const double y[4],
                    double M[2][2], double R[2]);

#endif
