/* SPDX-License-Identifier: GPL-3.0-or-later */
/* printer.c -- paper format, JSON and LaTeX output of a solution. */
#include "printer.h"
#include "base/json.h"
#include "model/model.h"
#include "model/casekeys.h"
#include "model/physical.h"
#include "slowprint.h"
#include "closed/terms.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *theta, *psi, *eps, *eps_l, *Dtheta, *Dalpha, *alpha0, *deg, *r_v, *mul, *approx;
} symbols;

static const symbols SYM[3] = {
    {"θ", "ψ", "ε", "ε_l", "Δθ", "Δα", "α0", "°", "r_v", "", "≈"},
    {"*theta", "psi", "eps", "eps_l", "Dtheta", "Dalpha", "alpha0", " deg", "r_v", "*", "~"},
    {"\\theta", "\\psi", "\\epsilon", "\\epsilon_l", "\\Delta\\theta", "\\Delta\\alpha", "\\alpha_0", "^\\circ", "r_v", "", "\\approx"},
};

/* "%.Nf" (N = dec decimals) without a negative zero */
static void num(sv_buf *b, double x, int dec)
{
    if (fabs(x) < 0.5 * pow(10.0, -dec))
        x = 0.0;
    sv_buf_printf(b, "%.*f", dec, x);
}

static void signed_join(sv_buf *b, int first, double x)
{
    if (first)
        sv_buf_puts(b, x < 0 ? "-" : "");
    else
        sv_buf_puts(b, x < 0 ? " - " : " + ");
}

static void sin_part(sv_buf *b, const sv_term *t, const symbols *y, sv_style st, int dec)
{
    sv_buf_puts(b, st == SV_STYLE_TEX ? " \\sin(" : " sin(");
    num(b, t->freq, dec);
    sv_buf_puts(b, y->theta);
    if (st == SV_STYLE_TEX)
        sv_buf_puts(b, " ");
    if (fabs(t->phase) >= 0.5 * pow(10.0, -dec)) {
        sv_buf_puts(b, t->phase < 0 ? " - " : " + ");
        num(b, fabs(t->phase), dec);
    }
    sv_buf_puts(b, ")");
}

void sv_print_expression(sv_buf *b, const sv_solution *s, int after, int is_u, sv_style st, int dec)
{
    const symbols *y = &SYM[st];
    sv_term t[SV_MAXTERMS];
    int n = sv_terms(s, after, is_u, dec, t);
    sv_buf_printf(b, "%s = ", is_u ? "u" : y->psi);
    if (n == 0)
        sv_buf_puts(b, "0");
    size_t line_start = b->len;
    for (int i = 0; i < n; i++) {
        const sv_term *x = &t[i];
        size_t term_start = b->len;
        if (x->has_coef) {
            signed_join(b, i == 0, x->coef);
            num(b, fabs(x->coef), dec);
            if (x->has_group)
                sv_buf_puts(b, y->mul);
        } else {
            signed_join(b, i == 0, 1.0);
        }
        if (x->has_group) {
            sv_buf_puts(b, st == SV_STYLE_TEX ? "\\left(" : "(");
            num(b, x->slope, dec);
            sv_buf_puts(b, y->theta);
            sv_buf_puts(b, st == SV_STYLE_TEX ? " " : "");
            sv_buf_puts(b, x->amp < 0 ? " - " : " + ");
            num(b, fabs(x->amp), dec);
            sv_buf_puts(b, st == SV_STYLE_TEX ? "\\right)" : ")");
        }
        if (x->has_sin)
            sin_part(b, x, y, st, dec);
        /* LaTeX: break the line before a term that would take the line past
           about 105 characters of source (the text width at 11pt) */
        if (st == SV_STYLE_TEX && i > 0 && b->len - line_start > 105) {
            size_t n = b->len - term_start;
            char *term = malloc(n + 1);
            if (term) {
                memcpy(term, b->data + term_start, n);
                term[n] = '\0';
                b->len = term_start;
                sv_buf_puts(b, "\\\\\n  &\\quad");
                line_start = b->len;
                sv_buf_puts(b, term);
                free(term);
            }
        }
    }
}

