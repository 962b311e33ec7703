/* SPDX-License-Identifier: GPL-3.0-or-later */
/* trace.c -- the teaching trace (see trace.h). */
#include "trace.h"
#include "compare.h"
#include "checks/selfcheck.h"
#include "print/printer.h"
#include "validity.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    sv_buf *b;
    int tex, step;
    int explain, uni; /* --explain: formulas and thresholds; uni: Unicode symbols in text */
    int ascii;        /* --explain --ascii: plain ASCII everywhere */
} tr;

/* The paper's symbols in Unicode for the text trace: whole-word ASCII names
 * (psi0, omega_p, Dtheta, C13, ...) replaced, longest first. */
static const char *const UNI[][2] = {
    {"psi''", "ψ″"}, {"alpha''", "α″"}, {"u''", "u″"}, {"u'", "u′"}, {"+-", "±"},
    {"C_K - omega^2 C_M", "C_K − ω² C_M"}, {"C_K - omega_i^2 C_M", "C_K − ωᵢ² C_M"}, {"mean sin a", "mean(sin α)"}, {"mean cos a", "mean(cos α)"},
    {"omega3", "ω₃"}, {"omega4", "ω₄"}, {"omega5", "ω₅"}, {"omega6", "ω₆"}, {"omega7", "ω₇"}, {"omega8,9", "ω₈,₉"}, {"omega9", "ω₉"},
    {"F1,2", "F₁,₂"}, {"F3,4", "F₃,₄"}, {"int", "∫"}, {"mu_f", "μ_f"}, {"mu_g", "μ_g"}, {"A15", "A₁₅"}, {"A25", "A₂₅"},
    {"A'*_p", "A′*ₚ"}, {"A'*_v", "A′*ᵥ"}, {"D23*", "D₂₃*"}, {"A13*", "A₁₃*"}, {"A23*", "A₂₃*"},
    {"psi~'", "ψ̃′"}, {"psi~", "ψ̃"}, {"psi0*", "ψ₀*"}, {"psi0", "ψ₀"}, {"psi'", "ψ′"}, {"psi", "ψ"},
    {"omega_p", "ωₚ"}, {"omega_v", "ωᵥ"}, {"omega_i", "ωᵢ"}, {"omega", "ω"},
    {"gamma'_p", "γ′ₚ"}, {"gamma'_v", "γ′ᵥ"}, {"gamma_p", "γₚ"}, {"gamma_v", "γᵥ"}, {"gamma_i", "γᵢ"}, {"gamma", "γ"},
    {"alpha_p", "αₚ"}, {"alpha_v", "αᵥ"}, {"alpha_f", "α_f"}, {"alpha0", "α₀"}, {"alpha'", "α′"}, {"alpha", "α"},
    {"Dtheta", "Δθ"}, {"Dalpha", "Δα"}, {"Delta_i", "Δᵢ"}, {"Delta", "Δ"}, {"theta", "θ"},
    {"eps_l", "εₗ"}, {"eps3", "ε₃"}, {"eps4", "ε₄"}, {"eps", "ε"}, {"beta1", "β₁"}, {"beta2", "β₂"}, {"kappa", "κ"},
    {"tau1", "τ₁"}, {"tau2", "τ₂"}, {"tau", "τ"}, {"pi", "π"}, {"sum_i", "Σᵢ"}, {"r_v", "rᵥ"},
    {"A'_p", "A′ₚ"}, {"A'_v", "A′ᵥ"}, {"A_p", "Aₚ"}, {"A_v", "Aᵥ"}, {"A1i", "A₁ᵢ"}, {"A2i", "A₂ᵢ"},
    {"D1i", "D₁ᵢ"}, {"D2i", "D₂ᵢ"}, {"J01", "J̃₀₁"}, {"J02", "J̃₀₂"}, {"J03", "J̃₀₃"},
    {"C11", "C₁₁"}, {"C12", "C₁₂"}, {"C13", "C₁₃"}, {"C14", "C₁₄"}, {"C21", "C₂₁"}, {"C22", "C₂₂"}, {"C23", "C₂₃"}, {"C24", "C₂₄"},
    {"C_M", "C_M"}, {"C_K", "C_K"}, {"A_p*", "Aₚ*"}, {"A_v*", "Aᵥ*"}, {"gamma'_p*", "γ′ₚ*"}, {"gamma'_v*", "γ′ᵥ*"},
    {"gamma_p*", "γₚ*"}, {"gamma_v*", "γᵥ*"}, {"omega_p*", "ωₚ*"}, {"omega_v*", "ωᵥ*"}, {"alpha_p*", "αₚ*"}, {"alpha_v*", "αᵥ*"},
    {"C13*", "C₁₃*"}, {"C14*", "C₁₄*"}, {"C23*", "C₂₃*"}, {"C24*", "C₂₄*"},
    {"F1", "F₁"}, {"F2", "F₂"}, {"F3", "F₃"}, {"F4", "F₄"}, {"G1", "G₁"}, {"G2", "G₂"}, {"G3", "G₃"}, {"G4", "G₄"},
    {"^2", "²"}, {"<=", "≤"}, {">=", "≥"},
};

