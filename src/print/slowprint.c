/* SPDX-License-Identifier: GPL-3.0-or-later */
/* slowprint.c -- the slowly varying frequency form printed (see slowprint.h). */
#include "slowprint.h"
#include "base/json.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const THETA[3] = {"θ", "*theta", "\\theta"}, *const PSI[3] = {"ψ", "psi", "\\psi"};
static const char *const PHI[3] = {"φ", "phi", "\\varphi"};

/* dec decimals (the paper's 4, or solve --digits), no negative zero */
static void numd(sv_buf *b, double x, int dec)
{
    if (fabs(x) < 0.5 * pow(10.0, -dec))
        x = 0.0;
    sv_buf_printf(b, "%.*f", dec, x);
}

/* 10 significant digits: the monomial coefficients of S, C are large and of
   alternating sign, so that fewer digits would not give the form back */
static void coef(sv_buf *b, double v, int st)
{
    char t[64];
    snprintf(t, sizeof t, "%.10g", v == 0 ? 0.0 : v);
    char *e = strchr(t, 'e');
    if (st == 2 && e) {
        *e = '\0';
        sv_buf_printf(b, "%s\\times10^{%d}", t, atoi(e + 1));
    } else {
        sv_buf_puts(b, t);
    }
}

/* LaTeX: a new line of the align* once this one is past about 100 characters */
static void tex_break(sv_buf *b, int st, size_t *line)
{
    if (st == 2 && b->len - *line > 100) {
        sv_buf_puts(b, "\\\\\n  &\\quad");
        *line = b->len;
    }
}

/* sum c_k s^k, zero coefficients skipped */
static void poly(sv_buf *b, const double *c, int n, int st)
{
    int first = 1;
    size_t line = b->len;
    for (int k = 0; k < n; k++) {
        if (c[k] == 0)
            continue;
        tex_break(b, st, &line);
        sv_buf_puts(b, first ? (c[k] < 0 ? "-" : "") : (c[k] < 0 ? " - " : " + "));
        coef(b, fabs(c[k]), st);
        if (k == 1)
            sv_buf_puts(b, st == 2 ? "\\,s" : " s");
        else if (k > 1)
            sv_buf_printf(b, st == 2 ? "\\,s^{%d}" : " s^%d", k);
        first = 0;
    }
    if (first)
        sv_buf_puts(b, "0");
}

static void mode_bare(sv_buf *b, int m, int st)
{
    const char *md = m ? "v" : "p";
    if (st == 2)
        sv_buf_printf(b, "W_%s(s)\\left[S_%s(s)\\sin\\varphi_%s(s) + C_%s(s)\\cos\\varphi_%s(s)\\right]", md, md, md, md, md);
    else
        sv_buf_printf(b, "W_%s(s)[S_%s(s) sin %s_%s(s) + C_%s(s) cos %s_%s(s)]", md, md, PHI[st], md, md, PHI[st], md);
}

/* a mode, with its fast terms F_m(s) (slowform.h nfd) where it has them */
static void mode(sv_buf *b, const sv_slowform *F, int m, int st)
{
    if (F->nfd == 0) {
        mode_bare(b, m, st);
        return;
    }
    sv_buf_puts(b, st == 2 ? "\\left\\{" : "{");
    mode_bare(b, m, st);
    sv_buf_printf(b, " + F_%s(s)%s", m ? "v" : "p", st == 2 ? "\\right\\}" : "}");
}

/* F_m(s) = sum_h B_mj(s) sin(j phi_v) + D_mj(s) cos(j phi_v), and its amplitudes */
static void fast_rows(sv_buf *b, const sv_slowform *F, int m, int st, void (*pl)(sv_buf *, const double *, int, int),
                      const char *eol)
{
    const char *md = m ? "v" : "p";
    sv_buf_printf(b, "F_%s(s) = ", md);
    for (int h = 0; h < SV_SLOW_NH; h++) {
        const int j = F->fj[m][h];
        char arg[32];
        if (j == 1)
            snprintf(arg, sizeof arg, "%s_v(s)", PHI[st]);
        else
            snprintf(arg, sizeof arg, "%d%s%s_v(s)", j, st == 2 ? "\\," : "", PHI[st]);
        if (j == 0)
            sv_buf_printf(b, "%sD_%s0(s)", h ? " + " : "", md);
        else
            sv_buf_printf(b, "%sB_%s%d(s) %s %s + D_%s%d(s) %s %s", h ? " + " : "", md, j, st == 2 ? "\\sin" : "sin", arg,
                          md, j, st == 2 ? "\\cos" : "cos", arg);
    }
    sv_buf_puts(b, eol);
    for (int h = 0; h < SV_SLOW_NH; h++) {
        const int j = F->fj[m][h];
        if (j != 0) {
            sv_buf_printf(b, "B_%s%d(s) = ", md, j);
            pl(b, F->fs[m][h], F->nfd, st);
            sv_buf_puts(b, eol);
        }
        sv_buf_printf(b, "D_%s%d(s) = ", md, j);
        pl(b, F->fc[m][h], F->nfd, st);
        sv_buf_puts(b, eol);
    }
}

