/* trace.c -- the teaching trace (see trace.h). */
#include "trace.h"
#include "compare.h"
#include "selfcheck.h"
#include "printer.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    sv_buf *b;
    int tex, step;
} tr;

static void head(tr *t, const char *eqs, const char *title, const char *what, const char *texwhat)
{
    t->step++;
    if (t->tex)
        sv_buf_printf(t->b, "\n\\paragraph{Step %d: %s, %s.} %s\n", t->step, title, eqs, texwhat);
    else
        sv_buf_printf(t->b, "\nStep %d  %s  %s\n  %s\n", t->step, eqs, title, what);
}

/* a value: text name, TeX name */
static void val(tr *t, const char *name, const char *texname, double v)
{
    if (t->tex)
        sv_buf_printf(t->b, "$%s = %.6g$\\quad\n", texname, v == 0 ? 0.0 : v);
    else
        sv_buf_printf(t->b, "  %-14s = %.10g\n", name, v == 0 ? 0.0 : v);
}

static void check(tr *t, const char *what, double v)
{
    if (t->tex) {
        sv_buf_printf(t->b, "\n\n\\noindent\\emph{Check:} %s: ", what);
        sv_tex_number(t->b, v, 3);
        sv_buf_puts(t->b, ".\n");
    } else
        sv_buf_printf(t->b, "  check: %s: %.3g\n", what, v);
}

/* the closed forms psi, u of (51) (after = 0) or (52) (after = 1) */
static void forms(tr *t, const sv_solution *s, int after)
{
    sv_style st = t->tex ? SV_STYLE_TEX : SV_STYLE_UNICODE;
    sv_buf_puts(t->b, t->tex ? "\\begin{align*}\n  &" : "  ");
    sv_print_expression(t->b, s, after, 0, st);
    sv_buf_puts(t->b, t->tex ? "\\\\\n  &" : "\n  ");
    sv_print_expression(t->b, s, after, 1, st);
    sv_buf_puts(t->b, t->tex ? "\n\\end{align*}\n" : "\n");
}

static double detKM(const sv_linear *L, double w)
{
    double w2 = w * w;
    return (L->C13 - w2 * L->C11) * (L->C24 - w2 * L->C22) - (L->C14 - w2 * L->C12) * (L->C23 - w2 * L->C21);
}

static void matrices(tr *t, const sv_linear *L, int star)
{
    const char *sfx = star ? "*" : "";
    char n[32], x[32];
    const char *nm[8] = {"C11", "C12", "C13", "C14", "C21", "C22", "C23", "C24"};
    double v[8] = {L->C11, L->C12, L->C13, L->C14, L->C21, L->C22, L->C23, L->C24};
    for (int i = 0; i < 8; i++) {
        snprintf(n, sizeof n, "%s%s", nm[i], sfx);
        snprintf(x, sizeof x, "C^{%s}_{%c%c}", star ? "*" : "", nm[i][1], nm[i][2]);
        val(t, n, x, v[i]);
    }
}