static int is_word(char ch) { return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z'); }

/* s with the names of UNI replaced, into out (always terminated) */
static const char *unicode(const char *s, char *out, size_t n)
{
    size_t o = 0;
    for (size_t i = 0; s[i] && o + 1 < n;) {
        size_t best = 0, bi = 0;
        for (size_t k = 0; k < sizeof UNI / sizeof UNI[0]; k++) {
            const char *key = UNI[k][0];
            size_t l = strlen(key);
            if (l > best && strncmp(s + i, key, l) == 0 && !(is_word(key[0]) && i > 0 && is_word(s[i - 1])) &&
                !(is_word(key[l - 1]) && is_word(s[i + l])))
                best = l, bi = k;
        }
        if (best) {
            size_t l = strlen(UNI[bi][1]);
            if (o + l + 1 >= n)
                break;
            memcpy(out + o, UNI[bi][1], l);
            o += l;
            i += best;
        } else {
            out[o++] = s[i++];
        }
    }
    out[o] = '\0';
    return out;
}

/* text for the text trace: Unicode when asked */
#define TXT(t, s, buf) ((t)->uni ? unicode((s), (buf), sizeof (buf)) : (s))

static void head(tr *t, const char *eqs, const char *title, const char *what, const char *texwhat)
{
    t->step++;
    char u[1024];
    if (t->tex)
        sv_buf_printf(t->b, "\n\\paragraph{Step %d: %s, %s.} %s\n", t->step, title,
                      strcmp(eqs, "(40) at theta = 0") == 0 ? "(40) at $\\theta=0$" : eqs, texwhat);
    else
        sv_buf_printf(t->b, "\nStep %d  %s  %s\n  %s\n", t->step, eqs, title, TXT(t, what, u));
}

/* --explain: the step's formula, before its numbers (text in the paper's
   symbols, or ASCII; TeX as a display) */
static void formula(tr *t, const char *text, const char *tex)
{
    if (!t->explain)
        return;
    char u[1024];
    if (t->tex)
        sv_buf_printf(t->b, "\\[%s\\]\n", tex);
    else
        sv_buf_printf(t->b, "  formula: %s\n", TXT(t, text, u));
}

/* a value: text name, TeX name */
static void val(tr *t, const char *name, const char *texname, double v)
{
    char u[128];
    if (t->tex) {
        /* $name = number$, the number with 6 digits and x10^n */
        char num[64];
        snprintf(num, sizeof num, "%.6g", v == 0 ? 0.0 : v);
        char *e = strchr(num, 'e');
        if (e) {
            *e = '\0';
            sv_buf_printf(t->b, "$%s = %s\\times10^{%d}$\\quad\n", texname, num, atoi(e + 1));
        } else
            sv_buf_printf(t->b, "$%s = %s$\\quad\n", texname, num);
    } else if (t->uni) {
        /* pad by characters, not bytes */
        const char *n = unicode(name, u, sizeof u);
        size_t chars = 0;
        for (const char *p = n; *p; p++)
            chars += ((unsigned char)*p & 0xC0) != 0x80;
        sv_buf_printf(t->b, "  %s%*s = %.10g\n", n, chars < 14 ? (int)(14 - chars) : 0, "", v == 0 ? 0.0 : v);
    } else
        sv_buf_printf(t->b, "  %-14s = %.10g\n", name, v == 0 ? 0.0 : v);
}

/* a check; with --explain, the threshold it is judged by: `meaning` holds
   when |v| < limit (above = 0) or |v| >= limit (above = 1), so that "yes"
   always reads as good; limit 0: no threshold */
static void check_judged(tr *t, const char *what, double v, double limit, const char *meaning, int above)
{
    char u[1024];
    int judge = t->explain && limit > 0;
    int fin = gsl_finite(v); /* a quantity that is not a number is printed "undefined", never nan */
    int yes = fin && (above ? fabs(v) >= limit : fabs(v) < limit);
    if (t->tex) {
        sv_buf_printf(t->b, "\n\n\\noindent\\emph{Check:} %s: ", what);
        if (fin)
            sv_tex_number(t->b, v, 3);
        else
            sv_buf_puts(t->b, "undefined");
        if (judge) {
            sv_buf_printf(t->b, " (%s if %s ", meaning, above ? "at least" : "below");
            sv_tex_number(t->b, limit, 2);
            sv_buf_printf(t->b, ": \\textbf{%s})", yes ? "yes" : "no");
        }
        sv_buf_puts(t->b, ".\n");
    } else {
        if (fin)
            sv_buf_printf(t->b, "  check: %s: %.3g", TXT(t, what, u), v);
        else
            sv_buf_printf(t->b, "  check: %s: undefined", TXT(t, what, u));
        if (judge)
            sv_buf_printf(t->b, "  (%s if %s %.2g: %s)", meaning, above ? ">=" : "<", limit, yes ? "yes" : "no");
        sv_buf_puts(t->b, "\n");
    }
}

static void check_lim(tr *t, const char *what, double v, double limit, const char *meaning)
{
    check_judged(t, what, v, limit, meaning, 0);
}

static void check_above(tr *t, const char *what, double v, double limit, const char *meaning)
{
    check_judged(t, what, v, limit, meaning, 1);
}

/* a text table cell: name in the paper's symbols, padded to width characters */
static void cell(tr *t, const char *name, int width)
{
    char u[128];
    const char *n = TXT(t, name, u);
    int chars = 0;
    for (const char *p = n; *p; p++)
        chars += ((unsigned char)*p & 0xC0) != 0x80;
    sv_buf_printf(t->b, "%s%*s", n, chars < width ? width - chars : 1, "");
}

/* the closed forms psi, u of (51) (after = 0) or (52) (after = 1) */
static void forms(tr *t, const sv_solution *s, int after)
{
    sv_style st = t->tex ? SV_STYLE_TEX : t->ascii ? SV_STYLE_ASCII : SV_STYLE_UNICODE;
    sv_buf_puts(t->b, t->tex ? "\\begin{align*}\n  &" : "  ");
    sv_print_expression(t->b, s, after, 0, st, 4);
    sv_buf_puts(t->b, t->tex ? "\\\\\n  &" : "\n  ");
    sv_print_expression(t->b, s, after, 1, st, 4);
    sv_buf_puts(t->b, t->tex ? "\n\\end{align*}\n" : "\n");
}

static double detKM(const sv_linear *L, double w)
{
    double w2 = w * w;
    return (L->C13 - w2 * L->C11) * (L->C24 - w2 * L->C22) - (L->C14 - w2 * L->C12) * (L->C23 - w2 * L->C21);
}

/* the size of detKM's terms at w, each product taken apart: the problem's
   own scale of the determinant (issue 26.13: J03 = 1e6 gave |det| 2.15e-10
   relative to |C13 C24| + |C14 C23|, against 1e-12) */
static double detKM_scale(const sv_linear *L, double w)
{
    double w2 = w * w;
    return (fabs(L->C13) + w2 * fabs(L->C11)) * (fabs(L->C24) + w2 * fabs(L->C22)) +
           (fabs(L->C14) + w2 * fabs(L->C12)) * (fabs(L->C23) + w2 * fabs(L->C21));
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

/* --explain: the small parameter of the case -- |f|, |g| of (32)-(33) on (40)
   against the linear terms C13 psi~, C24 u they perturb, max over the slew. */
static void small_parameter(tr *t, const sv_solution *s)
{
    const sv_case *c = &s->c;
    const sv_linear *L = &s->d.lin;
    double fm = 0, gm = 0, pm = 0, um = 0, im = 0, dm = 0;
    const double h = 1e-5 * c->dtheta; /* psi~'', u'' of (40) by central differences of its velocities */
    for (int k = 0; k <= 400; k++) {
        double th = c->dtheta * k / 400, y[4], f, g, yp[4], ym[4];
        sv_linear_form(s, th, y);
        sv_linear_form(s, th + h, yp);
        sv_linear_form(s, th - h, ym);
        sv_fg_during(s, th, &f, &g);
        fm = fmax(fm, fabs(f));
        gm = fmax(gm, fabs(g));
        pm = fmax(pm, fabs(L->C13 * (y[0] - L->psi0)));
        um = fmax(um, fabs(L->C24 * y[2]));
        /* the other linear terms of the pitch equation (21): its inertia and its forcing */
        im = fmax(im, fabs(L->C11 * (yp[1] - ym[1]) / (2 * h) + L->C12 * (yp[3] - ym[3]) / (2 * h)));
        double fo = 0;
        for (int i = 0; i < SV_NFORCE; i++)
            fo += s->d.f[i].D1 * sin(s->d.f[i].omega * th + s->d.f[i].gamma);
        dm = fmax(dm, fabs(fo));
    }
    head(t, "(21), (32)-(33)", "the small parameter",
         "f and g must be small against the linear terms they perturb: max |f|, |g| on (40) over the slew against max |C13 psi~|, |C24 u|.",
         "$f$ and $g$ must be small against the linear terms they perturb: $\\max|f|$, $|g|$ on (40) over the slew against $\\max|C_{13}\\tilde\\psi|$, $|C_{24}u|$.");
    formula(t, "mu_f = max|f| / max|C13 psi~|,  mu_g = max|g| / max|C24 u|",
            "\\mu_f=\\frac{\\max|f|}{\\max|C_{13}\\tilde\\psi|},\\qquad\\mu_g=\\frac{\\max|g|}{\\max|C_{24}u|}");
    val(t, "max|f|", "\\max|f|", fm); val(t, "max|C13 psi~|", "\\max|C_{13}\\tilde\\psi|", pm);
    val(t, "max|g|", "\\max|g|", gm); val(t, "max|C24 u|", "\\max|C_{24}u|", um);
    val(t, "max|C11 psi'' + C12 u''|", "\\max|\\text{inertia}|", im);
    val(t, "max|sum_i D1i sin(omega_i theta + gamma_i)|", "\\max|\\text{forcing}|", dm);
    double muf = pm > 0 ? fm / pm : 0, mug = um > 0 ? gm / um : 0;
    check_lim(t, t->tex ? "$\\mu_f$" : "mu_f", muf, 0.1, "small");
    check_lim(t, t->tex ? "$\\mu_g$" : "mu_g", mug, 0.1, "small");
    /* the same max|f| against the pitch equation's other linear terms (issue 30: S1 measured against each) */
    check_lim(t, t->tex ? "$\\max|f|$ against the inertia term, $\\max|C_{11}\\tilde\\psi''+C_{12}u''|$" : "max|f| against the inertia term max|C11 psi'' + C12 u''|",
              im > 0 ? fm / im : 0, 0.1, "small");
    check_lim(t, t->tex ? "$\\max|f|$ against the forcing, $\\max|\\sum_iD_{1i}\\sin(\\omega_i\\theta+\\gamma_i)|$" : "max|f| against the forcing max|sum_i D1i sin(omega_i theta + gamma_i)|",
              dm > 0 ? fm / dm : 0, 0.1, "small");
    if (t->tex)
        sv_buf_printf(t->b, "\\gdef\\trMuF{%.2g}\\gdef\\trMuG{%.2g}\\gdef\\trMuFi{%.2g}\\gdef\\trMuFd{%.2g}%%\n", muf, mug,
                      im > 0 ? fm / im : 0, dm > 0 ? fm / dm : 0);
}

/* --explain: over how much of each free phase the averages (49) run */
static void windows(tr *t, const sv_solution *s)
{
    const sv_case *c = &s->c;
    const sv_linear *L = &s->d.lin;
    double pp = L->omega_p * c->dtheta / (2 * M_PI), vv = L->omega_v * c->dtheta / (2 * M_PI);
    if (t->tex)
        sv_buf_puts(t->b, "\n\n\\noindent\\emph{The averaging window} (the integrands of (49) have period $\\pi$ in $\\tau$: "
                          "half a cycle or more averages over the phase): ");
    else
        sv_buf_puts(t->b, "  averaging window (the integrands of (49) have period pi in tau: half a cycle or more averages over the phase):\n");
    val(t, "omega_p Dtheta", "\\omega_p\\Delta\\theta", L->omega_p * c->dtheta);
    val(t, "omega_v Dtheta", "\\omega_v\\Delta\\theta", L->omega_v * c->dtheta);
    check_above(t, t->tex ? "pitch cycles during the slew, $\\omega_p\\Delta\\theta/2\\pi$" : "pitch cycles during the slew, omega_p Dtheta/(2 pi)",
              pp, 0.5, "an average over the pitch phase");
    check_above(t, t->tex ? "vibration cycles during the slew, $\\omega_v\\Delta\\theta/2\\pi$" : "vibration cycles during the slew, omega_v Dtheta/(2 pi)",
              vv, 0.5, "an average over the vibration phase");
    if (t->tex)
        sv_buf_printf(t->b, "\\gdef\\trWpDt{%.2g}\\gdef\\trPcyc{%.2g}\\gdef\\trVcyc{%.2g}\\gdef\\trPpct{%.2g}%%\n",
                      L->omega_p * c->dtheta, pp, vv, 100 * pp);
}

/* (17)-(19): the equilibrium pitch during the slew */
static int trace_equilibrium(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const sv_linear *L = &s->d.lin;
    const int tex = t->tex;
    (void)err;
    head(t, "(17)-(19)", "equilibrium pitch during the slew",
         "The average gravitational moment over the slew (u terms ignored) vanishes at psi0; the "
         "averages of sin alpha, cos alpha are taken with alpha uniform over the slew.",
         "The average gravitational moment over the slew (terms in $u$ ignored) vanishes at $\\psi_0$; the "
         "averages of $\\sin\\alpha$, $\\cos\\alpha$ are taken with $\\alpha$ uniform over the slew.");
    formula(t, "tan 2psi0 = -(kappa eps_l mean(sin alpha) + eps eps_l^2 eps3 mean(sin 2alpha)) / "
                "(J02 - J01 + kappa (1 + eps_l mean(cos alpha)) + eps eps_l^2 eps3 mean(cos 2alpha)),  kappa = eps/(1+eps)",
            "\\tan2\\psi_0=-\\frac{\\kappa\\epsilon_l\\overline{\\sin\\alpha}+\\epsilon\\epsilon_l^2\\epsilon_3\\overline{\\sin2\\alpha}}"
            "{\\tilde J_{02}-\\tilde J_{01}+\\kappa(1+\\epsilon_l\\overline{\\cos\\alpha})+\\epsilon\\epsilon_l^2\\epsilon_3\\overline{\\cos2\\alpha}},"
            "\\qquad\\kappa=\\frac{\\epsilon}{1+\\epsilon}");
    sv_means mn;
    sv_slew_means(c, 0, &mn);
    val(t, "mean sin a", "\\overline{\\sin\\alpha}", mn.s);
    val(t, "mean cos a", "\\overline{\\cos\\alpha}", mn.c);
    val(t, "psi0", "\\psi_0", L->psi0);
    {
        /* the averaged moment S0 of (25) at psi0, by its own formula */
        const double e = c->eps, el = c->eps_l, k = s->k.k, e3 = s->k.eps3;
        const double a = c->J02 - c->J01 + k * (1 + el * mn.c) + e * el * el * e3 * mn.c2,
                     bb = k * el * mn.s + e * el * el * e3 * mn.s2;
        double m = a * sin(2 * L->psi0) + bb * cos(2 * L->psi0);
        /* relative to its two terms' coefficients (issue 26.13: J~03 = 1e6
           gives 2e-10 absolute, round-off of coefficients of 1e6) */
        check_lim(t, tex ? "average gravitational moment at $\\psi_0$ (relative to its coefficients)"
                         : "average gravitational moment at psi0 (relative to its coefficients)",
                  m / GSL_MAX_DBL(fabs(a) + fabs(bb), GSL_DBL_MIN), 1e-12, "an equilibrium");
    }
    return 0;
}

/* (22): the inertia matrix */
static int trace_inertia(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const sv_linear *L = &s->d.lin;
    const int tex = t->tex;
    (void)err;
    head(t, "(22)", "inertia matrix", "C11 uses the slew average of cos alpha; the u term of the psi'' coefficient goes into f.",
         "$C_{11}$ uses the slew average of $\\cos\\alpha$; the $u$ term of the coefficient of $\\psi''$ goes into $f$.");
    formula(t, "C11 = J03 + eps eps3 eps_l^2 + kappa (1 + eps_l mean(cos alpha)),  C12 = (eps eps_l/2)(eps_l beta2 + beta1 (1 - eps eps_l)/(1+eps)),  "
                "C21 = beta1/(1+eps) + eps_l eps4,  C22 = (eps_l/2)(1 - kappa beta1^2)",
            "\\begin{gathered}C_{11}=\\tilde J_{03}+\\epsilon\\epsilon_3\\epsilon_l^2+\\kappa(1+\\epsilon_l\\overline{\\cos\\alpha}),\\quad "
            "C_{12}=\\tfrac{\\epsilon\\epsilon_l}{2}\\Bigl(\\epsilon_l\\beta_2+\\frac{\\beta_1(1-\\epsilon\\epsilon_l)}{1+\\epsilon}\\Bigr),\\\\ "
            "C_{21}=\\frac{\\beta_1}{1+\\epsilon}+\\epsilon_l\\epsilon_4,\\quad C_{22}=\\tfrac12\\epsilon_l(1-\\kappa\\beta_1^2)\\end{gathered}");
    val(t, "C11", "C_{11}", L->C11); val(t, "C12", "C_{12}", L->C12);
    val(t, "C21", "C_{21}", L->C21); val(t, "C22", "C_{22}", L->C22);
    check_lim(t, tex ? "$C_{12} - (\\epsilon\\epsilon_l/2)C_{21}$ (symmetry)" : "C12 - (eps eps_l/2) C21 (symmetry)",
          L->C12 - c->eps * c->eps_l / 2 * L->C21, 1e-12, "symmetric");
    return 0;
}

/* (23)-(27): the stiffness matrix */
static int trace_stiffness(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_linear *L = &s->d.lin;
    const int tex = t->tex;
    (void)err;
    head(t, "(23)-(27)", "stiffness matrix",
         "sin 2psi, cos 2psi expanded about psi0 with (24); the coefficients of psi~ and u, averaged over the slew.",
         "$\\sin 2\\psi$, $\\cos 2\\psi$ expanded about $\\psi_0$ with (24); the coefficients of $\\tilde\\psi$ and $u$, averaged over the slew.");
    formula(t, "C13 = 3{(J02 - J01 + kappa) cos 2psi0 + kappa eps_l mean(cos(2psi0 + alpha)) + eps eps_l^2 eps3 mean(cos 2(psi0 + alpha))},  "
                "C14, C23 likewise (27),  C24 = eps_l r_v^2/2",
            "C_{13}=3\\bigl\\{(\\tilde J_{02}-\\tilde J_{01}+\\kappa)\\cos2\\psi_0+\\kappa\\epsilon_l\\overline{\\cos(2\\psi_0+\\alpha)}"
            "+\\epsilon\\epsilon_l^2\\epsilon_3\\overline{\\cos2(\\psi_0+\\alpha)}\\bigr\\},\\quad C_{24}=\\tfrac12\\epsilon_lr_v^2");
    val(t, "C13", "C_{13}", L->C13); val(t, "C14", "C_{14}", L->C14);
    val(t, "C23", "C_{23}", L->C23); val(t, "C24", "C_{24}", L->C24);
    check_lim(t, tex ? "largest relative difference from the Jacobian of the exact (12)-(13) at $(\\psi_0, 0)$, averaged over the slew (numerical)"
                  : "largest relative difference from the Jacobian of the exact (12)-(13) at (psi0, 0), averaged over the slew (numerical)",
          sv_stiffness_check(s), 1e-6, "the same matrix");
    return 0;
}

/* (28)-(31): the forcing components */
static int trace_forcing(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_during *d = &s->d;
    const int tex = t->tex;
    sv_buf *b = t->b;
    (void)err;
    head(t, "(28)-(31)", "forcing components",
         "With alpha' and alpha'' of (28) and alpha linearised (29), the terms free of psi~ and u are seven sinusoids.",
         "With $\\alpha'$, $\\alpha''$ of (28) and $\\alpha$ linearised as in (29), the terms free of $\\tilde\\psi$ and $u$ are seven sinusoids $D_i\\sin(\\omega_i\\theta+\\gamma_i)$ (Table~\\ref{t:trforcing}).");
    formula(t, "omega3 = 0, omega4 = omega6 = Dalpha/Dtheta, omega5 = 2pi/Dtheta, omega7 = 2Dalpha/Dtheta, omega8,9 = (2pi +- Dalpha)/Dtheta",
            "\\omega_3=0,\\ \\omega_4=\\omega_6=\\frac{\\Delta\\alpha}{\\Delta\\theta},\\ \\omega_5=\\frac{2\\pi}{\\Delta\\theta},\\ "
            "\\omega_7=\\frac{2\\Delta\\alpha}{\\Delta\\theta},\\ \\omega_{8,9}=\\frac{2\\pi\\pm\\Delta\\alpha}{\\Delta\\theta}");
    if (tex)
        sv_buf_puts(b, "\n\\begin{center}\\small\\captionof{table}{Step 4: the forcing components (28)--(31)}\\label{t:trforcing}\n"
                       "\\begin{tabular}{rrrrr}\\toprule $i$ & $\\omega_i$ & $\\gamma_i$ & $D_{1i}$ & $D_{2i}$\\\\\\midrule\n");
    if (!tex) { /* a header row: the columns in the paper's symbols */
        sv_buf_puts(b, "  ");
        cell(t, "i", 4); cell(t, "omega_i", 15); cell(t, "gamma_i", 15); cell(t, "D1i", 15); cell(t, "D2i", 1);
        sv_buf_puts(b, "\n");
    }
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        if (tex)
        {
            double row[4] = {f->omega, f->gamma, f->D1, f->D2};
            sv_buf_printf(b, "%d", f->i);
            for (int k = 0; k < 4; k++) {
                sv_buf_puts(b, " & ");
                sv_tex_number(b, row[k], 6);
            }
            sv_buf_puts(b, "\\\\\n");
        }
        else
            sv_buf_printf(b, "  %-4d%-15.8g%-15.8g%-15.8g%.8g\n", f->i, f->omega, f->gamma == 0 ? 0.0 : f->gamma, f->D1, f->D2 == 0 ? 0.0 : f->D2);
    }
    if (tex)
        sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    /* relative to the forcing's own size, sum |D_ki| (and the dropped term
       of (12)): the forcing grows as (Delta alpha/Delta theta)^2, and an
       absolute limit called a tiny slew's round-off "no" (issue 26.13:
       Delta theta = 1e-6 rad, 0.00356 against 1e-10) */
    double fs[2] = {0, 0};
    for (int i = 0; i < SV_NFORCE; i++) {
        fs[0] += fabs(s->d.f[i].D1);
        fs[1] += fabs(s->d.f[i].D2);
    }
    const double wr = s->c.dalpha / s->c.dtheta;
    fs[0] += 0.25 * fabs(s->k.k * s->c.eps_l) * wr * wr;
    check_lim(t, tex ? "the exact (13) at rest at $\\psi_0$ minus $\\sum_i D_{2i}\\sin(\\omega_i\\theta+\\gamma_i)$, max over the slew, relative to $\\sum_i|D_{2i}|$"
                  : "the exact (13) at rest at psi0 minus sum D2i sin(omega_i theta + gamma_i), max over the slew, relative to sum |D2i|",
          sv_forcing_residual(s, 1) / GSL_MAX_DBL(fs[1], GSL_DBL_MIN), 1e-10, "round-off");
    check_lim(t, tex ? "the same for (12), the dropped $\\frac14 \\kappa\\epsilon_l(\\Delta\\alpha/\\Delta\\theta)^2\\sin\\alpha\\cos(4\\pi\\theta/\\Delta\\theta)$ added back"
                  : "the same for (12), the dropped (1/4) kappa eps_l (Dalpha/Dtheta)^2 sin(alpha) cos(4 pi theta/Dtheta) added back",
          sv_forcing_residual(s, 0) / GSL_MAX_DBL(fs[0], GSL_DBL_MIN), 1e-10, "round-off");
    return 0;
}

/* (41)-(43), (48): natural frequencies and mode shapes */
static int trace_frequencies(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_during *d = &s->d;
    const sv_linear *L = &s->d.lin;
    const int tex = t->tex;
    (void)err;
    double closest = HUGE_VAL;
    head(t, "(41)-(43), (48)", "natural frequencies and mode shapes",
         "Roots of det(C_K - omega^2 C_M) = 0; alpha_v (corrected) and alpha_p are the cross components of the p and v modes.",
         "Roots of $\\det(\\mathbf C_K-\\omega^2\\mathbf C_M)=0$; $\\alpha_v$ (corrected (43)) and $\\alpha_p$ are the cross components of the pitch and vibration modes.");
    formula(t, "det(C_K - omega^2 C_M) = 0;  alpha_v = -(C23 - omega_p^2 C21)/(C24 - omega_p^2 C22),  "
                "alpha_p = -(C14 - omega_v^2 C12)/(C13 - omega_v^2 C11),  Delta = (C11 C22 - C12 C21)(1 - alpha_p alpha_v)",
            "\\begin{gathered}\\det(\\mathbf C_K-\\omega^2\\mathbf C_M)=0,\\quad \\alpha_v=-\\frac{C_{23}-\\omega_p^2C_{21}}{C_{24}-\\omega_p^2C_{22}},\\quad "
            "\\alpha_p=-\\frac{C_{14}-\\omega_v^2C_{12}}{C_{13}-\\omega_v^2C_{11}},\\\\ \\Delta=(C_{11}C_{22}-C_{12}C_{21})(1-\\alpha_p\\alpha_v)\\end{gathered}");
    val(t, "omega_p", "\\omega_p", L->omega_p); val(t, "omega_v", "\\omega_v", L->omega_v);
    val(t, "alpha_p", "\\alpha_p", L->alpha_p); val(t, "alpha_v", "\\alpha_v", L->alpha_v);
    val(t, "Delta", "\\Delta", L->Delta);
    check_lim(t, tex ? (t->explain ? "$|\\det(\\mathbf C_K-\\omega^2\\mathbf C_M)|$ at $\\omega_p$, $\\omega_v$ (relative)" : "$|\\det(\\mathbf C_K-\\omega^2\\mathbf C_M)|$ at $\\omega_p$, $\\omega_v$ (relative)")
                      : (t->explain ? "|det(C_K - omega^2 C_M)| at omega_p, omega_v (relative)" : "|det(C_K - omega^2 C_M)| at omega_p, omega_v (relative)"),
          fmax(fabs(detKM(L, L->omega_p)) / detKM_scale(L, L->omega_p), fabs(detKM(L, L->omega_v)) / detKM_scale(L, L->omega_v)),
          1e-12, "roots");
    /* the rule and window of the resonance warning (validity.h): |omega_i| */
    for (int i = 0; i < SV_NFORCE; i++)
        if (d->f[i].omega != 0)
            closest = fmin(closest, sv_resonance_distance(fabs(d->f[i].omega), L->omega_p, L->omega_v));
    check_above(t, tex ? "closest forcing frequency to $\\omega_p$ or $\\omega_v$ (relative distance)" : "closest forcing frequency to omega_p or omega_v (relative distance)",
                closest, SV_NEAR_RESONANCE, "clear of resonance");
    return 0;
}

/* (44)-(45): the forced amplitudes */
static int trace_forced(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_during *d = &s->d;
    const sv_linear *L = &s->d.lin;
    const int tex = t->tex;
    sv_buf *b = t->b;
    (void)err;
    head(t, "(44)-(45)", "forced amplitudes", "Each forcing component answers at its own frequency: (C_K - omega_i^2 C_M) A_i = D_i.",
         "Each forcing component answers at its own frequency: $(\\mathbf C_K-\\omega_i^2\\mathbf C_M)A_i = D_i$ (Table~\\ref{t:trforced}).");
    formula(t, "(C_K - omega_i^2 C_M)(A1i, A2i) = (D1i, D2i),  Delta_i = det(C_K - omega_i^2 C_M)",
            "(\\mathbf C_K-\\omega_i^2\\mathbf C_M)\\begin{pmatrix}A_{1i}\\\\A_{2i}\\end{pmatrix}=\\begin{pmatrix}D_{1i}\\\\D_{2i}\\end{pmatrix},"
            "\\qquad\\Delta_i=\\det(\\mathbf C_K-\\omega_i^2\\mathbf C_M)");
    double worst = 0;
    if (tex)
        sv_buf_puts(b, "\n\\begin{center}\\small\\captionof{table}{Step 6: the forced amplitudes (44)--(45)}\\label{t:trforced}\n"
                       "\\begin{tabular}{rrrr}\\toprule $i$ & $\\Delta_i$ & $A_{1i}$ & $A_{2i}$\\\\\\midrule\n");
    else { /* a header row */
        sv_buf_puts(b, "  ");
        cell(t, "i", 4); cell(t, "Delta_i", 16); cell(t, "A1i", 16); cell(t, "A2i", 1);
        sv_buf_puts(b, "\n");
    }
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        double w2 = f->omega * f->omega;
        double e1 = (L->C13 - w2 * L->C11) * f->A1 + (L->C14 - w2 * L->C12) * f->A2 - f->D1;
        double e2 = (L->C23 - w2 * L->C21) * f->A1 + (L->C24 - w2 * L->C22) * f->A2 - f->D2;
        worst = fmax(worst, (fabs(e1) + fabs(e2)) / (fabs(f->D1) + fabs(f->D2)));
        if (tex)
        {
            double row[3] = {f->Delta, f->A1, f->A2};
            sv_buf_printf(b, "%d", f->i);
            for (int k = 0; k < 3; k++) {
                sv_buf_puts(b, " & ");
                sv_tex_number(b, row[k], 6);
            }
            sv_buf_puts(b, "\\\\\n");
        }
        else
            sv_buf_printf(b, "  %-4d%-16.8g%-16.8g%.8g\n", f->i, f->Delta, f->A1, f->A2);
    }
    if (tex)
        sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    check_lim(t, "largest relative residual of the forced systems", worst, 1e-12, "solved");
    return 0;
}