static void expression(sv_buf *b, const sv_solution *s, int is_u, int st, int dec)
{
    const sv_slowform *F = &s->sf;
    const double zero = 0.5 * pow(10.0, -dec); /* rounds to zero at dec decimals */
    sv_buf_printf(b, "%s = ", is_u ? "u" : PSI[st]);
    double c0 = is_u ? sv_const_u_during(s) : sv_const_psi_during(s);
    int first = 1;
    size_t line = b->len;
    if (fabs(c0) >= zero) {
        sv_buf_puts(b, c0 < 0 ? "-" : "");
        numd(b, fabs(c0), dec);
        first = 0;
    }
    for (int m = 0; m < 2; m++) {
        int own = (m == 0) == (is_u == 0);
        double k = own ? 1.0 : (is_u ? F->alpha_v : F->alpha_p);
        if (!own && F->nsh > 0) {
            /* the mode shape along the slew, a polynomial printed below */
            static const char *const AL[3] = {"α", "alpha", "\\alpha"};
            sv_buf_puts(b, first ? "" : " + ");
            sv_buf_printf(b, "%s_%s(s)%s", AL[st], is_u ? "v" : "p", st == 1 ? "*" : (st == 2 ? "\\," : " "));
            mode(b, F, m, st);
            first = 0;
            tex_break(b, st, &line);
            continue;
        }
        if (!own && fabs(k) < zero)
            continue;
        sv_buf_puts(b, first ? (k < 0 ? "-" : "") : (k < 0 ? " - " : " + "));
        if (!own) {
            numd(b, fabs(k), dec);
            sv_buf_puts(b, st == 1 ? "*" : (st == 2 ? "\\," : " "));
        }
        mode(b, F, m, st);
        first = 0;
        tex_break(b, st, &line);
    }
    for (int i = 1; i < SV_SLOW_NF; i++) { /* i = 4..9; i = 3 is in the constant */
        double a = is_u ? F->f2[i] : F->f1[i];
        if (fabs(a) < zero)
            continue;
        tex_break(b, st, &line);
        sv_buf_puts(b, first ? (a < 0 ? "-" : "") : (a < 0 ? " - " : " + "));
        numd(b, fabs(a), dec);
        sv_buf_puts(b, st == 2 ? " \\sin(" : " sin(");
        numd(b, F->fw[i], dec);
        sv_buf_puts(b, THETA[st]);
        if (fabs(F->fg[i]) >= zero) {
            sv_buf_puts(b, F->fg[i] < 0 ? " - " : " + ");
            numd(b, fabs(F->fg[i]), dec);
        }
        sv_buf_puts(b, ")");
        first = 0;
    }
    if (first)
        sv_buf_puts(b, "0");
}

void sv_slow_print(sv_buf *b, const sv_solution *s, int st, int dec)
{
    const sv_slowform *F = &s->sf;
    const char *eol = st == 2 ? "\\\\\n  &" : "\n";
    if (st == 2)
        sv_buf_puts(b, "  &");
    expression(b, s, 0, st, dec);
    sv_buf_puts(b, eol);
    expression(b, s, 1, st, dec);
    sv_buf_puts(b, eol);
    if (st == 2) {
        sv_buf_printf(b, "s = \\theta/\\Delta\\theta = \\theta/%.10g", F->T);
    } else {
        sv_buf_printf(b, "where s = %s/%.10g (the slew's share so far) and", st == 1 ? "theta" : "θ", F->T);
    }
    sv_buf_puts(b, eol);
    for (int m = 0; m < 2; m++) {
        const char *md = m ? "v" : "p";
        struct { const char *name; const double *c; int n; } rows[4] = {
            {"%s_%s(s) = ", F->phi[m], F->nphi}, {"W_%s(s) = ", F->w[m], F->nw},
            {"S_%s(s) = ", F->S[m], F->ne}, {"C_%s(s) = ", F->C[m], F->ne}};
        for (int r = 0; r < 4; r++) {
            if (r == 0)
                sv_buf_printf(b, "%s_%s(s) = ", PHI[st], md);
            else
                sv_buf_printf(b, rows[r].name, md);
            poly(b, rows[r].c, rows[r].n, st);
            sv_buf_puts(b, m == 1 && r == 3 && F->nsh == 0 && F->nfd == 0 ? "\n" : eol);
        }
    }
    for (int m = 0; m < 2 && F->nfd > 0; m++)
        fast_rows(b, F, m, st, poly, eol);
    if (F->nsh > 0) {
        static const char *const AL[3] = {"α", "alpha", "\\alpha"};
        sv_buf_printf(b, "%s_p(s) = ", AL[st]);
        poly(b, F->shp[1], F->nsh, st);
        sv_buf_puts(b, eol);
        sv_buf_printf(b, "%s_v(s) = ", AL[st]);
        poly(b, F->shp[0], F->nsh, st);
        sv_buf_puts(b, "\n");
    }
}

