/* SPDX-License-Identifier: GPL-3.0-or-later */
/* validity.c -- assumption checks (see validity.h). */
#include "validity.h"
#include "model/model.h"
#include <gsl/gsl_math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    sv_warning *w;
    int n, max;
    const sv_out_scale *k; /* a [physical] case's units out (NULL: none) */
} warnings;

/* " (X Hz)" of a frequency w per radian of theta for a [physical] case's
   units out, else "" */
static const char *hz(const warnings *ws, double w, char *buf, size_t n)
{
    buf[0] = '\0';
    if (ws->k)
        snprintf(buf, n, " (%.6g %s)", sv_out(ws->k, SV_OUT_HZ, w), sv_out_word(SV_OUT_HZ));
    return buf;
}

static void add(warnings *ws, const char *code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void add(warnings *ws, const char *code, const char *fmt, ...)
{
    if (ws->n >= ws->max)
        return;
    sv_warning *w = &ws->w[ws->n++];
    w->code = code;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->text, sizeof w->text, fmt, ap);
    va_end(ap);
}

/* The a-posteriori error estimate of the closed form over [0, end] (see
 * validity.h).  The exact equations evaluated on the closed form y_c leave
 * an acceleration residual a(theta) = y_c'' - acc(theta, y_c) (acc from
 * (12)-(15)); the error e = y_c - y then obeys, to first order,
 * e'' + K e = a with K = Phi diag(omega_p^2, omega_v^2) Phi^-1 and Phi the
 * modes of (43), [1 alpha_p; alpha_v 1] (the columns of (51)/(52)).  So it is
 * solved in modal coordinates q = Phi^-1 e, r = Phi^-1 a, mode by mode:
 *   q(t) = q(t0) cos(w tau) + q'(t0) sin(w tau)/w + int_t0^t sin(w (t - s))/w r(s) ds,
 * tau = t - t0, and e = Phi q.  (In physical coordinates psi and u each
 * with one frequency, the pitch-mode part alpha_v r_p of the u residual was
 * integrated at omega_v and the vibration-mode part alpha_p r_v of the psi
 * residual at omega_p: slow residuals of the stiff mode, which its own
 * frequency would have held to r/omega^2, were accumulated as by the soft
 * one.)  Two phases: during the slew the modes of (51) (s->d.lin) from the
 * closed form's mismatch with the initial state (where the slow form is the
 * closed form, s->sf.on, its own slowly varying modes: slow_start,
 * slow_step; validity.h); after it those of (52)
 * (s->a.lin) from the error at Delta theta plus the jump where (52) takes
 * over from (51) (the velocity form).  The trapezoid rule on a sampling of
 * compare's density (>= 20 points per period of the fastest component) with
 * Delta theta a sample.  est = max |e|; amp = half the closed form's
 * peak-to-peak. */
typedef struct {
    const sv_linear *L;
    double t0, q0[2], dq0[2], C[2], S[2], prev[2][2];
    /* the slow form's phase (NULL: the constant modes of L) */
    const sv_slowform *F;
    double E0[2], dE0[2], ph0[2];
} modal;

/* The slowly varying free modes of the slow form (slowform.h, --form
   improved during the slew): mode k is W_k(theta) sin / cos phi_k(theta),
   phi_k = int omega_k(alpha(t)) dt, W_k the WKB amplitude; v = {W, W', phi,
   phi'} (theta-derivatives). */
static void slow_basis(const sv_slowform *F, int k, double t, double v[4])
{
    double W[3], ph[3];
    sv_poly_eval3(F->w[k], F->nw, t / F->T, W);
    sv_poly_eval3(F->phi[k], F->nphi, t / F->T, ph);
    v[0] = W[0];
    v[1] = W[1] / F->T;
    v[2] = ph[0];
    v[3] = ph[1] / F->T;
}

/* The same error in the slow form's own modes (its shapes alpha_p(s),
   alpha_v(s) and phases; the state <-> modes conversion is the form's own,
   sv_slowform_to_modes / sv_slowform_from_modes): q_k'' + omega_k(theta)^2
   q_k = r_k, r = Phi(s)^-1 a, solved by the slowly varying Green's function
   the form itself is built with (slowfreq.h step 3), q_k(t) = W_k(t) int
   r_k(s) sin(phi_k(t) - phi_k(s)) / (W_k(s) phi_k'(s)) ds, plus the free
   motion W_k (E cos + E'/phi' sin) of the phase change from the mismatch at
   t0.  With omega and the shapes constant and W = 1 it is
   modal_start/modal_step's solution. */