int sv_trace(sv_buf *b, const sv_solution *s, int tex, sv_error *err)
{
    tr t = {b, tex, 0};
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const sv_linear *L = &d->lin;
    const sv_after *a = &s->a;
    double w = c->dalpha / c->dtheta;
    if (!tex)
        sv_buf_printf(b, "%s\nButenin's method step by step (radians as used: Dtheta = %.10g, Dalpha = %.10g)\n",
                      c->title, c->dtheta, c->dalpha);

    head(&t, "(17)-(19)", "equilibrium pitch during the slew",
         "The average gravitational moment over the slew (u terms ignored) vanishes at psi0; the "
         "averages of sin alpha, cos alpha are taken with alpha uniform over the slew.",
         "The average gravitational moment over the slew (terms in $u$ ignored) vanishes at $\\psi_0$; the "
         "averages of $\\sin\\alpha$, $\\cos\\alpha$ are taken with $\\alpha$ uniform over the slew.");
    sv_means mn;
    sv_slew_means(c, 0, &mn);
    val(&t, "mean sin a", "\\overline{\\sin\\alpha}", mn.s);
    val(&t, "mean cos a", "\\overline{\\cos\\alpha}", mn.c);
    val(&t, "psi0", "\\psi_0", L->psi0);
    {
        /* the averaged moment S0 of (25) at psi0, by its own formula */
        const double e = c->eps, el = c->eps_l, k = s->k.k, e3 = s->k.eps3;
        double m = (c->J02 - c->J01 + k * (1 + el * mn.c) + e * el * el * e3 * mn.c2) * sin(2 * L->psi0) +
                   (k * el * mn.s + e * el * el * e3 * mn.s2) * cos(2 * L->psi0);
        check(&t, tex ? "average gravitational moment at $\\psi_0$" : "average gravitational moment at psi0", m);
    }

    head(&t, "(22)", "inertia matrix", "C11 uses the slew average of cos alpha; the u term of the psi'' coefficient goes into f.",
         "$C_{11}$ uses the slew average of $\\cos\\alpha$; the $u$ term of the coefficient of $\\psi''$ goes into $f$.");
    val(&t, "C11", "C_{11}", L->C11); val(&t, "C12", "C_{12}", L->C12);
    val(&t, "C21", "C_{21}", L->C21); val(&t, "C22", "C_{22}", L->C22);
    check(&t, tex ? "$C_{12} - (\\epsilon\\epsilon_l/2)C_{21}$ (symmetry)" : "C12 - (eps eps_l/2) C21 (symmetry)",
          L->C12 - c->eps * c->eps_l / 2 * L->C21);

    head(&t, "(23)-(27)", "stiffness matrix",
         "sin 2psi, cos 2psi expanded about psi0 with (24); the coefficients of psi~ and u, averaged over the slew.",
         "$\\sin 2\\psi$, $\\cos 2\\psi$ expanded about $\\psi_0$ with (24); the coefficients of $\\tilde\\psi$ and $u$, averaged over the slew.");
    val(&t, "C13", "C_{13}", L->C13); val(&t, "C14", "C_{14}", L->C14);
    val(&t, "C23", "C_{23}", L->C23); val(&t, "C24", "C_{24}", L->C24);
    check(&t, tex ? "largest relative difference from the Jacobian of the exact (12)-(13) at $(\\psi_0, 0)$, averaged over the slew (numerical)"
                  : "largest relative difference from the Jacobian of the exact (12)-(13) at (psi0, 0), averaged over the slew (numerical)",
          sv_stiffness_check(s));

    head(&t, "(28)-(31)", "forcing components",
         "With alpha' and alpha'' of (28) and alpha linearised (29), the terms free of psi~ and u are seven sinusoids.",
         "With $\\alpha'$, $\\alpha''$ of (28) and $\\alpha$ linearised as in (29), the terms free of $\\tilde\\psi$ and $u$ are seven sinusoids $D_i\\sin(\\omega_i\\theta+\\gamma_i)$.");
    if (tex)
        sv_buf_puts(b, "\n\\begin{center}\\small\\begin{tabular}{rrrrr}\\toprule $i$ & $\\omega_i$ & $\\gamma_i$ & $D_{1i}$ & $D_{2i}$\\\\\\midrule\n");
    double closest = HUGE_VAL;
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        if (tex)
            sv_buf_printf(b, "%d & %.6g & %.6g & %.6g & %.6g\\\\\n", f->i, f->omega, f->gamma == 0 ? 0.0 : f->gamma, f->D1, f->D2 == 0 ? 0.0 : f->D2);
        else
            sv_buf_printf(b, "  i=%d  omega=%-12.8g gamma=%-12.8g D1=%-14.8g D2=%.8g\n", f->i, f->omega, f->gamma == 0 ? 0.0 : f->gamma, f->D1, f->D2 == 0 ? 0.0 : f->D2);
    }
    if (tex)
        sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    check(&t, tex ? "the exact (13) at rest at $\\psi_0$ minus $\\sum_i D_{2i}\\sin(\\omega_i\\theta+\\gamma_i)$, max over the slew"
                  : "the exact (13) at rest at psi0 minus sum D2i sin(omega_i theta + gamma_i), max over the slew",
          sv_forcing_residual(s, 1));
    check(&t, tex ? "the same for (12), the dropped $\\frac14 k\\epsilon_l(\\Delta\\alpha/\\Delta\\theta)^2\\sin\\alpha\\cos(4\\pi\\theta/\\Delta\\theta)$ added back"
                  : "the same for (12), the dropped (1/4) k eps_l w^2 sin(alpha) cos(4 pi theta/Dtheta) added back",
          sv_forcing_residual(s, 0));
    (void)w;

    head(&t, "(41)-(43), (48)", "natural frequencies and mode shapes",
         "Roots of det(K - omega^2 M) = 0; alpha_v (corrected) and alpha_p are the cross components of the p and v modes.",
         "Roots of $\\det(K-\\omega^2M)=0$; $\\alpha_v$ (corrected (43)) and $\\alpha_p$ are the cross components of the pitch and vibration modes.");
    val(&t, "omega_p", "\\omega_p", L->omega_p); val(&t, "omega_v", "\\omega_v", L->omega_v);
    val(&t, "alpha_p", "\\alpha_p", L->alpha_p); val(&t, "alpha_v", "\\alpha_v", L->alpha_v);
    val(&t, "Delta", "\\Delta", L->Delta);
    double sc = fabs(L->C13 * L->C24) + fabs(L->C14 * L->C23);
    check(&t, tex ? "$|\\det(K-\\omega^2M)|$ at $\\omega_p$, $\\omega_v$ (relative)" : "|det(K - w^2 M)| at omega_p, omega_v (relative)",
          fmax(fabs(detKM(L, L->omega_p)) / sc, fabs(detKM(L, L->omega_v)) / (sc * L->omega_v * L->omega_v)));
    for (int i = 0; i < SV_NFORCE; i++)
        if (d->f[i].omega > 0)
            closest = fmin(closest, fmin(fabs(d->f[i].omega / L->omega_p - 1), fabs(d->f[i].omega / L->omega_v - 1)));
    check(&t, tex ? "closest forcing frequency to $\\omega_p$ or $\\omega_v$ (relative distance)" : "closest forcing frequency to omega_p or omega_v (relative distance)", closest);

    head(&t, "(44)-(45)", "forced amplitudes", "Each forcing component answers at its own frequency: (K - omega_i^2 M) A_i = D_i.",
         "Each forcing component answers at its own frequency: $(K-\\omega_i^2M)A_i = D_i$.");
    double worst = 0;
    if (tex)
        sv_buf_puts(b, "\n\\begin{center}\\small\\begin{tabular}{rrrr}\\toprule $i$ & $\\Delta_i$ & $A_{1i}$ & $A_{2i}$\\\\\\midrule\n");
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        double w2 = f->omega * f->omega;
        double e1 = (L->C13 - w2 * L->C11) * f->A1 + (L->C14 - w2 * L->C12) * f->A2 - f->D1;
        double e2 = (L->C23 - w2 * L->C21) * f->A1 + (L->C24 - w2 * L->C22) * f->A2 - f->D2;
        worst = fmax(worst, (fabs(e1) + fabs(e2)) / (fabs(f->D1) + fabs(f->D2)));
        if (tex)
            sv_buf_printf(b, "%d & %.6g & %.6g & %.6g\\\\\n", f->i, f->Delta, f->A1, f->A2);
        else
            sv_buf_printf(b, "  i=%d  Delta_i=%-14.8g A1=%-14.8g A2=%.8g\n", f->i, f->Delta, f->A1, f->A2);
    }
    if (tex)
        sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    check(&t, "largest relative residual of the forced systems", worst);

    head(&t, "(40) at theta = 0", "initial amplitudes and phases",
         "Remove the forced part from psi~(0), u(0) and their velocities, then invert the two modes (velocity form).",
         "Remove the forced part from $\\tilde\\psi(0)$, $u(0)$ and their velocities, then invert the two modes (Butenin's velocity form).");
    val(&t, "A_p(0)", "A_p(0)", d->A_p0); val(&t, "gamma_p(0)", "\\gamma_p(0)", d->gamma_p0);
    val(&t, "A_v(0)", "A_v(0)", d->A_v0); val(&t, "gamma_v(0)", "\\gamma_v(0)", d->gamma_v0);
    double y0[4];
    sv_linear_form(s, 0, y0);
    check(&t, tex ? "largest difference of (40) at $\\theta=0$ from $\\psi(0),\\psi'(0),u(0),u'(0)$" : "largest difference of (40) at theta = 0 from the initial state",
          fmax(fmax(fabs(y0[0] - c->psi_init), fabs(y0[1] - c->dpsi_init)), fmax(fabs(y0[2] - c->u_init), fabs(y0[3] - c->du_init))));

    head(&t, "(46)-(50)", "variation of parameters",
         "f, g of (32)-(33) evaluated on (40), multiplied by sin/cos of the free phases and averaged over the slew (GSL quadrature).",
         "$f$, $g$ of (32)-(33) evaluated on (40), multiplied by $\\sin\\tau$, $\\cos\\tau$ of the free phases and averaged over the slew (GSL quadrature); then (50).");
    const char *fn[4] = {"F1", "F2", "F3", "F4"}, *gn[4] = {"G1", "G2", "G3", "G4"};
    const char *fx[4] = {"F_1", "F_2", "F_3", "F_4"}, *gx[4] = {"G_1", "G_2", "G_3", "G_4"};
    for (int i = 0; i < 4; i++) val(&t, fn[i], fx[i], d->F[i]);
    for (int i = 0; i < 4; i++) val(&t, gn[i], gx[i], d->G[i]);
    val(&t, "A'_p", "A'_p", d->dA_p); val(&t, "gamma'_p", "\\gamma'_p", d->dgamma_p);
    val(&t, "A'_v", "A'_v", d->dA_v); val(&t, "gamma'_v", "\\gamma'_v", d->dgamma_v);
    check(&t, tex ? "relative change of $A_p$ over the slew, $A'_p\\Delta\\theta/A_p(0)$ (slowly varying?)" : "relative change of A_p over the slew, A'_p Dtheta/A_p(0)",
          d->A_p0 > 0 ? d->dA_p * c->dtheta / d->A_p0 : 0.0);

    head(&t, "(51)", "closed form during the slew", "The free modes with linearly varying amplitudes and shifted frequencies, plus the forced terms.",
         "The free modes with linearly varying amplitudes and shifted frequencies, plus the forced terms ($\\psi$ total pitch).");
    forms(&t, s, 0);
    sv_integ_opts io = {.stepper = "rk8pd", .tol = 1e-10, .max_steps = 0};
    sv_comparison cmp;
    if (sv_compare(s, &io, c->dtheta, 401, 0, &cmp, err))
        return -1;
    check(&t, tex ? "largest error of (51) against the numerical solution of (12)-(13), $\\psi$ and $u$" : "largest error of (51) against the numerical solution of (12)-(13), psi and u",
          fmax(cmp.psi.max, cmp.u.max));

    head(&t, "(17), (20), (35)-(37), (52)-(53)", "after the slew",
         "The same steps with alpha = alpha_f; the static offset (53); the free amplitudes from the state of (51) at theta = Dtheta; "
         "the frequency shifts from f*, g* averaged over both free phases.",
         "The same steps with $\\alpha=\\alpha_f$; the static offset (53); the free amplitudes from the state of (51) at $\\theta=\\Delta\\theta$; "
         "the frequency shifts from $f^*$, $g^*$ of (38)-(39) averaged over both free phases.");
    val(&t, "psi0*", "\\psi_0^*", a->lin.psi0);
    matrices(&t, &a->lin, 1);
    val(&t, "D23*", "D_{23}^*", a->D23); val(&t, "A13*", "A_{13}^*", a->A13); val(&t, "A23*", "A_{23}^*", a->A23);
    val(&t, "omega_p*", "\\omega_p^*", a->lin.omega_p); val(&t, "omega_v*", "\\omega_v^*", a->lin.omega_v);
    val(&t, "alpha_p*", "\\alpha_p^*", a->lin.alpha_p); val(&t, "alpha_v*", "\\alpha_v^*", a->lin.alpha_v);
    val(&t, "A_p*", "A_p^*", a->A_p); val(&t, "gamma_p*", "\\gamma_p^*", a->gamma_p);
    val(&t, "A_v*", "A_v^*", a->A_v); val(&t, "gamma_v*", "\\gamma_v^*", a->gamma_v);
    val(&t, "gamma'_p*", "\\gamma'^*_p", a->dgamma_p); val(&t, "gamma'_v*", "\\gamma'^*_v", a->dgamma_v);
    check(&t, tex ? "$A'^*_p$, $A'^*_v$ (the paper: they vanish), larger of the two" : "A'*_p, A'*_v (the paper: they vanish), larger of the two",
          fmax(fabs(a->dA_p), fabs(a->dA_v)));
    double eqd;
    if (sv_equilibrium_check(s, &eqd, err))
        return -1;
    check(&t, tex ? "exact equilibrium of (14)-(15) minus $(\\psi_0^*+A_{13}^*, A_{23}^*)$, larger component" : "exact equilibrium of (14)-(15) minus (psi0* + A13*, A23*), larger component",
          eqd);
    forms(&t, s, 1);
    return 0;
}