static void jarr(sv_buf *b, const char *key, const double *v, int n)
{
    sv_json_key(b, key);
    sv_buf_puts(b, " [");
    for (int i = 0; i < n; i++) {
        sv_json_num(b, v[i], "%.17g", v[i] == 0 ? 0.0 : v[i]);
        sv_buf_puts(b, i + 1 < n ? ", " : "");
    }
    sv_buf_puts(b, "], ");
}

void sv_slow_json(sv_buf *b, const sv_solution *s)
{
    const sv_slowform *F = &s->sf;
    sv_json_key(b, "slow");
    sv_buf_puts(b, " {");
    const char *k5[5] = {"T", "alpha_p", "alpha_v", "c_psi", "c_u"};
    const double v5[5] = {F->T, F->alpha_p, F->alpha_v, F->c_psi, F->c_u};
    for (int i = 0; i < 5; i++) {
        sv_json_knum(b, k5[i], v5[i]);
        sv_buf_puts(b, i < 4 ? ", " : ",\n    ");
    }
    for (int m = 0; m < 2; m++) {
        const char *md = m ? "v" : "p";
        char k[16];
        snprintf(k, sizeof k, "phi_%s", md); jarr(b, k, F->phi[m], F->nphi);
        snprintf(k, sizeof k, "W_%s", md); jarr(b, k, F->w[m], F->nw);
        snprintf(k, sizeof k, "S_%s", md); jarr(b, k, F->S[m], F->ne);
        snprintf(k, sizeof k, "C_%s", md); jarr(b, k, F->C[m], F->ne);
        sv_buf_puts(b, "\n    ");
    }
    if (F->nfd > 0) {
        /* the fast terms (slowform.h): per mode, harmonic j of phi_v, B (sin), D (cos) */
        for (int m = 0; m < 2; m++)
            for (int h = 0; h < SV_SLOW_NH; h++) {
                char k[24];
                snprintf(k, sizeof k, "B_%s%d", m ? "v" : "p", F->fj[m][h]);
                jarr(b, k, F->fs[m][h], F->nfd);
                snprintf(k, sizeof k, "D_%s%d", m ? "v" : "p", F->fj[m][h]);
                jarr(b, k, F->fc[m][h], F->nfd);
            }
        sv_buf_puts(b, "\n    ");
    }
    if (F->nsh > 0) {
        jarr(b, "alpha_p_s", F->shp[1], F->nsh);
        jarr(b, "alpha_v_s", F->shp[0], F->nsh);
        sv_buf_puts(b, "\n    ");
    }
    jarr(b, "omega_start", F->omega0, 2);
    jarr(b, "omega_end", F->omega1, 2);
    jarr(b, "fit_omega", F->fit_omega, 2);
    jarr(b, "fit_W", F->fit_w, 2);
    sv_json_key(b, "fit_elements");
    sv_buf_puts(b, " [");
    sv_json_num(b, F->fit_e[0], "%.17g", F->fit_e[0]);
    sv_buf_puts(b, ", ");
    sv_json_num(b, F->fit_e[1], "%.17g", F->fit_e[1]);
    sv_buf_puts(b, "],\n    ");
    /* after the slew: the invariant torus that set the rates and constants
       of (52) (improved_torus.h); converged false: the first-order rates */
    sv_json_key(b, "torus");
    sv_buf_printf(b, " {\"converged\": %s, \"passes\": %d, ", F->torus_ok ? "true" : "false", F->torus_passes);
    const double om[2] = {F->torus_ok ? F->torus_omega[0] : 0, F->torus_ok ? F->torus_omega[1] : 0};
    const double ce[2] = {F->torus_ok ? F->torus_center[0] : 0, F->torus_ok ? F->torus_center[1] : 0};
    jarr(b, "omega", om, 2);
    /* 0: not measured (the torus of another branch, no equilibrium): null */
    sv_json_key(b, "omega_first_order");
    sv_buf_puts(b, " [");
    for (int m = 0; m < 2; m++) {
        if (F->torus_first[m] == 0)
            sv_buf_puts(b, "null");
        else
            sv_json_num(b, F->torus_first[m], "%.17g", F->torus_first[m]);
        sv_buf_puts(b, m ? "], " : ", ");
    }
    sv_json_key(b, "mean_state");
    sv_buf_puts(b, " [");
    sv_json_num(b, ce[0], "%.17g", ce[0]);
    sv_buf_puts(b, ", ");
    sv_json_num(b, ce[1], "%.17g", ce[1]);
    sv_buf_puts(b, "]}}");
}