static void slow_start(modal *d, const sv_slowform *F, double t0, const double e[2], const double de[2])
{
    *d = (modal){.F = F, .t0 = t0};
    double q0[2], dq0[2];
    sv_slowform_to_modes(F, t0, e, de, q0, dq0);
    for (int k = 0; k < 2; k++) {
        double v[4];
        slow_basis(F, k, t0, v);
        d->ph0[k] = v[2];
        d->E0[k] = q0[k] / v[0];
        /* E' / phi' at t0: q' = W' E + W E' */
        d->dE0[k] = (dq0[k] - v[1] * d->E0[k]) / (v[0] * v[3]);
    }
}

static void slow_step(modal *d, double t, double h, int first, const double a[2], double e[2], double de[2])
{
    double av[3], ap[3];
    sv_slowform_shapes(d->F, t, av, ap);
    const double det = 1 - ap[0] * av[0];
    const double r[2] = {(a[0] - ap[0] * a[1]) / det, (a[1] - av[0] * a[0]) / det};
    double q[2], dq[2];
    for (int k = 0; k < 2; k++) {
        double v[4];
        slow_basis(d->F, k, t, v);
        const double sn = sin(v[2]), cs = cos(v[2]), rho = r[k] / (v[0] * v[3]), fc = rho * cs, fs = rho * sn;
        if (!first) {
            d->C[k] += 0.5 * h * (d->prev[k][0] + fc);
            d->S[k] += 0.5 * h * (d->prev[k][1] + fs);
        }
        d->prev[k][0] = fc;
        d->prev[k][1] = fs;
        const double dph = v[2] - d->ph0[k], c1 = cos(dph), s1 = sin(dph);
        const double E = d->E0[k] * c1 + d->dE0[k] * s1 + sn * d->C[k] - cs * d->S[k];
        const double Ec = -d->E0[k] * s1 + d->dE0[k] * c1 + cs * d->C[k] + sn * d->S[k];
        q[k] = v[0] * E;
        dq[k] = v[1] * E + v[0] * v[3] * Ec;
    }
    sv_slowform_from_modes(d->F, t, q, dq, e, de);
}

static void modal_start(modal *d, const sv_linear *L, double t0, const double e[2], const double de[2])
{
    const double det = 1 - L->alpha_p * L->alpha_v; /* (48): nonzero, sv_linear_modes */
    *d = (modal){.L = L, .t0 = t0};
    d->q0[0] = (e[0] - L->alpha_p * e[1]) / det;
    d->q0[1] = (e[1] - L->alpha_v * e[0]) / det;
    d->dq0[0] = (de[0] - L->alpha_p * de[1]) / det;
    d->dq0[1] = (de[1] - L->alpha_v * de[0]) / det;
}

/* add the residual a at t (first = first sample of the phase), give e, e' there */
static void const_step(modal *d, double t, double h, int first, const double a[2], double e[2], double de[2])
{
    const sv_linear *L = d->L;
    const double det = 1 - L->alpha_p * L->alpha_v, w[2] = {L->omega_p, L->omega_v};
    const double r[2] = {(a[0] - L->alpha_p * a[1]) / det, (a[1] - L->alpha_v * a[0]) / det};
    double q[2], dq[2];
    for (int k = 0; k < 2; k++) {
        double cs = cos(w[k] * (t - d->t0)), sn = sin(w[k] * (t - d->t0)), fc = r[k] * cs, fs = r[k] * sn;
        if (!first) {
            d->C[k] += 0.5 * h * (d->prev[k][0] + fc);
            d->S[k] += 0.5 * h * (d->prev[k][1] + fs);
        }
        d->prev[k][0] = fc;
        d->prev[k][1] = fs;
        q[k] = d->q0[k] * cs + d->dq0[k] * sn / w[k] + (sn * d->C[k] - cs * d->S[k]) / w[k];
        dq[k] = -d->q0[k] * w[k] * sn + d->dq0[k] * cs + cs * d->C[k] + sn * d->S[k];
    }
    e[0] = q[0] + L->alpha_p * q[1];
    e[1] = L->alpha_v * q[0] + q[1];
    de[0] = dq[0] + L->alpha_p * dq[1];
    de[1] = L->alpha_v * dq[0] + dq[1];
}

static void modal_step(modal *d, double t, double h, int first, const double a[2], double e[2], double de[2])
{
    if (d->F)
        slow_step(d, t, h, first, a, e, de);
    else
        const_step(d, t, h, first, a, e, de);
}