/* One value of the header: "NAME = V" in the paper's layout (fmt) when that
   reads back as the same double; else, for a value the case file wrote
   (exact_ok), the shortest %g form that does (up to 10 digits); else
   "NAME ≈ V" in the paper's layout: a value is never rounded to a
   different number without saying so. */
static void hdr_value(sv_buf *b, const symbols *y, const char *name, double v, const char *fmt, const char *unit,
                      int exact_ok)
{
    char t[64], paper[64];
    snprintf(paper, sizeof paper, fmt, v);
    snprintf(t, sizeof t, "%s", paper);
    int exact = strtod(t, NULL) == v;
    for (int p = 1; p <= 10 && !exact && exact_ok; p++) {
        snprintf(t, sizeof t, "%.*g", p, v);
        exact = strtod(t, NULL) == v;
    }
    sv_buf_printf(b, "%s %s %s%s", name, exact ? "=" : y->approx, exact ? t : paper, unit);
}

void sv_print_header(sv_buf *b, const sv_case *c, sv_radians_mode mode, sv_style st)
{
    const symbols *y = &SYM[st];
    double psi_deg = c->psi_init * 180 / M_PI;
    char psi0[32], dpsi0[32];
    snprintf(psi0, sizeof psi0, "%s(0)", y->psi);
    snprintf(dpsi0, sizeof dpsi0, "%s'(0)", y->psi);
    hdr_value(b, y, y->eps, c->eps, "%g", "", 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, y->Dtheta, c->dtheta_deg, "%g", y->deg, 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, psi0, psi_deg, "%.1f", y->deg, 0); /* from radians: derived */
    sv_buf_puts(b, "  ");
    hdr_value(b, y, "u(0)", c->u_init, "%.1f", "", 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, y->r_v, c->r_v, "%g", "", 1);
    sv_buf_puts(b, "\n");
    hdr_value(b, y, y->eps_l, c->eps_l, "%.1f", "", 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, y->Dalpha, c->dalpha_deg, "%g", y->deg, 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, dpsi0, c->dpsi_init, "%.1f", "", 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, "u'(0)", c->du_init, "%.1f", "", 1);
    sv_buf_puts(b, "  ");
    hdr_value(b, y, y->alpha0, c->alpha0_deg, "%g", y->deg, 1);
    sv_buf_puts(b, "\n");
    sv_buf_printf(b, "(radians: %s; %s = %.10g rad, %s = %.10g rad, %s(0) = %.10g rad)\n",
                  mode == SV_RAD_PAPER ? "paper, 4 decimals" : "exact", y->Dtheta, c->dtheta, y->Dalpha, c->dalpha,
                  y->psi, c->psi_init);
}

/* decimals other than the paper's 4: a line that says so (the default text stays as it was) */
static void decimals_note(sv_buf *b, int dec, int tex)
{
    if (dec != 4)
        sv_buf_printf(b, "%s(closed form printed with %d decimals; solve --digits)\n", tex ? "% " : "", dec);
}

void sv_print_paper(sv_buf *b, const sv_solution *s, sv_radians_mode mode, int ascii, int dec)
{
    sv_style st = ascii ? SV_STYLE_ASCII : SV_STYLE_UNICODE;
    if (s->c.title[0])
        sv_buf_printf(b, "%s\n", s->c.title);
    sv_print_header(b, &s->c, mode, st);
    const sv_closed_terms *row = sv_closed_terms_of(s->opts.model);
    if (row && row->note)
        sv_buf_printf(b, "%s\n", row->note);
    decimals_note(b, dec, 0);
    for (int after = 0; after < 2; after++) {
        sv_buf_puts(b, after ? "After slewing:\n" : "During slewing:\n");
        if (!after && s->sf.on) { /* --form improved: slowly varying frequencies (slowprint.h) */
            sv_slow_print(b, s, ascii ? 1 : 0, dec);
            continue;
        }
        for (int u = 0; u < 2; u++) {
            sv_print_expression(b, s, after, u, st, dec);
            sv_buf_puts(b, "\n");
        }
    }
}

/* ---------- JSON ---------- */

static void jstr(sv_buf *b, const char *s) { sv_json_str(b, s); }

static void jnum(sv_buf *b, const char *key, double v, int comma)
{
    sv_json_knum(b, key, v == 0 ? 0.0 : v);
    if (comma)
        sv_buf_puts(b, ", ");
}