/* (40) at theta = 0: initial amplitudes and phases */
static int trace_initial(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const int tex = t->tex;
    sv_buf *b = t->b;
    (void)err;
    head(t, "(40) at theta = 0", "initial amplitudes and phases",
         "Remove the forced part from psi~(0), u(0) and their velocities, then invert the two modes (velocity form).",
         "Remove the forced part from $\\tilde\\psi(0)$, $u(0)$ and their velocities, then invert the two modes (Butenin's velocity form).");
    if (t->explain && !tex) {
        char u[1024];
        sv_buf_puts(b, TXT(t, "  velocity form (Butenin): the velocities psi~', u' are those of (40) with the amplitudes and phases held\n"
                               "  constant; the paper: \"It is also assumed that psi~' and u' take the form of the amplitudes and phases\n"
                               "  being constants.\"\n", u));
    } else if (t->explain)
        sv_buf_puts(b, "\n\\emph{Velocity form} (Butenin): the velocities $\\tilde\\psi'$, $u'$ are those of (40) with the amplitudes and phases "
                       "held constant; the paper: ``It is also assumed that $\\tilde\\psi'$ and $u'$ take the form of the amplitudes and phases being constants.''\n");
    formula(t, "psi~(0) - sum_i A1i sin gamma_i = A_p sin gamma_p + alpha_p A_v sin gamma_v,  "
                "psi~'(0) - sum_i omega_i A1i cos gamma_i = omega_p A_p cos gamma_p + alpha_p omega_v A_v cos gamma_v;  u likewise",
            "\\begin{gathered}\\tilde\\psi(0)-\\sum_iA_{1i}\\sin\\gamma_i=A_p\\sin\\gamma_p+\\alpha_pA_v\\sin\\gamma_v,\\\\ "
            "\\tilde\\psi'(0)-\\sum_i\\omega_iA_{1i}\\cos\\gamma_i=\\omega_pA_p\\cos\\gamma_p+\\alpha_p\\omega_vA_v\\cos\\gamma_v;\\quad u\\text{ likewise}\\end{gathered}");
    val(t, "A_p(0)", "A_p(0)", d->A_p0); val(t, "gamma_p(0)", "\\gamma_p(0)", d->gamma_p0);
    val(t, "A_v(0)", "A_v(0)", d->A_v0); val(t, "gamma_v(0)", "\\gamma_v(0)", d->gamma_v0);
    double y0[4];
    sv_linear_form(s, 0, y0);
    /* relative to the size of (40)'s terms at theta = 0, each state
       component apart (the forced amplitudes of a tiny slew are large) */
    const sv_linear *Ld = &d->lin;
    double sz[4] = {fabs(Ld->psi0) + d->A_p0 + fabs(Ld->alpha_p) * d->A_v0,
                    Ld->omega_p * d->A_p0 + fabs(Ld->alpha_p) * Ld->omega_v * d->A_v0,
                    fabs(Ld->alpha_v) * d->A_p0 + d->A_v0, fabs(Ld->alpha_v) * Ld->omega_p * d->A_p0 + Ld->omega_v * d->A_v0};
    for (int i = 0; i < SV_NFORCE; i++) {
        sz[0] += fabs(d->f[i].A1);
        sz[1] += fabs(d->f[i].omega * d->f[i].A1);
        sz[2] += fabs(d->f[i].A2);
        sz[3] += fabs(d->f[i].omega * d->f[i].A2);
    }
    const double init[4] = {c->psi_init, c->dpsi_init, c->u_init, c->du_init};
    double worst0 = 0;
    for (int k = 0; k < 4; k++)
        worst0 = fmax(worst0, fabs(y0[k] - init[k]) / GSL_MAX_DBL(sz[k] + fabs(init[k]), GSL_DBL_MIN));
    check_lim(t, tex ? "largest difference of (40) at $\\theta=0$ from $\\psi(0),\\psi'(0),u(0),u'(0)$ (relative to its terms)"
                     : "largest difference of (40) at theta = 0 from the initial state (relative to its terms)",
          worst0, 1e-12, "inverted");
    if (t->explain)
        small_parameter(t, s);
    return 0;
}