/* One part of the estimate: the residual a = acc_ref(y_c) - acc_m(y_c) on
   the closed form y_c, acc_ref the closed form's own acceleration (ref =
   NULL: with its mismatch at theta = 0 and its jump at Delta theta, the
   error of the method) or the right-hand side of the equations ref (zero
   start, no jump: the error of using ref's equations for m's); est the
   largest |e| of the modal solution, amp half the closed form's
   peak-to-peak.  Returns -1 if an equation could not be set up. */
static int estimate_part(const sv_solution *s, const sv_eqs *ref, const sv_eqs *m, double end, double est[2],
                         double amp[2])
{
    const sv_case *c = &s->c;
    long n = sv_compare_points(s, end, 401);
    if (n > SV_RESIDUAL_MAXPOINTS)
        n = SV_RESIDUAL_MAXPOINTS;
    const double split = fmin(c->dtheta, end);
    /* samples per phase, the density of n points on [0, end] */
    const long n1 = 2 + (long)ceil((double)(n - 1) * split / end), n2 = 2 + (long)ceil((double)(n - 1) * (end - split) / end);
    double y0[4];
    sv_closed_form(s, 0, y0);
    double e[2] = {0, 0}, de[2] = {0, 0};
    if (!ref) {
        e[0] = y0[0] - c->psi_init;
        e[1] = y0[2] - c->u_init;
        de[0] = y0[1] - c->dpsi_init;
        de[1] = y0[3] - c->du_init;
    }
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    est[0] = est[1] = 0;
    modal d;
    /* during the slew: the slow form's own modes where it is the form (its
       slowly varying frequencies), else the constant ones of (51) */
    if (s->sf.on)
        slow_start(&d, &s->sf, 0, e, de);
    else
        modal_start(&d, &s->d.lin, 0, e, de);
    for (int phase = 0; phase < 2; phase++) {
        const double t0 = phase ? split : 0, t1 = phase ? end : split;
        const long np = phase ? n2 : n1;
        const double h = (t1 - t0) / (double)(np - 1);
        if (phase) {
            if (!(end > split))
                break;
            /* the jump where (52) takes over from (51) */
            double yb[4], ya[4];
            sv_closed_form(s, split, yb);
            sv_closed_form(s, nextafter(split, HUGE_VAL), ya);
            for (int k = 0; k < 2 && !ref; k++) {
                e[k] += ya[2 * k] - yb[2 * k];
                de[k] += ya[2 * k + 1] - yb[2 * k + 1];
            }
            modal_start(&d, &s->a.lin, split, e, de);
        }
        for (long j = 0; j < np; j++) {
            double th = j == np - 1 ? t1 : t0 + h * (double)j, y[4], acc[2] = {0, 0}, ex[2] = {0, 0};
            if (phase && j == 0)
                th = nextafter(split, HUGE_VAL); /* the after-slew side of Delta theta */
            sv_closed_form(s, th, y);
            int fail = sv_eqs_acc(m, phase, th, y, ex);
            if (ref)
                fail |= sv_eqs_acc(ref, phase, th, y, acc);
            else
                sv_closed_form_acc(s, th, acc);
            double a[2];
            for (int k = 0; k < 2; k++)
                a[k] = fail ? HUGE_VAL : acc[k] - ex[k];
            modal_step(&d, th, h, j == 0, a, e, de);
            for (int k = 0; k < 2; k++) {
                est[k] = fmax(est[k], gsl_finite(e[k]) ? fabs(e[k]) : HUGE_VAL);
                lo[k] = fmin(lo[k], y[2 * k]);
                hi[k] = fmax(hi[k], y[2 * k]);
            }
        }
    }
    for (int k = 0; k < 2; k++)
        amp[k] = 0.5 * (hi[k] - lo[k]);
    return 0;
}

void sv_validity_estimate_on(const sv_solution *s, sv_eom_kind eqs, double end, double est[2], double amp[2])
{
    /* the equations the closed form is held against: its own model's row
       of the table (the paper's (12)-(15) or the derived ones).  Held
       against another model's (the full model, every term of T and V, for
       the derived closed form of --model full), the error is bounded by two
       parts without letting them cancel: the method's on its own equations,
       plus what its equations leave out, the residual acc_own(y_c) -
       acc_eqs(y_c) driven through the same modes */
    sv_eqs own, m;
    sv_error err;
    double e2[2], a2[2];
    if (sv_eqs_init(&own, &s->c, s->opts.model, 1, &err) || estimate_part(s, NULL, &own, end, est, amp) ||
        (eqs != s->opts.model &&
         (sv_eqs_init(&m, &s->c, eqs, 1, &err) || estimate_part(s, &own, &m, end, e2, a2)))) {
        est[0] = est[1] = amp[0] = amp[1] = HUGE_VAL;
        return;
    }
    if (eqs != s->opts.model)
        for (int k = 0; k < 2; k++)
            est[k] += e2[k];
}