static void jlinear(sv_buf *b, const sv_linear *L)
{
    jnum(b, "psi0", L->psi0, 1);
    jnum(b, "C11", L->C11, 1); jnum(b, "C12", L->C12, 1); jnum(b, "C13", L->C13, 1); jnum(b, "C14", L->C14, 1);
    jnum(b, "C21", L->C21, 1); jnum(b, "C22", L->C22, 1); jnum(b, "C23", L->C23, 1); jnum(b, "C24", L->C24, 1);
    jnum(b, "omega_p", L->omega_p, 1); jnum(b, "omega_v", L->omega_v, 1);
    jnum(b, "alpha_p", L->alpha_p, 1); jnum(b, "alpha_v", L->alpha_v, 1);
    jnum(b, "Delta", L->Delta, 1);
}

static void jarr(sv_buf *b, const char *key, const double *v, int n)
{
    sv_json_key(b, key);
    sv_buf_puts(b, "[");
    for (int i = 0; i < n; i++)
    {
        sv_json_num(b, v[i], "%.17g", v[i] == 0 ? 0.0 : v[i]);
        sv_buf_puts(b, i + 1 < n ? ", " : "");
    }
    sv_buf_puts(b, "], ");
}

void sv_print_json(sv_buf *b, const sv_solution *s, sv_radians_mode mode)
{
    const sv_case *c = &s->c;
    const sv_during *d = &s->d;
    const sv_after *a = &s->a;
    sv_buf_puts(b, "{\n  \"title\": ");
    jstr(b, c->title);
    if (s->opts.model != SV_EOM_PAPER) /* the default output stays as it was */
        sv_buf_puts(b, ",\n  "), sv_json_kstr(b, "model", sv_eom_kind_name(s->opts.model));
    if (s->k.set != SV_CONSTS_PRINTED) /* the default output stays as it was */
        sv_buf_puts(b, ",\n  "), sv_json_kstr(b, "constants", sv_consts_set_name(s->k.set));
    if (s->opts.form == SV_FORM_IMPROVED) /* the default output stays as it was */
        sv_buf_puts(b, ",\n  \"form\": \"improved\", \"slew_form\": \""), sv_buf_puts(b, s->sf.on ? "slow\"" : "paper\"");
    sv_buf_puts(b, ",\n  ");
    sv_json_kstr(b, "radians", mode == SV_RAD_PAPER ? "paper" : "exact");
    sv_buf_puts(b, ",\n  \"inputs\": {");
    for (int i = 0; i < SV_NCASEKEYS; i++)
        jnum(b, sv_case_keys[i].name, sv_case_key_get(c, &sv_case_keys[i]), 1);
    jnum(b, "beta1", s->k.beta1, 1);
    if (s->k.beta1_mass != s->k.beta1) /* check --scan beta1_mass only */
        jnum(b, "beta1_mass", s->k.beta1_mass, 1);
    jnum(b, "beta2", s->k.beta2, 1);
    jnum(b, "eps3", s->k.eps3, 1);
    jnum(b, "eps4", s->k.eps4, 0);
    sv_buf_puts(b, "},\n  \"during\": {");
    jlinear(b, &d->lin);
    sv_buf_puts(b, "\n    \"forcing\": [");
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        sv_buf_printf(b, "%s{\"i\": %d, ", i ? ",\n      " : "\n      ", f->i);
        jnum(b, "omega", f->omega, 1); jnum(b, "gamma", f->gamma, 1); jnum(b, "D1", f->D1, 1);
        jnum(b, "D2", f->D2, 1); jnum(b, "Delta", f->Delta, 1); jnum(b, "A1", f->A1, 1); jnum(b, "A2", f->A2, 0);
        sv_buf_puts(b, "}");
    }
    sv_buf_puts(b, "],\n    ");
    jnum(b, "A_p0", d->A_p0, 1); jnum(b, "gamma_p0", d->gamma_p0, 1);
    jnum(b, "A_v0", d->A_v0, 1); jnum(b, "gamma_v0", d->gamma_v0, 1);
    sv_buf_puts(b, "\n    ");
    jarr(b, "F", d->F, 4);
    jarr(b, "G", d->G, 4);
    sv_buf_puts(b, "\n    ");
    jnum(b, "dA_p", d->dA_p, 1); jnum(b, "dgamma_p", d->dgamma_p, 1);
    jnum(b, "dA_v", d->dA_v, 1); jnum(b, "dgamma_v", d->dgamma_v, 1);
    jnum(b, "psi_const", sv_const_psi_during(s), 1); jnum(b, "u_const", sv_const_u_during(s), 0);
    if (s->sf.on) { /* --form improved: the during-slew form of slowform.h */
        sv_buf_puts(b, ",\n    ");
        sv_slow_json(b, s);
    }
    sv_buf_puts(b, "},\n  \"after\": {");
    jlinear(b, &a->lin);
    sv_buf_puts(b, "\n    ");
    jnum(b, "D23", a->D23, 1); jnum(b, "A13", a->A13, 1); jnum(b, "A23", a->A23, 1);
    jarr(b, "start", a->start, 4);
    sv_buf_puts(b, "\n    ");
    jnum(b, "A_p", a->A_p, 1); jnum(b, "gamma_p", a->gamma_p, 1);
    jnum(b, "A_v", a->A_v, 1); jnum(b, "gamma_v", a->gamma_v, 1);
    sv_buf_puts(b, "\n    ");
    jarr(b, "F", a->F, 4);
    jarr(b, "G", a->G, 4);
    jnum(b, "dA_p", a->dA_p, 1); jnum(b, "dA_v", a->dA_v, 1);
    jnum(b, "dgamma_p", a->dgamma_p, 1); jnum(b, "dgamma_v", a->dgamma_v, 0);
    if (a->nt > 0) {
        /* the consistent improved form's forced torus terms of (52) (butenin.h):
           psi += sum psi_amp sin(freq theta + psi_phase), u likewise */
        sv_buf_puts(b, ",\n    ");
        jarr(b, "torus_freq", a->tw, a->nt);
        jarr(b, "torus_psi_amp", a->ta[0], a->nt);
        jarr(b, "torus_psi_phase", a->tg[0], a->nt);
        sv_buf_puts(b, "\n    ");
        jarr(b, "torus_u_amp", a->ta[1], a->nt);
        jarr(b, "torus_u_phase", a->tg[1], a->nt);
        if (!b->oom && b->len >= 2) { /* jarr's ", " after the last (a failed buffer has none to take back) */
            b->len -= 2;
            b->data[b->len] = '\0';
        }
    }
    sv_buf_puts(b, "}\n}\n");
}

