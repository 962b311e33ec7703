/* SPDX-License-Identifier: GPL-3.0-or-later */
/* butenin.h -- Butenin's variation-of-parameters solution, Sections 4-5.
 *
 * Data flow: sv_case -> sv_solution (every coefficient) -> closed forms.
 *
 * During the slew (0 <= theta <= Dtheta):
 *   psi0 (17)-(19); C11..C24 (22), (27) with slew averages; the forcing table
 *   (30)-(31), i = 3..9; omega_p, omega_v (41)-(42); alpha_p, alpha_v (43,
 *   corrected); A1i, A2i (44)-(45); A_p(0), gamma_p(0), A_v(0), gamma_v(0) by
 *   inverting (40) at theta = 0 in Butenin's velocity form; F1..F4, G1..G4
 *   (49) by GSL quadrature of f, g (32)-(33) on the linear solution (40);
 *   A'_p, gamma'_p, A'_v, gamma'_v (50).  The closed form is (51).
 * After the slew (theta >= Dtheta, absolute theta):
 *   psi0* (17), (20); C* (35)-(37); D23*; A13*, A23* (53); omega*, alpha*;
 *   A*_p, gamma*_p, A*_v, gamma*_v from the state of (51) at theta = Dtheta;
 *   gamma'*_p, gamma'*_v (and A'*, which the paper says vanish) from f*, g*
 *   (38)-(39) averaged over both free phases.  The closed form is (52):
 *   psi = psi0* + A13* + A_p sin((w_p+g'_p)th + g_p) + a_p A_v sin((w_v+g'_v)th + g_v)
 *   u   = A23* + a_v A_p sin(...) + A_v sin(...).
 * Amplitudes are >= 0; phases carry the sign.  psi is always the total pitch.
 *
 * sv_solve returns 0, or -1 with err naming the degenerate quantity (a
 * vanishing determinant, a negative discriminant, a resonance, a
 * non-oscillatory mode) and its value.  No field of a successful solution is
 * NaN or infinite: sv_solve checks every one (sv_solution_check_finite). */
#ifndef SV_BUTENIN_H
#define SV_BUTENIN_H

#include "base/error.h"
#include "model/params.h"
#include "model/slew.h"
#include "slowform.h"

#define SV_NFORCE 7 /* i = 3..9 */
#define SV_AFTER_NT 24 /* forced torus terms of (52): the half of the (2 SV_TORUS_K + 1)^2 harmonics */

typedef struct {
    double psi0;                              /* (17) */
    double C11, C12, C13, C14, C21, C22, C23, C24; /* (22), (27) or (35)-(37) */
    double detM;                              /* C11 C22 - C12 C21 */
    double omega_p, omega_v;                  /* (41), (42) */
    double alpha_p, alpha_v;                  /* (43) */
    double Delta;                             /* (48) */
} sv_linear;

typedef struct {
    int i;                 /* 3..9 */
    double omega, gamma;   /* (30) */
    double D1, D2;         /* (31) */
    double Delta;          /* Delta_i of (44)-(45) */
    double A1, A2;         /* (44), (45) */
} sv_forcing;

typedef struct {
    sv_linear lin;
    sv_forcing f[SV_NFORCE];
    double A_p0, gamma_p0, A_v0, gamma_v0;    /* initial amplitudes, phases */
    double F[4], G[4];                        /* (49) */
    double dA_p, dgamma_p, dA_v, dgamma_v;    /* (50) */
} sv_during;

typedef struct {
    sv_linear lin;
    double D23, A13, A23;                     /* (37), (53) */
    double start[4];                          /* psi, psi', u, u' at Dtheta */
    double A_p, gamma_p, A_v, gamma_v;
    double F[4], G[4];                        /* phase averages of f*, g* */
    double dA_p, dA_v, dgamma_p, dgamma_v;
    /* the forced terms of the invariant torus (afterslew.h sv_after_torus_terms;
       the consistent improved form, nt > 0): (52) plus
         psi: sum_t ta[0][t] sin(tw[t] theta + tg[0][t]),  u: ta[1], tg[1] */
    int nt;
    double tw[SV_AFTER_NT], ta[2][SV_AFTER_NT], tg[2][SV_AFTER_NT];
} sv_after;