double sv_resonance_distance(double w, double omega_p, double omega_v)
{
    return fmin(fabs(w / omega_p - 1), fabs(w / omega_v - 1));
}

/* the size of (51) during the slew and of (52) after it (the rules
   large-pitch, large-vibration and their -after forms) */
/* during = 0 (the slow form): the after-slew pitch rule only -- over one
   orbit (sweep --random 400 --seed 1 --to orbit) large-pitch-after flagged
   183 bad slow forms and 1 good one, large-vibration-after 5 bad (none
   alone) and 9 good */
static void size_rules(const sv_solution *s, warnings *ws, int during)
{
    const sv_linear *L = &s->d.lin;
    const sv_after *A = &s->a;
    if (during) {
        /* the size of (51) during the slew (sampled, >= 20 points per period) */
        double mp = 0, mu = 0;
        long n = sv_compare_points(s, s->c.dtheta, 401);
        if (n > SV_RESIDUAL_MAXPOINTS)
            n = SV_RESIDUAL_MAXPOINTS;
        for (long j = 0; j < n; j++) {
            double y[4];
            sv_closed_form(s, s->c.dtheta * (double)j / (double)(n - 1), y);
            mp = fmax(mp, fabs(y[0] - L->psi0));
            mu = fmax(mu, fabs(y[2]));
        }
        if (!(mp <= SV_SMALL_MAX))
            add(ws, "large-pitch", "large pitch: max |psi~| = %.4g rad during the slew exceeds %.2g (expansions (24) assume small psi~)", mp, SV_SMALL_MAX);
        if (!(mu <= SV_SMALL_MAX))
            add(ws, "large-vibration", "large vibration: max |u| = %.4g during the slew exceeds %.2g", mu, SV_SMALL_MAX);
    }
    /* the size of (52) after it: its amplitudes bound |psi - psi0*|, |u| */
    double pa = fabs(A->A13) + A->A_p + fabs(A->lin.alpha_p) * A->A_v;
    double ua = fabs(A->A23) + fabs(A->lin.alpha_v) * A->A_p + A->A_v;
    if (!(pa <= SV_SMALL_MAX))
        add(ws, "large-pitch-after", "large pitch after the slew: |A13*| + A_p* + |alpha_p*| A_v* = %.4g rad of (52) exceeds %.2g (expansions (24) about psi0*)", pa, SV_SMALL_MAX);
    if (during && !(ua <= SV_SMALL_MAX))
        add(ws, "large-vibration-after", "large vibration after the slew: |A23*| + |alpha_v*| A_p* + A_v* = %.4g of (52) exceeds %.2g", ua, SV_SMALL_MAX);
}

int sv_validity_check(const sv_solution *s, sv_warning out[], int max)
{
    return sv_validity_check_on(s, s->opts.model, out, max);
}

int sv_validity_check_on(const sv_solution *s, sv_eom_kind eqs, sv_warning out[], int max)
{
    return sv_validity_check_span(s, eqs, 0, out, max);
}

int sv_validity_check_span(const sv_solution *s, sv_eom_kind eqs, double end, sv_warning out[], int max)
{
    return sv_validity_check_units(s, eqs, end, NULL, out, max);
}