/* (46)-(50): the variation of parameters */
static int trace_variation(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const int tex = t->tex;
    (void)err;
    head(t, "(46)-(50)", "variation of parameters",
         "f, g of (32)-(33) evaluated on (40), multiplied by sin/cos of the free phases and averaged over the slew (GSL quadrature).",
         "$f$, $g$ of (32)-(33) evaluated on (40), multiplied by $\\sin\\tau$, $\\cos\\tau$ of the free phases and averaged over the slew (GSL quadrature); then (50).");
    formula(t, "F1,2 = (1/Dtheta) int f (sin, cos) tau1,  F3,4 = ... tau2,  G likewise with g;  "
                "A'_p = [(C22 + alpha_p C21) F2 - (C12 + alpha_p C11) G2]/(Delta omega_p), ... (50)",
            "F_{1,2}=\\frac1{\\Delta\\theta}\\int_0^{\\Delta\\theta}\\!f\\{\\sin,\\cos\\}\\tau_1\\,d\\theta,\\quad "
            "A_p'=\\frac{(C_{22}+\\alpha_pC_{21})F_2-(C_{12}+\\alpha_pC_{11})G_2}{\\Delta\\,\\omega_p},\\ \\ldots\\ (50)");
    const char *fn[4] = {"F1", "F2", "F3", "F4"}, *gn[4] = {"G1", "G2", "G3", "G4"};
    const char *fx[4] = {"F_1", "F_2", "F_3", "F_4"}, *gx[4] = {"G_1", "G_2", "G_3", "G_4"};
    for (int i = 0; i < 4; i++) val(t, fn[i], fx[i], d->F[i]);
    for (int i = 0; i < 4; i++) val(t, gn[i], gx[i], d->G[i]);
    val(t, "A'_p", "A'_p", d->dA_p); val(t, "gamma'_p", "\\gamma'_p", d->dgamma_p);
    val(t, "A'_v", "A'_v", d->dA_v); val(t, "gamma'_v", "\\gamma'_v", d->dgamma_v);
    check_lim(t, tex ? "relative change of $A_p$ over the slew, $A'_p\\Delta\\theta/A_p(0)$ (slowly varying?)" : "relative change of A_p over the slew, A'_p Dtheta/A_p(0)",
          d->A_p0 > 0 ? d->dA_p * c->dtheta / d->A_p0 : 0.0, 0.1, "slowly varying");
    if (t->explain)
        windows(t, s);
    return 0;
}