typedef enum {
    SV_STATE_VELOCITY = 0,  /* Butenin's velocity form (paper-notes rule 5) */
    SV_STATE_DERIVATIVE = 1 /* the full theta-derivative of (51) */
} sv_state_reading;

typedef enum {
    SV_FORM_PAPER = 0,    /* (49)-(52) as the paper states them */
    SV_FORM_IMPROVED = 1  /* the same printed form, coefficients of improved.h */
} sv_form;

/* The closed forms, one row per model that has one (model.h: a model row's
 * closed_form names the row that stands for it):
 *   stated  the stated model's terms (C12, C21 with cos(alpha), D24, D28 =
 *           D29 = 0, its f, g) and mode integrals, not the printed (12)-(15)'s;
 *   stiff   C24 carries the terms linear in u of the model's O(u^2) energy
 *           (the u^2 terms of T and V and the foreshortening's centrifugal
 *           and gravity-gradient stiffening, stated.h: butenin.c stiffening());
 *   fast    the improved form's fast terms quadratic in the vibration (slowfreq.h
 *           step 3, afterslew.h: (52)'s forced torus terms);
 *   note    the line solve's paper layout prints under its header, or NULL. */
typedef struct {
    sv_eom_kind kind;
    int stated, stiff;
    int fast; /* --form improved carries the fast terms of the foreshortening (slowform.h nfd, (52)'s torus terms) */
    const char *note;
} sv_closed_terms;
/* The row of kind, NULL for a model without a closed form of its own (full). */
const sv_closed_terms *sv_closed_terms_of(sv_eom_kind kind);

typedef struct {
    sv_state_reading state; /* how the after-slew start state is read off (51) */
    sv_eom_kind model;      /* equations the closed form is built on: paper (default) or derived */
    sv_form form;           /* paper (default) or improved (improved.h) */
} sv_solve_opts;

typedef struct {
    sv_case c;
    sv_consts k;
    sv_solve_opts opts;
    sv_during d;
    sv_after a;       /* after the slew, started from (51) */
    sv_after a_lin;   /* after the slew, started from the linear (40); rates zero */
    sv_slowform sf;   /* --form improved: the during-slew form of slowform.h (sf.on) */
} sv_solution;

/* The closed form of o->model; o->form is recorded, not applied: the
   improved form is built on the exact equations and applied after sv_solve
   by sv_solve_form (improved.h), so that the analytic side needs nothing of
   them. */
int sv_solve(const sv_case *c, const sv_solve_opts *o, sv_solution *s, sv_error *err);
/* The constants of Section 3 the closed form of `model` uses: the printed
   beta1, beta2 for paper, the computed mode integrals (modes.h) for derived. */
int sv_solve_consts(const sv_case *c, sv_eom_kind model, sv_consts *k, sv_error *err);
/* Returns 0 if every coefficient of s is finite, else -1 with err naming the
   phase; sv_solve ends with it, so a solved s is always finite. */
int sv_solution_check_finite(const sv_solution *s, sv_error *err);
/* The after-slew part of sv_solve (s->a, s->a_lin) again, from the rates now
   in s->d (check --with-printed-rates puts the printed ones there). */
int sv_solve_after(sv_solution *s, sv_error *err);

/* Closed form (51) for theta <= Dtheta, (52) after: y = psi, psi', u, u'.
   With s->sf.on (--form improved) the during-slew form is slowform.h's. */
void sv_closed_form(const sv_solution *s, double theta, double y[4]);
/* (52) of A at any theta (also at Dtheta: the right limit of the closed form). */
void sv_after_form(const sv_after *A, double theta, double y[4]);
/* The jump of the closed form at Dtheta: right limit (52) minus left limit
   (the during-slew form), psi, psi', u, u' (full derivatives). */
void sv_closed_form_jump(const sv_solution *s, double jump[4]);
/* psi'', u'' of the closed form (51)/(52) (full theta-derivatives). */
void sv_closed_form_acc(const sv_solution *s, double theta, double acc[2]);
/* The linear solution (40) during the slew, and (52) with zero rates after. */
void sv_linear_form(const sv_solution *s, double theta, double y[4]);