/* ---------- LaTeX ---------- */

void sv_tex_number(sv_buf *b, double v, int digits)
{
    char t[64];
    snprintf(t, sizeof t, "%.*g", digits, v == 0 ? 0.0 : v);
    char *e = strchr(t, 'e');
    if (e) {
        *e = '\0';
        sv_buf_printf(b, "$%s\\times10^{%d}$", t, atoi(e + 1));
    } else {
        sv_buf_printf(b, "$%s$", t);
    }
}

/* a coefficient of the tables; below SV_TEX_ROUNDOFF in size it is
   round-off of a quantity that vanishes (A'* of (52): about 1e-17 in the
   cases) and is printed as such */
static void tnum(sv_buf *b, double v)
{
    if (v != 0 && fabs(v) < SV_TEX_ROUNDOFF)
        sv_buf_puts(b, "$|{\\cdot}|<10^{-15}$");
    else
        sv_tex_number(b, v, 6);
}

void sv_print_tex(sv_buf *b, const sv_solution *s, sv_radians_mode mode, int dec)
{
    const sv_during *d = &s->d;
    const sv_after *a = &s->a;
    const sv_linear *L[2] = {&d->lin, &a->lin};
    const sv_case *c = &s->c;
    sv_buf_printf(b, "%% generated by slewvop solve --format tex (radians: %s)\n", mode == SV_RAD_PAPER ? "paper" : "exact");
    if (s->opts.model != SV_EOM_PAPER)
        sv_buf_printf(b, "%% model: %s\n", sv_eom_kind_name(s->opts.model));
    decimals_note(b, dec, 1);
    /* the inputs as written: %g where that reads back as the same double,
       else the shortest form that does (never rounded silently) */
    const double in[13] = {c->eps, c->eps_l, c->r_v, c->J01, c->J02, c->J03, c->dtheta_deg, c->dalpha_deg,
                           c->alpha0_deg, c->psi_init, c->dpsi_init, c->u_init, c->du_init};
    char g[13][32];
    for (int i = 0; i < 13; i++)
        for (int p = 6; p <= 17; p++) {
            snprintf(g[i], sizeof g[i], "%.*g", p, in[i]);
            if (strtod(g[i], NULL) == in[i])
                break;
        }
    sv_buf_printf(b, "\\noindent Parameters: $\\epsilon=%s$, $\\epsilon_l=%s$, $r_v=%s$, $\\tilde J_{01}=%s$, $\\tilde J_{02}=%s$, "
                     "$\\tilde J_{03}=%s$, $\\Delta\\theta=%s^\\circ$, $\\Delta\\alpha=%s^\\circ$, $\\alpha_0=%s^\\circ$, "
                     "$\\psi(0)=%s$~rad, $\\psi'(0)=%s$, $u(0)=%s$, $u'(0)=%s$ (radians %s: $\\Delta\\theta=%.10g$, "
                     "$\\Delta\\alpha=%.10g$).\n",
                  g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8], g[9], g[10], g[11], g[12],
                  mode == SV_RAD_PAPER ? "as the paper, 4 decimals" : "exact", c->dtheta, c->dalpha);
    sv_buf_puts(b, "\\begin{center}\\small\\begin{tabular}{lrr}\\toprule\n"
                   "coefficient & during the slew & after the slew \\\\\\midrule\n");
    const char *names[] = {"$\\psi_0$ (17)", "$C_{11}$", "$C_{12}$", "$C_{13}$", "$C_{14}$", "$C_{21}$", "$C_{22}$",
                           "$C_{23}$", "$C_{24}$", "$\\omega_p$ (41)", "$\\omega_v$ (42)", "$\\alpha_p$ (43)",
                           "$\\alpha_v$ (43)", "$\\Delta$ (48)"};
    for (int r = 0; r < 14; r++) {
        sv_buf_printf(b, "%s", names[r]);
        for (int j = 0; j < 2; j++) {
            const sv_linear *x = L[j];
            double v[] = {x->psi0, x->C11, x->C12, x->C13, x->C14, x->C21, x->C22, x->C23, x->C24,
                          x->omega_p, x->omega_v, x->alpha_p, x->alpha_v, x->Delta};
            sv_buf_puts(b, " & ");
            tnum(b, v[r]);
        }
        sv_buf_puts(b, " \\\\\n");
    }
    struct { const char *n; double dv, av; } rows[] = {
        {"$A_p(0)$ / $A_p^*$", d->A_p0, a->A_p}, {"$\\gamma_p(0)$ / $\\gamma_p^*$", d->gamma_p0, a->gamma_p},
        {"$A_v(0)$ / $A_v^*$", d->A_v0, a->A_v}, {"$\\gamma_v(0)$ / $\\gamma_v^*$", d->gamma_v0, a->gamma_v},
        {"$A'_p$ (50)", d->dA_p, a->dA_p}, {"$\\gamma'_p$ (50)", d->dgamma_p, a->dgamma_p},
        {"$A'_v$ (50)", d->dA_v, a->dA_v}, {"$\\gamma'_v$ (50)", d->dgamma_v, a->dgamma_v},
    };
    sv_buf_puts(b, "\\midrule\n");
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        sv_buf_printf(b, "%s & ", rows[r].n);
        tnum(b, rows[r].dv);
        sv_buf_puts(b, " & ");
        tnum(b, rows[r].av);
        sv_buf_puts(b, " \\\\\n");
    }
    sv_buf_puts(b, "$D^*_{23}$, $A^*_{13}$, $A^*_{23}$ (53) & & ");
    tnum(b, a->D23); sv_buf_puts(b, ", "); tnum(b, a->A13); sv_buf_puts(b, ", "); tnum(b, a->A23);
    sv_buf_puts(b, " \\\\\n\\bottomrule\\end{tabular}\\end{center}\n");
    sv_buf_puts(b, "\\begin{center}\\small\\begin{tabular}{rrrrrrr}\\toprule\n"
                   "$i$ & $\\omega_i$ (30) & $\\gamma_i$ & $D_{1i}$ (31) & $D_{2i}$ & $A_{1i}$ (44) & $A_{2i}$ (45) \\\\\\midrule\n");
    for (int i = 0; i < SV_NFORCE; i++) {
        const sv_forcing *f = &d->f[i];
        sv_buf_printf(b, "%d", f->i);
        double v[] = {f->omega, f->gamma, f->D1, f->D2, f->A1, f->A2};
        for (int j = 0; j < 6; j++) {
            sv_buf_puts(b, " & ");
            tnum(b, v[j]);
        }
        sv_buf_puts(b, " \\\\\n");
    }
    sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    sv_buf_puts(b, "\\begin{center}\\small\\begin{tabular}{lrrrr}\\toprule\n & $F_1,G_1$ & $F_2,G_2$ & $F_3,G_3$ & $F_4,G_4$ \\\\\\midrule\n");
    for (int r = 0; r < 2; r++) {
        sv_buf_puts(b, r ? "$G$ (49)" : "$F$ (49)");
        for (int j = 0; j < 4; j++) {
            sv_buf_puts(b, " & ");
            tnum(b, r ? d->G[j] : d->F[j]);
        }
        sv_buf_puts(b, " \\\\\n");
    }
    sv_buf_puts(b, "\\bottomrule\\end{tabular}\\end{center}\n");
    for (int after = 0; after < 2; after++) {
        sv_buf_printf(b, "\\noindent %s slewing:\n\\begin{align*}\n", after ? "After" : "During");
        if (!after && s->sf.on) {
            sv_slow_print(b, s, 2, dec);
            sv_buf_puts(b, "\\end{align*}\n");
            continue;
        }
        for (int u = 0; u < 2; u++) {
            sv_buf_puts(b, "  ");
            sv_buf_puts(b, "&");
            sv_print_expression(b, s, after, u, SV_STYLE_TEX, dec);
            sv_buf_puts(b, u ? "\n" : "\\\\\n");
        }
        sv_buf_puts(b, "\\end{align*}\n");
    }
}
/* ---------- the parameters of a case (slewvop params) ---------- */