int sv_validity_check_units(const sv_solution *s, sv_eom_kind eqs, double end, const sv_out_scale *k, sv_warning out[],
                            int max)
{
    /* the span the command reports (issue 26.8: compare --to orbit was
       judged over the slew and 1/12 orbit only); 0: that default */
    const double dflt = s->c.dtheta + M_PI / 6;
    if (!(end > dflt))
        end = dflt; /* at least the slew and 1/12 orbit after it */
    warnings ws = {out, 0, max, k};
    const sv_linear *L = &s->d.lin;
    if (s->sf.off[0]) /* --form improved fell back (improved.h) */
        add(&ws, "slow-form", "slow form not built: %s; the paper's form, (51) and (52)", s->sf.off);
    if (s->sf.on && !s->sf.torus_ok) /* issue 26.6: as the slow form's fallback, said */
        add(&ws, "torus", "after the slew the invariant torus did not converge (improved_torus.h): (52) keeps the "
                          "first-order rates of (38)-(39)");
    /* forcing near a natural frequency; |omega_i|: a negative Delta alpha
       gives negative omega_i, as resonant as their mirror */
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &s->d.f[i];
        if (f->omega == 0)
            continue;
        double w = fabs(f->omega);
        double dp = fabs(w / L->omega_p - 1), dv = fabs(w / L->omega_v - 1);
        if (sv_resonance_distance(w, L->omega_p, L->omega_v) < SV_NEAR_RESONANCE) {
            const double nat = dp < dv ? L->omega_p : L->omega_v;
            char h1[40], h2[40];
            add(&ws, "resonance", "near resonance: omega_%d = %.6g%s is within %.2g%% of %s = %.6g%s (Delta_%d = %.4g; forced and free terms nearly cancel)",
                f->i, f->omega, hz(&ws, f->omega, h1, sizeof h1), 100 * fmin(dp, dv), dp < dv ? "omega_p" : "omega_v", nat,
                hz(&ws, nat, h2, sizeof h2), f->i, f->Delta);
        }
    }
    /* the size rules are the paper form's (expansions (24) in (51)/(52)); the
       slow form (s->sf.on, --form improved on the derived equations) is
       judged by its residual alone: on 4 x 400 random spacecraft (sweep
       --random, seeds 1-4) they caught no bad slow form that the residual
       missed and made 10-21 of its 14-37 false flags (validity.h) */
    /* the slow form during the slew is expanded about its own moving
       equilibrium, so (51)'s |psi~| does not apply to it; after the slew it
       is (52) about psi0*, whose amplitude rules do (issue 26.8) */
    size_rules(s, &ws, !s->sf.on);
    /* (no rule on single terms: the former large-term rule, a printed term
       above SV_SMALL_MAX even where terms cancel, caught no bad closed form
       that the residual estimate missed on 6 x 400 random spacecraft and
       gave most of the false flags; issue 16) */
    /* the a-posteriori estimate */
    double est[2], amp[2];
    /* the default span, and the reported one where it is longer: each
       judged on its own (over one orbit the response grows, so the longer
       span alone missed bad forms the default one catches: seed 1, 221
       against 219 of 225) */
    const char *nm[2] = {"psi", "u"};
    for (int pass = end > dflt ? 0 : 1; pass < 2; pass++) { /* the reported span first */
        const double e = pass ? dflt : end;
        sv_validity_estimate_on(s, eqs, e, est, amp);
        char span[64] = "over the slew and 1/12 orbit after it";
        if (!pass)
            snprintf(span, sizeof span, "over theta 0 to %.4g", e);
        for (int k = 0; k < 2; k++) {
            const char *code = k ? "residual-u" : "residual-psi";
            int have = 0;
            for (int i = 0; i < ws.n; i++)
                have |= strcmp(ws.w[i].code, code) == 0;
            if (!have && !(est[k] <= SV_RESIDUAL_FRACTION * amp[k]))
                add(&ws, code,
                    "residual: the exact equations%s%s%s on the closed form estimate an error up to %.3g in %s %s, %.3g of its response %.3g",
                    eqs == SV_EOM_PAPER ? "" : " (", eqs == SV_EOM_PAPER ? "" : sv_eom_kind_name(eqs),
                    eqs == SV_EOM_PAPER ? "" : " model)", est[k], nm[k], span, amp[k] > 0 ? est[k] / amp[k] : HUGE_VAL, amp[k]);
        }
    }
    return ws.n;
}

int sv_validity_warnings_on(const sv_solution *s, sv_eom_kind eqs, char out[][256], int max)
{
    return sv_validity_warnings_span(s, eqs, 0, out, max);
}

int sv_validity_warnings_span(const sv_solution *s, sv_eom_kind eqs, double end, char out[][256], int max)
{
    return sv_validity_warnings_units(s, eqs, end, NULL, out, max);
}

int sv_validity_warnings_units(const sv_solution *s, sv_eom_kind eqs, double end, const sv_out_scale *k,
                               char out[][256], int max)
{
    sv_warning w[SV_MAXWARN];
    int n = sv_validity_check_units(s, eqs, end, k, w, max < SV_MAXWARN ? max : SV_MAXWARN);
    for (int i = 0; i < n; i++)
        memcpy(out[i], w[i].text, sizeof w[i].text);
    return n;
}

int sv_closed_form_bad_by(const sv_comparison *cmp, double f)
{
    return cmp->psi.max > f * cmp->psi.amplitude || cmp->u.max > f * cmp->u.amplitude;
}

int sv_closed_form_bad(const sv_comparison *cmp)
{
    return sv_closed_form_bad_by(cmp, SV_BAD_FRACTION);
}