/* --form improved: the slowly varying frequencies */
static int trace_slow(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const int tex = t->tex;
    (void)err;
    if (s->sf.on) { /* --form improved: the slowly varying frequency step (slowfreq.h, issue 18) */
        const sv_slowform *F = &s->sf;
        head(t, "(40)-(51), improved", "slowly varying frequencies",
             "The free modes of the model's equations linearised at the current slew angle alpha(theta): omega_m(alpha(theta)), "
             "phase phi_m = int omega_m dtheta, WKB amplitude W_m = sqrt(N_m(0)/N_m); the residual of the exact equations through "
             "the slowly varying Green's function; elements chosen so that the form ends where (52) starts.",
             "The free modes of the model's equations linearised at the current slew angle $\\alpha(\\theta)$: $\\omega_m(\\alpha(\\theta))$, "
             "phase $\\varphi_m=\\int\\omega_m\\,d\\theta$, WKB amplitude $W_m=\\sqrt{N_m(0)/N_m}$; the residual of the exact equations through "
             "the slowly varying Green's function; elements chosen so that the form ends where (52) starts.");
        formula(t, "q_m = W_m(s)[S_m(s) sin phi_m(s) + C_m(s) cos phi_m(s)],  s = theta/Dtheta,  W_m = sqrt(m_m(0) omega_m(0) / (m_m omega_m))",
                "q_m=W_m(s)\\,[S_m(s)\\sin\\varphi_m(s)+C_m(s)\\cos\\varphi_m(s)],\\quad s=\\theta/\\Delta\\theta,\\quad "
                "W_m=\\sqrt{m_m(0)\\,\\omega_m(0)/(m_m\\,\\omega_m)}");
        val(t, "omega_p(alpha0)", "\\omega_p(\\alpha_0)", F->omega0[0]); val(t, "omega_p(alpha_f)", "\\omega_p(\\alpha_f)", F->omega1[0]);
        val(t, "omega_v(alpha0)", "\\omega_v(\\alpha_0)", F->omega0[1]); val(t, "omega_v(alpha_f)", "\\omega_v(\\alpha_f)", F->omega1[1]);
        val(t, "Green's function passes", "\\text{passes}", F->passes);
        check_lim(t, tex ? "frequency change over the slew times $\\Delta\\theta$, $|\\omega_v(\\alpha_f)-\\omega_v(\\alpha_0)|\\,\\Delta\\theta$ (rad of phase)"
                          : "frequency change over the slew times Dtheta, |omega_v(alpha_f) - omega_v(alpha0)| Dtheta (rad of phase)",
                  fabs(F->omega1[1] - F->omega0[1]) * c->dtheta, 0.1, "a constant frequency would do");
        check_lim(t, tex ? "largest error of the fitted $\\omega_v$ (halfway between the nodes), relative" : "largest error of the fitted omega_v (halfway between the nodes), relative",
                  F->fit_omega[1] / F->omega0[1], 1e-3, "fit");
        double jp[4];
        sv_closed_form_jump(s, jp);
        check_lim(t, tex ? "jump at $\\Delta\\theta$, (52) minus the during-slew form, largest of $\\psi$, $\\psi'$, $u$, $u'$" : "jump at Dtheta, (52) minus the during-slew form, largest of psi, psi', u, u'",
                  fmax(fmax(fabs(jp[0]), fabs(jp[1])), fmax(fabs(jp[2]), fabs(jp[3]))), 1e-6, "continuous");
    }
    return 0;
}

/* (51): the closed form during the slew, against the numerics */
static int trace_during(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_case *c = &s->c;
    const int tex = t->tex;
    head(t, "(51)", "closed form during the slew", "The free modes with linearly varying amplitudes and shifted frequencies, plus the forced terms.",
         "The free modes with linearly varying amplitudes and shifted frequencies, plus the forced terms ($\\psi$ total pitch).");
    formula(t, "(51): (A_p(0) + A'_p theta)(1, alpha_v) sin((omega_p + gamma'_p) theta + gamma_p(0)) + (A_v(0) + A'_v theta)(alpha_p, 1) sin(...) + sum_i (A1i, A2i) sin(omega_i theta + gamma_i)",
            "\\begin{pmatrix}\\tilde\\psi\\\\u\\end{pmatrix}=(A_p(0)+A_p'\\theta)\\begin{pmatrix}1\\\\\\alpha_v\\end{pmatrix}\\sin((\\omega_p+\\gamma_p')\\theta+\\gamma_p(0))"
            "+(A_v(0)+A_v'\\theta)\\begin{pmatrix}\\alpha_p\\\\1\\end{pmatrix}\\sin(\\ldots)+\\sum_i\\ldots");
    forms(t, s, 0);
    sv_integ_opts io = {.stepper = "rk8pd", .tol = SV_DEFAULT_TOL, .max_steps = 0, .model = s->opts.model};
    sv_comparison cmp;
    if (sv_compare(s, &io, c->dtheta, 401, 0, &cmp, err))
        return -1;
    check_lim(t, tex ? "largest error of (51) against the numerical solution of (12)-(13), $\\psi$ and $u$" : "largest error of (51) against the numerical solution of (12)-(13), psi and u",
          fmax(cmp.psi.max, cmp.u.max), 1e-3, "within the resolution of the paper's figures");
    return 0;
}