void sv_print_params(sv_buf *b, const char *file, const sv_case *c, int json)
{
    sv_consts k;
    sv_consts_init(c, &k);
    const sv_physical *p = &c->phys;
    sv_physical_derived d = {0, 0, 0, sv_clamped_lambda1(), 0, 0};
    if (p->given)
        sv_physical_derive(p, &d);
    if (json) {
        sv_buf_puts(b, "{\n  \"case\": ");
        jstr(b, file);
        sv_buf_puts(b, ",\n  \"title\": ");
        jstr(b, c->title);
        sv_buf_puts(b, ",\n  \"nondimensional\": {");
        jnum(b, "epsilon", c->eps, 1); jnum(b, "length_ratio", c->eps_l, 1); jnum(b, "r_v", c->r_v, 1);
        jnum(b, "J01", c->J01, 1); jnum(b, "J02", c->J02, 1); jnum(b, "J03", c->J03, 1);
        jnum(b, "eps3", k.eps3, 1); jnum(b, "eps4", k.eps4, 1); jnum(b, "beta1", k.beta1, 1);
        jnum(b, "beta2", k.beta2, 0);
        sv_buf_puts(b, "},\n  \"physical\": ");
        if (!p->given) {
            sv_buf_puts(b, "null");
        } else {
            sv_buf_puts(b, "{");
            jnum(b, "m0", p->m0, 1); jnum(b, "m1", p->m1, 1); jnum(b, "hinge_offset", p->L, 1);
            jnum(b, "beam_length", p->l, 1); jnum(b, "J01", p->J0[0], 1); jnum(b, "J02", p->J0[1], 1);
            jnum(b, "J03", p->J0[2], 1); jnum(b, "EI", p->EI, 1); jnum(b, "clamped_frequency", p->f1, 1);
            sv_json_kstr(b, "stiffness_given", p->f1_given ? "clamped_frequency" : "EI");
            sv_buf_puts(b, ", ");
            jnum(b, "altitude", p->altitude, 1); jnum(b, "mu", SV_MU_EARTH, 1); jnum(b, "R_earth", SV_R_EARTH, 0);
            sv_buf_puts(b, "}");
        }
        sv_buf_puts(b, ",\n  \"orbit\": ");
        if (!p->given) {
            sv_buf_puts(b, "null");
        } else {
            sv_buf_puts(b, "{");
            jnum(b, "radius", d.R, 1); jnum(b, "Omega", d.Omega, 1); jnum(b, "period", d.period, 1);
            jnum(b, "slew_duration", c->dtheta / d.Omega, 0);
            sv_buf_puts(b, "}");
        }
        sv_buf_puts(b, ",\n  \"beam\": {");
        jnum(b, "lambda1", d.lambda1, 1);
        if (p->given) {
            jnum(b, "omega1", d.omega1, 1);
            jnum(b, "rhoA", p->m1 / p->l, 1);
        }
        jnum(b, "tip_deflection_per_u", p->given ? d.tip_per_u : 1.0, 1);
        sv_json_kstr(b, "u", p->given ? "tip deflection = beam_length * u (m)" : "tip deflection / beam length");
        sv_buf_puts(b, "}\n}\n");
        return;
    }
    sv_buf_printf(b, "%s%s%s\n", file, c->title[0] ? ": " : "", c->title);
    if (p->given) {
        sv_buf_puts(b, "physical values ([physical]):\n");
        sv_buf_printf(b, "  m0 = %.10g kg, m1 = %.10g kg, hinge offset L = %.10g m, beam length l = %.10g m\n",
                      p->m0, p->m1, p->L, p->l);
        sv_buf_printf(b, "  J01 = %.10g, J02 = %.10g, J03 = %.10g kg m^2\n", p->J0[0], p->J0[1], p->J0[2]);
        sv_buf_printf(b, "  EI = %.10g N m^2%s, clamped first frequency f1 = %.10g Hz%s\n", p->EI,
                      p->f1_given ? " (from f1)" : "", p->f1, p->f1_given ? "" : " (from EI)");
        sv_buf_printf(b, "  orbit: circular, altitude %.10g km, radius R = %.10g km (R_E = %.10g km, mu = %.10g m^3/s^2)\n",
                      p->altitude, d.R / 1e3, SV_R_EARTH / 1e3, SV_MU_EARTH);
    } else {
        sv_buf_puts(b, "physical values: none (the case file gives [spacecraft], the nondimensional set)\n");
    }
    sv_buf_puts(b, "nondimensional set (Section 3):\n");
    sv_buf_printf(b, "  epsilon = m1/m0              %.10g\n", c->eps);
    sv_buf_printf(b, "  eps_l   = l/L                %.10g\n", c->eps_l);
    sv_buf_printf(b, "  J~01    = J01/(m0 L^2)       %.10g\n", c->J01);
    sv_buf_printf(b, "  J~02    = J02/(m0 L^2)       %.10g\n", c->J02);
    sv_buf_printf(b, "  J~03    = J03/(m0 L^2)       %.10g\n", c->J03);
    sv_buf_printf(b, "  r_v     = omega1/Omega       %.10g\n", c->r_v);
    sv_buf_printf(b, "  eps3 = %.10g, eps4 = %.10g, beta1 = %.4f, beta2 = %.4f (after (13))\n", k.eps3, k.eps4,
                  k.beta1, k.beta2);
    sv_buf_printf(b, "  omega1 = lambda1^2 sqrt(EI/(rhoA l^4)), rhoA = m1/l, lambda1 = %.10f (cos l cosh l = -1):\n"
                     "  the clamped beam's first bending frequency\n", d.lambda1);
    if (p->given) {
        sv_buf_printf(b, "orbit: Omega = sqrt(mu/R^3) = %.10g rad/s, period %.10g s (%.6g min)\n", d.Omega, d.period,
                      d.period / 60);
        sv_buf_printf(b, "  theta = Omega t: 1 rad of theta is %.10g s; the slew (Delta theta = %.10g rad) lasts %.10g s\n",
                      1 / d.Omega, c->dtheta, c->dtheta / d.Omega);
        sv_buf_printf(b, "  beam: omega1 = %.10g rad/s, rhoA = %.10g kg/m\n", d.omega1, p->m1 / p->l);
        sv_buf_printf(b, "u: the tip deflection over the beam length: tip deflection = l u = %.10g m x u\n", d.tip_per_u);
    } else {
        sv_buf_puts(b, "orbit: not given (theta is the true anomaly; 2 pi is one orbit)\n");
        sv_buf_puts(b, "u: the tip deflection over the beam length (tip deflection = l u)\n");
    }
}