/* Constants of the printed forms: psi0 + A13 sin(gamma3) and A23 sin(gamma3)
   during; psi0* + A13* and A23* after. */
double sv_const_psi_during(const sv_solution *s);
double sv_const_u_during(const sv_solution *s);

/* Building blocks, exposed for tests and the teaching trace. */
/* The start state of (52) read off (51) at theta = Dtheta (per opts.state). */
void sv_handover_state(const sv_solution *s, double st[4]);
/* (52) (re)started from the state st at Dtheta: A13*, A23*, amplitudes,
   phases and (with_rates) the phase-averaged rates of (38)-(39). */
int sv_after_from_state(const sv_solution *s, const double st[4], int with_rates, sv_after *A, sv_error *err);
/* (49): slew averages (1/Dtheta) int f sin t1, f cos t1, f sin t2, f cos t2
   (F) and the same for g (G), t = omega theta + gamma(0) of s->d, by GSL
   quadrature of the given right-hand sides (sv_fg_during for the paper's). */
typedef void (*sv_fg_fn)(const sv_solution *s, double theta, double *f, double *g);
int sv_slew_averages(const sv_solution *s, sv_fg_fn fg, double F[4], double G[4], sv_error *err);
/* (50): the rates from averages F, G of the right-hand sides. */
void sv_rates(const sv_linear *L, const double F[4], const double G[4], double Ap, double Av,
              double *dAp, double *dgp, double *dAv, double *dgv);
int sv_linear_modes(sv_linear *L, sv_error *err);                 /* (41)-(43), (48) */
/* (44)-(45); returns |Delta_i| relative to its terms (small: resonance). */
double sv_forced_amplitudes(const sv_linear *L, sv_forcing *f);
/* A_p(0), gamma_p(0), A_v(0), gamma_v(0): (40) inverted at theta = 0 in the
   velocity form, after removing the forced part. */
int sv_initial_amplitudes(const sv_linear *L, const sv_forcing f[SV_NFORCE], const sv_case *c,
                          double *Ap, double *gp, double *Av, double *gv, sv_error *err);
/* f, g of (32)-(33) at theta for a given state x = {psi~, psi~', psi~'', u,
   u'} (alpha linearised (29), alpha', alpha'' of (28)). */
void sv_fg_at(const sv_solution *s, double theta, const double x[5], double *f, double *g);
/* f, g of (32)-(33) at theta on the linear solution (40) of s->d. */
void sv_fg_during(const sv_solution *s, double theta, double *f, double *g);

/* The limits of the closed form's algebra: past each, sv_solve refuses the
   case with a message naming the equation, rather than print a number that
   rounding has decided.
   SV_MODES_INDEPENDENT: |1 - alpha_p alpha_v| of (48) at or below it: the
     two modes are not independent (tests/test_degenerate.c: at 1.8e-8 a
     constructed pair came out with omega_p^2 50 % off; >= 0.99 on every
     random spacecraft and Cases 1-8); also the inversion of (40) for the
     free amplitudes, which divides by the same number.
   SV_SHAPE_DENOM_REL: a denominator of (43) below this fraction of its two
     terms is a few ulps of them: alpha_p, alpha_v would be rounding noise.
   SV_STATIC_DET_REL: the determinant of (53) relative to its two products,
     the same rule for the static offset A13*, A23*.
   SV_RESONANCE_REL: Delta_i of (44)-(45) relative to |a d| + |b c| below
     it: the forced amplitudes would carry a relative rounding error above
     1e-6 (1e-16 / 1e-10); the case is resonant (near-resonance warns far
     earlier, validity.h SV_NEAR_RESONANCE).
   SV_QUAD_MAX_PANELS: (49)'s Gauss-Legendre panels, one per period of the
     fastest component over the slew: more than 1e7 periods (a beam of r_v
     near 1e9 over a slew) cannot be averaged at this cost. */
#define SV_MODES_INDEPENDENT 1e-6
#define SV_SHAPE_DENOM_REL 1e-14
#define SV_STATIC_DET_REL 1e-12
#define SV_RESONANCE_REL 1e-10
#define SV_QUAD_MAX_PANELS 1e7

#endif