/* (17), (20), (35)-(37), (52)-(53): after the slew */
static int trace_after(tr *t, const sv_solution *s, sv_error *err)
{
    const sv_after *a = &s->a;
    const int tex = t->tex;
    head(t, "(17), (20), (35)-(37), (52)-(53)", "after the slew",
         "The same steps with alpha = alpha_f; the static offset (53); the free amplitudes from the state of (51) at theta = Dtheta; "
         "the frequency shifts from f*, g* averaged over both free phases.",
         "The same steps with $\\alpha=\\alpha_f$; the static offset (53); the free amplitudes from the state of (51) at $\\theta=\\Delta\\theta$; "
         "the frequency shifts from $f^*$, $g^*$ of (38)-(39) averaged over both free phases.");
    formula(t, "(52): A_p* (1, alpha_v*) sin((omega_p* + gamma'_p*) theta + gamma_p*) + A_v* (alpha_p*, 1) sin(...) + (A13*, A23*),  "
                "A13* = -D23* C14*/(C13* C24* - C23* C14*),  A23* = C13* D23*/(C13* C24* - C23* C14*)",
            "\\begin{gathered}\\begin{pmatrix}\\tilde\\psi\\\\u\\end{pmatrix}=A^*_p\\begin{pmatrix}1\\\\\\alpha^*_v\\end{pmatrix}\\sin((\\omega^*_p+\\gamma'^*_p)\\theta+\\gamma^*_p)"
            "+A^*_v\\begin{pmatrix}\\alpha^*_p\\\\1\\end{pmatrix}\\sin(\\ldots)+\\begin{pmatrix}A^*_{13}\\\\A^*_{23}\\end{pmatrix},\\\\ "
            "A^*_{13}=-\\frac{D^*_{23}C^*_{14}}{C^*_{13}C^*_{24}-C^*_{23}C^*_{14}},\\quad A^*_{23}=\\frac{C^*_{13}D^*_{23}}{C^*_{13}C^*_{24}-C^*_{23}C^*_{14}}\\end{gathered}");
    val(t, "psi0*", "\\psi_0^*", a->lin.psi0);
    matrices(t, &a->lin, 1);
    val(t, "D23*", "D_{23}^*", a->D23); val(t, "A13*", "A_{13}^*", a->A13); val(t, "A23*", "A_{23}^*", a->A23);
    val(t, "omega_p*", "\\omega_p^*", a->lin.omega_p); val(t, "omega_v*", "\\omega_v^*", a->lin.omega_v);
    val(t, "alpha_p*", "\\alpha_p^*", a->lin.alpha_p); val(t, "alpha_v*", "\\alpha_v^*", a->lin.alpha_v);
    val(t, "A_p*", "A_p^*", a->A_p); val(t, "gamma_p*", "\\gamma_p^*", a->gamma_p);
    val(t, "A_v*", "A_v^*", a->A_v); val(t, "gamma_v*", "\\gamma_v^*", a->gamma_v);
    val(t, "gamma'_p*", "\\gamma'^*_p", a->dgamma_p); val(t, "gamma'_v*", "\\gamma'^*_v", a->dgamma_v);
    check_lim(t, tex ? "$A'^*_p$, $A'^*_v$ (the paper: they vanish), larger of the two" : "A'*_p, A'*_v (the paper: they vanish), larger of the two",
          fmax(fabs(a->dA_p), fabs(a->dA_v)), 1e-12, "zero");
    double eqd;
    if (sv_equilibrium_check(s, &eqd, err))
        return -1;
    check_lim(t, tex ? "exact equilibrium of (14)-(15) minus $(\\psi_0^*+A_{13}^*, A_{23}^*)$, larger component" : "exact equilibrium of (14)-(15) minus (psi0* + A13*, A23*), larger component",
          eqd, 1e-6, "second-order small");
    forms(t, s, 1);
    return 0;
}

typedef int (*trace_step)(tr *t, const sv_solution *s, sv_error *err);

/* the steps of the method, in the order of the paper */
static const trace_step STEPS[] = {
    trace_equilibrium, trace_inertia, trace_stiffness, trace_forcing,
    trace_frequencies, trace_forced, trace_initial, trace_variation,
    trace_slow, trace_during, trace_after,
};

int sv_trace_ex(sv_buf *b, const sv_solution *s, const sv_trace_opts *opt, sv_error *err)
{
    int tex = opt->tex;
    tr t = {b, tex, 0, opt->explain, opt->explain && !opt->ascii && !tex, opt->explain && opt->ascii};
    const sv_case *c = &s->c;
    if (!tex)
        sv_buf_printf(b, "%s\nButenin's method step by step (radians as used: Dtheta = %.10g, Dalpha = %.10g)\n",
                      c->title, c->dtheta, c->dalpha);
    if (!tex && s->k.set != SV_CONSTS_PRINTED) /* --constants authors; the default output stays as it was */
        sv_buf_printf(b, "Constants: %s (beta1 = %.4f, beta2 = %.7f; errata row A1)\n", sv_consts_set_name(s->k.set),
                      s->k.beta1, s->k.beta2);
    if (t.explain && !tex)
        sv_buf_puts(b, "Each step: its formula, its numbers, and a check with the threshold it is judged by.\n");
    for (size_t i = 0; i < sizeof STEPS / sizeof STEPS[0]; i++)
        if (STEPS[i](&t, s, err))
            return -1;
    return 0;
}

/* ---- exercises (trace --exercise N) ---- */

static void ex_text(tr *t, const char *text, const char *tex)
{
    char u[1024];
    if (t->tex)
        sv_buf_printf(t->b, "%s\n", tex);
    else
        sv_buf_printf(t->b, "%s\n", TXT(t, text, u));
}

/* exercise 6: the warm-up oscillator of Exercise 6 (the Makefile's WARMUPEX):
   x'' + omega^2 x = eps(-2 mu x' - beta x^3) */
static const double EX6_OMEGA = 2.0, EX6_EPS = 0.05, EX6_MU = 0.5, EX6_BETA = 2.0, EX6_X0 = 0.5, EX6_V0 = 0.6;

static void exercise_1(tr *t, const sv_solution *s, int q)
{
    const sv_linear *L = &s->d.lin;
    const double sc = fabs(s->d.lin.C13 * s->d.lin.C24) + fabs(s->d.lin.C14 * s->d.lin.C23);
    ex_text(t, "Question: from C11..C24 of the case, compute omega_p and omega_v by (41)-(42).",
            "\\emph{Question.} From $C_{11}\\ldots C_{24}$ of the case, compute $\\omega_p$ and $\\omega_v$ by (41)--(42).");
    if (q)
        return;
    double dm = L->C11 * L->C22 - L->C12 * L->C21;
    double bq = L->C11 * L->C24 + L->C13 * L->C22 - L->C12 * L->C23 - L->C14 * L->C21;
    double cq = L->C13 * L->C24 - L->C14 * L->C23;
    double root = sqrt(bq * bq - 4 * dm * cq);
    /* omega_p^2 = (b - root)/(2 dm) = 2 cq/(b + root): the second form has no
       cancellation (a stiff beam, omega_v >> omega_p, lost 8 digits to it and
       the root check below said "no" on a valid beam) */
    double wp = sqrt(2 * cq / (bq + root)), wv = sqrt((bq + root) / (2 * dm));
    ex_text(t, "Answer (the formula (41)-(42) evaluated here):", "\\emph{Answer} ((41)--(42) evaluated):");
    val(t, "omega_p", "\\omega_p", wp);
    val(t, "omega_v", "\\omega_v", wv);
    check_lim(t, t->tex ? "relative difference from the solver's $\\omega_p$" : "relative difference from the solver's omega_p",
              fabs(wp / L->omega_p - 1), 1e-10, "agree");
    check_lim(t, t->tex ? "$|\\det(\\mathbf C_K-\\omega_p^2\\mathbf C_M)|$ (relative)" : "|det(C_K - omega_p^2 C_M)| (relative)",
              fabs(detKM(L, wp)) / sc, 1e-10, "a root");
}

static void exercise_2(tr *t, const sv_solution *s, int q)
{
    const sv_linear *L = &s->d.lin;
    ex_text(t, "Question: compute alpha_v by (43) as printed, with omega_v in the denominator, and with omega_p (erratum E11);"
                " which one makes (1, alpha_v) a mode of (21)?",
            "\\emph{Question.} Compute $\\alpha_v$ by (43) as printed, with $\\omega_v$ in the denominator, and with $\\omega_p$ "
            "(erratum E11); which one makes $(1,\\alpha_v)$ a mode of (21)?");
    if (q)
        return;
    double w2 = L->omega_p * L->omega_p, v2 = L->omega_v * L->omega_v;
    double printed = -(L->C23 - w2 * L->C21) / (L->C24 - v2 * L->C22);
    double fixed = -(L->C23 - w2 * L->C21) / (L->C24 - w2 * L->C22);
    /* residual of the second row of (C_K - omega_p^2 C_M)(1, alpha_v) = 0 */
    double rp = fabs((L->C23 - w2 * L->C21) + (L->C24 - w2 * L->C22) * printed) / fabs(L->C23);
    double rf = fabs((L->C23 - w2 * L->C21) + (L->C24 - w2 * L->C22) * fixed) / fabs(L->C23);
    ex_text(t, "Answer:", "\\emph{Answer:}");
    val(t, "alpha_v printed (43)", "\\alpha_v^{\\rm printed}", printed);
    val(t, "alpha_v corrected", "\\alpha_v^{\\rm corrected}", fixed);
    check_above(t, "mode residual with the printed (43)", rp, 1e-10, "not a mode (erratum E11 shown)");
    check_lim(t, "mode residual with the corrected (43)", rf, 1e-10, "a mode");
    {
        char w[512], x[512];
        int corr = rf < rp;
        snprintf(w, sizeof w, "In words: the %s alpha_v (with omega_%s in the denominator) makes (1, alpha_v) a null vector of "
                 "C_K - omega_p^2 C_M, the pitch mode; the %s one leaves a residual of %.3g.",
                 corr ? "corrected" : "printed", corr ? "p" : "v", corr ? "printed" : "corrected", corr ? rp : rf);
        snprintf(x, sizeof x, "\\emph{In words:} the %s $\\alpha_v$ (with $\\omega_%s$ in the denominator) makes $(1,\\alpha_v)$ a null "
                 "vector of $\\mathbf C_K-\\omega_p^2\\mathbf C_M$, the pitch mode; the %s one leaves a residual of %.3g.",
                 corr ? "corrected" : "printed", corr ? "p" : "v", corr ? "printed" : "corrected", corr ? rp : rf);
        ex_text(t, w, x);
    }
}

static void exercise_3(tr *t, const sv_solution *s, int q)
{
    const sv_during *d = &s->d;
    const sv_linear *L = &s->d.lin;
    const sv_forcing *f = &d->f[2]; /* i = 5: omega_5 = 2 pi / Dtheta */
    ex_text(t, "Question: by Cramer's rule (44)-(45), the forced amplitudes A15, A25 of the component i = 5 (omega5 = 2pi/Dtheta).",
            "\\emph{Question.} By Cramer's rule (44)--(45), the forced amplitudes $A_{15}$, $A_{25}$ of the component $i=5$ "
            "($\\omega_5=2\\pi/\\Delta\\theta$).");
    if (q)
        return;
    double w2 = f->omega * f->omega;
    double k11 = L->C13 - w2 * L->C11, k12 = L->C14 - w2 * L->C12, k21 = L->C23 - w2 * L->C21, k22 = L->C24 - w2 * L->C22;
    double det = k11 * k22 - k12 * k21;
    double a1 = (f->D1 * k22 - k12 * f->D2) / det, a2 = (k11 * f->D2 - k21 * f->D1) / det;
    ex_text(t, "Answer:", "\\emph{Answer:}");
    val(t, "omega5", "\\omega_5", f->omega);
    val(t, "Delta_5", "\\Delta_5", det);
    val(t, "A15", "A_{15}", a1);
    val(t, "A25", "A_{25}", a2);
    /* relative to the forcing and to the solver's A15; with Dalpha = 0 both are
       0 (no forcing, A15 = 0): the quotients are then 0/DBL_MIN = 0, never 0/0 */
    check_lim(t, "residual of the forced system (relative)",
              (fabs(k11 * a1 + k12 * a2 - f->D1) + fabs(k21 * a1 + k22 * a2 - f->D2)) /
                  GSL_MAX_DBL(fabs(f->D1) + fabs(f->D2), GSL_DBL_MIN), 1e-12, "solved");
    check_lim(t, "relative difference from the solver's A15", fabs(a1 - f->A1) / GSL_MAX_DBL(fabs(f->A1), GSL_DBL_MIN),
              1e-10, "agree");
    if (a1 != 0 && f->D1 != 0 && k11 != 0) {
        char w[512], x[640];
        double rd = fabs(f->D2 / f->D1), rk = fabs(k22 / k11), ra = fabs(a2 / a1);
        snprintf(w, sizeof w, "In words, why |A25| > |A15| (ratio %.3g): the slew's angular acceleration drives the beam "
                 "equation %.3g times harder (|D25/D15|), and at omega5 the beam equation is %.3g times stiffer "
                 "(|C24 - omega5^2 C22| over |C13 - omega5^2 C11|); the coupling terms make up the rest.", ra, rd, rk);
        snprintf(x, sizeof x, "\\emph{In words,} why $|A_{25}|>|A_{15}|$ (ratio %.3g): the slew's angular acceleration drives the "
                 "beam equation %.3g times harder ($|D_{25}/D_{15}|$), and at $\\omega_5$ the beam equation is %.3g times stiffer "
                 "($|C_{24}-\\omega_5^2C_{22}|$ over $|C_{13}-\\omega_5^2C_{11}|$); the coupling terms make up the rest.", ra, rd, rk);
        ex_text(t, w, x);
    }
}

static void exercise_4(tr *t, const sv_solution *s, int q)
{
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const sv_linear *L = &s->d.lin;
    ex_text(t, "Question: how many cycles of the pitch mode and of the vibration mode does the slew last? Is (49) an average over their phases?",
            "\\emph{Question.} How many cycles of the pitch mode and of the vibration mode does the slew last? Is (49) an average over their phases?");
    if (q)
        return;
    double pp = L->omega_p * c->dtheta / (2 * M_PI), vv = L->omega_v * c->dtheta / (2 * M_PI);
    /* independent count: sign changes of sin(omega theta + gamma) over the slew, two per cycle */
    int zp = 0, zv = 0;
    double sp = sin(d->gamma_p0), sv = sin(d->gamma_v0);
    for (int k = 1; k <= 100000; k++) {
        double th = c->dtheta * k / 100000;
        double np = sin(L->omega_p * th + d->gamma_p0), nv = sin(L->omega_v * th + d->gamma_v0);
        zp += (np > 0) != (sp > 0);
        zv += (nv > 0) != (sv > 0);
        sp = np, sv = nv;
    }
    ex_text(t, "Answer: omega Dtheta/(2 pi) for each mode; half a cycle (tau advancing by pi) is needed for an average over the phase.",
            "\\emph{Answer:} $\\omega\\Delta\\theta/2\\pi$ for each mode; the average over the phase needs half a cycle ($\\tau$ advancing by $\\pi$).");
    val(t, "pitch cycles", "\\omega_p\\Delta\\theta/2\\pi", pp);
    val(t, "vibration cycles", "\\omega_v\\Delta\\theta/2\\pi", vv);
    check_lim(t, t->tex ? "vibration: $|2\\times$cycles$-$zero crossings of $\\sin\\tau_2|$ (at most 1 by rounding)" : "vibration: |2 x cycles - zero crossings of sin tau2| (at most 1 by rounding)", fabs(2 * vv - zv), 1.0001, "consistent");
    check_lim(t, t->tex ? "pitch: $|2\\times$cycles$-$zero crossings of $\\sin\\tau_1|$" : "pitch: |2 x cycles - zero crossings of sin tau1|", fabs(2 * pp - zp), 1.0001, "consistent");
    {
        char w[512], x[640];
        const char *pv = pp >= 0.5 ? "is" : "is not", *vp = vv >= 0.5 ? "is" : "is not";
        snprintf(w, sizeof w, "In words: (49) %s an average over the vibration phase (%.3g cycles; half a cycle is needed) and %s "
                 "one over the pitch phase (%.3g cycles)%s.", vp, vv, pv, pp,
                 pp < 0.5 ? "; for the pitch mode it is the mean slope over the slew" : "");
        snprintf(x, sizeof x, "\\emph{In words:} (49) %s an average over the vibration phase (%.3g cycles; half a cycle is needed) "
                 "and %s one over the pitch phase (%.3g cycles)%s.", vp, vv, pv, pp,
                 pp < 0.5 ? "; for the pitch mode it is the mean slope over the slew" : "");
        ex_text(t, w, x);
    }
}

static void exercise_5(tr *t, const sv_solution *s, int q)
{
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const sv_linear *L = &s->d.lin;
    ex_text(t, "Question: for this spacecraft and slew angle, at which slew duration Dtheta would omega9 = (2pi - Dalpha)/Dtheta meet omega_v?",
            "\\emph{Question.} For this spacecraft and slew angle, at which slew duration $\\Delta\\theta$ would "
            "$\\omega_9=(2\\pi-\\Delta\\alpha)/\\Delta\\theta$ meet $\\omega_v$?");
    if (q)
        return;
    double dres = (2 * M_PI - c->dalpha) / L->omega_v;
    ex_text(t, "Answer: Dtheta = (2pi - Dalpha)/omega_v (omega_v barely depends on Dtheta):",
            "\\emph{Answer:} $\\Delta\\theta=(2\\pi-\\Delta\\alpha)/\\omega_v$ ($\\omega_v$ barely depends on $\\Delta\\theta$):");
    val(t, "Dtheta resonance (deg)", "\\Delta\\theta_{\\rm res}\\ (^\\circ)", dres * 180 / M_PI);
    val(t, "Dtheta of the case (deg)", "\\Delta\\theta\\ (^\\circ)", c->dtheta * 180 / M_PI);
    check_lim(t, t->tex ? "$\\omega_9$ at that $\\Delta\\theta$ minus $\\omega_v$ (relative)" : "omega9 at that Dtheta minus omega_v (relative)",
              (2 * M_PI - c->dalpha) / dres / L->omega_v - 1, 1e-12, "resonant");
    double dist = fabs(d->f[6].omega / L->omega_v - 1);
    check_above(t, t->tex ? "$|\\omega_9/\\omega_v-1|$ of the case" : "|omega9/omega_v - 1| of the case",
                dist, SV_NEAR_RESONANCE, "clear of resonance");
    {
        char w[512], x[640];
        snprintf(w, sizeof w, "In words: a slew of %.4g deg with this spacecraft and slew angle is resonant; this case's slew "
                 "(%.4g deg) %s (|omega9/omega_v - 1| = %.3g).", dres * 180 / M_PI, c->dtheta * 180 / M_PI,
                 dist < SV_NEAR_RESONANCE ? "lies there" : "does not lie there", dist);
        snprintf(x, sizeof x, "\\emph{In words:} a slew of $%.4g^\\circ$ with this spacecraft and slew angle is resonant; "
                 "this case's slew ($%.4g^\\circ$) %s ($|\\omega_9/\\omega_v-1|=%.3g$).", dres * 180 / M_PI,
                 c->dtheta * 180 / M_PI, dist < SV_NEAR_RESONANCE ? "lies there" : "does not lie there", dist);
        ex_text(t, w, x);
    }
}

static void exercise_6(tr *t, const sv_solution *s, int q)
{
    (void)s; /* the warm-up: the case is not used */
    const double w = EX6_OMEGA, e = EX6_EPS, mu = EX6_MU, be = EX6_BETA;
    char w1[512], x1[640];
    snprintf(w1, sizeof w1, "Question (the warm-up; the case is not used): for x'' + omega^2 x = eps f, f = -2 mu x' - beta x^3, with "
             "omega = %g, eps = %g, mu = %g, beta = %g, x(0) = %g, x'(0) = %g, derive from the exact rates A' = (eps f/omega) cos tau, "
             "A gamma' = -(eps f/omega) sin tau the rates averaged over one cycle with A, gamma held fixed, in closed form, and "
             "evaluate them.", w, e, mu, be, EX6_X0, EX6_V0);
    snprintf(x1, sizeof x1, "\\emph{Question} (the warm-up; the case is not used). For $x''+\\omega^2x=\\varepsilon f$, "
             "$f=-2\\mu x'-\\beta x^3$, with $\\omega=%g$, $\\varepsilon=%g$, $\\mu=%g$, $\\beta=%g$, $x(0)=%g$, $x'(0)=%g$, derive "
             "from the exact rates $A'=(\\varepsilon f/\\omega)\\cos\\tau$, $A\\gamma'=-(\\varepsilon f/\\omega)\\sin\\tau$ the rates "
             "averaged over one cycle with $A$, $\\gamma$ held fixed, in closed form, and evaluate them.", w, e, mu, be, EX6_X0, EX6_V0);
    ex_text(t, w1, x1);
    if (q)
        return;
    double a0 = hypot(EX6_X0, EX6_V0 / w), g0 = atan2(EX6_X0, EX6_V0 / w);
    double da = -e * mu * a0, dg = 3 * e * be * a0 * a0 / (8 * w);
    ex_text(t, "Answer: with x = A sin tau, x' = A omega cos tau, <cos^2> = 1/2, <sin^4> = 3/8 and the odd terms averaging to zero: "
                "A' = -eps mu A, gamma' = 3 eps beta A^2/(8 omega), at A(0) = sqrt(x0^2 + (x0'/omega)^2), gamma(0) = atan2(x0, x0'/omega).",
            "\\emph{Answer:} with $x=A\\sin\\tau$, $x'=A\\omega\\cos\\tau$, $\\langle\\cos^2\\tau\\rangle=\\frac12$, "
            "$\\langle\\sin^4\\tau\\rangle=\\frac38$ and the odd terms averaging to zero, $A'=-\\varepsilon\\mu A$, "
            "$\\gamma'=3\\varepsilon\\beta A^2/(8\\omega)$, at $A(0)=\\sqrt{x_0^2+(x_0'/\\omega)^2}$, $\\gamma(0)=\\operatorname{atan2}(x_0,x_0'/\\omega)$.");
    val(t, "A(0)", "A(0)", a0);
    val(t, "gamma(0)", "\\gamma(0)", g0);
    val(t, "A'", "A'", da);
    val(t, "gamma'", "\\gamma'", dg);
    /* another route: the exact rates (47) averaged over one cycle by the
       rectangle rule on 4096 points (exact for these trigonometric polynomials) */
    double sa = 0, sg = 0;
    const int N = 4096;
    for (int k = 0; k < N; k++) {
        double tau = g0 + 2 * M_PI * k / N, x = a0 * sin(tau), v = a0 * w * cos(tau);
        double ef = e * (-2 * mu * v - be * x * x * x);
        sa += ef / w * cos(tau);
        sg += -ef / w * sin(tau) / a0;
    }
    sa /= N, sg /= N;
    check_lim(t, t->tex ? "largest relative difference from the rates (47) averaged numerically over a cycle"
                                 : "largest relative difference from the rates (47) averaged numerically over a cycle",
              fmax(fabs(sa - da) / fabs(da), fabs(sg - dg) / fabs(dg)), 1e-12, "agree");
}

static void exercise_7(tr *t, const sv_solution *s, int q)
{
    const sv_after *a = &s->a;
    ex_text(t, "Question: write the state (psi~, psi~', u, u') of (51) at Dtheta in Butenin's velocity form and derive from it the "
                "free amplitudes and phases A_p*, gamma_p*, A_v*, gamma_v* of (52).",
            "\\emph{Question.} Write the state $(\\tilde\\psi,\\tilde\\psi',u,u')$ of (51) at $\\Delta\\theta$ in Butenin's velocity "
            "form and derive from it the free amplitudes and phases $A^*_p$, $\\gamma^*_p$, $A^*_v$, $\\gamma^*_v$ of (52).");
    if (q)
        return;
    ex_text(t, "Answer: subtract the constant part (psi0* + A13*, A23*), split into the after-slew modes, psi~ = p + alpha_p* v, "
                "u = alpha_v* p + v, and read each mode as A sin(tau), A omega* cos(tau); the phase refers to theta = 0: "
                "gamma* = atan2(q, q'/omega*) - (omega* + gamma'*) Dtheta (mod 2 pi).",
            "\\emph{Answer:} subtract the constant part $(\\psi^*_0+A^*_{13},A^*_{23})$, split into the after-slew modes, "
            "$\\tilde\\psi=p+\\alpha^*_pv$, $u=\\alpha^*_vp+v$, and read each mode as $A\\sin\\tau$, $A\\omega^*\\cos\\tau$; the phase "
            "refers to $\\theta=0$: $\\gamma^*=\\operatorname{atan2}(q,q'/\\omega^*)-(\\omega^*+\\gamma'^*)\\Delta\\theta$ (mod $2\\pi$).");
    double det = 1 - a->lin.alpha_p * a->lin.alpha_v;
    double x = a->start[0] - a->lin.psi0 - a->A13, y = a->start[2] - a->A23;
    double qm[2] = {(x - a->lin.alpha_p * y) / det, (-a->lin.alpha_v * x + y) / det};
    double dq[2] = {(a->start[1] - a->lin.alpha_p * a->start[3]) / det, (-a->lin.alpha_v * a->start[1] + a->start[3]) / det};
    double wm[2] = {a->lin.omega_p, a->lin.omega_v}, dgm[2] = {a->dgamma_p, a->dgamma_v};
    double prog_a[2] = {a->A_p, a->A_v}, prog_g[2] = {a->gamma_p, a->gamma_v};
    const char *an[2] = {"A_p*", "A_v*"}, *gn[2] = {"gamma_p*", "gamma_v*"};
    const char *ax[2] = {"A^*_p", "A^*_v"}, *gx[2] = {"\\gamma^*_p", "\\gamma^*_v"};
    double diff = 0;
    for (int m = 0; m < 2; m++) {
        double A = hypot(qm[m], dq[m] / wm[m]);
        double g = atan2(qm[m], dq[m] / wm[m]) - (wm[m] + dgm[m]) * s->c.dtheta;
        g = prog_g[m] + remainder(g - prog_g[m], 2 * M_PI);
        val(t, an[m], ax[m], A);
        val(t, gn[m], gx[m], g);
        diff = fmax(diff, fmax(fabs(A - prog_a[m]), fabs(g - prog_g[m])));
    }
    check_lim(t, t->tex ? "largest difference from the $A^*$, $\\gamma^*$ that \\texttt{solve} prints" : "largest difference from the A*, gamma* that solve prints",
              diff, 1e-9, "agree");
    ex_text(t, "In words: the phases decide the after-slew response, and they come from the velocities; the full derivative of (51) "
                "adds A' sin tau and A gamma' cos tau to each velocity and moves the phases by about A'/(A omega) (check --start derivative).",
            "\\emph{In words:} the phases decide the after-slew response, and they come from the velocities; the full derivative "
            "of (51) adds $A'\\sin\\tau$ and $A\\gamma'\\cos\\tau$ to each velocity and moves the phases by about $A'/(A\\omega)$ "
            "(\\cmd{check -{}-start derivative}).");
}

/* the exercises, 1 .. SV_EXERCISES */
static void (*const EXERCISES[])(tr *t, const sv_solution *s, int q) = {
    exercise_1, exercise_2, exercise_3, exercise_4, exercise_5, exercise_6, exercise_7,
};
_Static_assert(sizeof EXERCISES / sizeof EXERCISES[0] == SV_EXERCISES, "trace.c: one function per exercise");

int sv_trace_exercise(sv_buf *b, const sv_solution *s, int n, const sv_trace_opts *opt, sv_error *err)
{
    tr t = {b, opt->tex, 0, 1, !opt->ascii && !opt->tex, opt->ascii};
    const int q = opt->question; /* --question: the question alone, for a class */
    const sv_case *c = &s->c;
    if (n < 1 || n > SV_EXERCISES)
        return sv_fail(err, NULL, 0, NULL, "--exercise: %d is not an exercise (1 to %d)", n, SV_EXERCISES);
    if (!t.tex)
        sv_buf_printf(b, "%s\nExercise %d\n", c->title, n);
    else
        sv_buf_printf(b, "%% generated by slewvop trace --exercise %d --format tex\n", n);
    EXERCISES[n - 1](&t, s, q);
    return 0;
}
