/* SPDX-License-Identifier: GPL-3.0-or-later */
/* physout.c -- units out for solve, integrate, analytic, compare (see physout.h). */
#include "physout.h"
#include "base/json.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sv_physout_state_table(sv_buf *b, const sv_out_scale *k, const double *theta, const double *y, size_t n,
                            int modes)
{
    const int m = modes > 1 ? modes : 1;
    const size_t d = 2 + 2 * (size_t)m;
    sv_buf_puts(b, "# theta psi dpsi");
    if (m == 1)
        sv_buf_puts(b, " u du");
    else
        for (int j = 1; j <= m; j++)
            sv_buf_printf(b, " u%d du%d", j, j);
    sv_buf_printf(b, " t%s psi%s dpsi%s", sv_out_suffix(SV_OUT_S), sv_out_suffix(SV_OUT_DEG), sv_out_suffix(SV_OUT_DEG_S));
    if (m == 1)
        sv_buf_printf(b, " tip%s dtip%s", sv_out_suffix(SV_OUT_M), sv_out_suffix(SV_OUT_M_S));
    sv_buf_puts(b, "\n");
    for (size_t r = 0; r < n; r++) {
        const double *x = y + r * d;
        sv_buf_printf(b, "%.17g", theta[r]);
        for (size_t i = 0; i < d; i++)
            sv_buf_printf(b, "\t%.17g", x[i]);
        sv_buf_printf(b, "\t%.17g\t%.17g\t%.17g", sv_out(k, SV_OUT_S, theta[r]), sv_out(k, SV_OUT_DEG, x[0]),
                      sv_out(k, SV_OUT_DEG_S, x[1]));
        if (m == 1)
            sv_buf_printf(b, "\t%.17g\t%.17g", sv_out(k, SV_OUT_M, x[2]), sv_out(k, SV_OUT_M_S, x[3]));
        sv_buf_puts(b, "\n");
    }
}

void sv_json_insert_key(sv_buf *b, size_t at, const char *sep, const char *ins)
{
    size_t p = b->len;
    while (p > at && b->data[p - 1] != '}')
        p--;
    if (p == at || b->oom)
        return;
    p--; /* the closing brace */
    size_t h = p; /* the white space before it stays before it */
    while (h > at && (b->data[h - 1] == '\n' || b->data[h - 1] == ' '))
        h--;
    size_t tl = b->len - h;
    char *tail = malloc(tl + 1);
    if (!tail) {
        b->oom = 1; /* the key is missing: sv_buf_commit refuses the output */
        return;
    }
    memcpy(tail, b->data + h, tl);
    tail[tl] = '\0';
    b->len = h;
    sv_buf_puts(b, sep);
    sv_buf_puts(b, ins);
    sv_buf_puts(b, tail);
    free(tail);
}

/* ins's text into b's object at, its failure b's (physout.h) */
static void insert_buf(sv_buf *b, size_t at, sv_buf *in)
{
    if (in->oom || !in->data)
        b->oom = 1;
    else
        sv_json_insert_key(b, at, ", ", in->data);
    sv_buf_free(in);
}

/* one key "NAME_SUFFIX": the value in that unit */
static void kout(sv_buf *b, const sv_out_scale *k, const char *name, sv_out_unit u, double x, int comma)
{
    char key[48];
    snprintf(key, sizeof key, "%s%s", name, sv_out_suffix(u));
    sv_json_knum(b, key, sv_out(k, u, x));
    if (comma)
        sv_buf_puts(b, ", ");
}

/* a phase's physical values: frequencies, constants (after: amplitudes) */
typedef struct {
    const sv_linear *L;
    double psi_const, u_const;
    int after;
    double A_p, A_v;
} phase;

static void phase_json(sv_buf *b, const sv_out_scale *k, const phase *p)
{
    sv_buf_puts(b, "{");
    kout(b, k, "omega_p", SV_OUT_RAD_S, p->L->omega_p, 1);
    kout(b, k, "omega_p", SV_OUT_HZ, p->L->omega_p, 1);
    kout(b, k, "omega_v", SV_OUT_RAD_S, p->L->omega_v, 1);
    kout(b, k, "omega_v", SV_OUT_HZ, p->L->omega_v, 1);
    kout(b, k, "psi_const", SV_OUT_DEG, p->psi_const, 1);
    kout(b, k, "tip_const", SV_OUT_M, p->u_const, p->after);
    if (p->after) {
        kout(b, k, "A_p", SV_OUT_DEG, p->A_p, 1);
        kout(b, k, "tip_amplitude", SV_OUT_M, p->A_v, 0);
    }
    sv_buf_puts(b, "}");
}

static void phase_text(sv_buf *b, const sv_out_scale *k, const phase *p, int tex)
{
    const char *star = p->after ? "*" : "";
    const char *w = tex ? "$\\omega_" : "omega_";
    const char *e = tex ? "$" : "";
    sv_buf_printf(b, "%s%s: %sp%s%s = %.6g rad/s = %.6g Hz, %sv%s%s = %.6g rad/s = %.6g Hz; pitch constant %.6g deg, "
                     "tip constant %.4g m",
                  tex ? "\\quad " : "  ", p->after ? "after the slew" : "during the slew", w, tex && *star ? "^*" : star,
                  e, sv_out(k, SV_OUT_RAD_S, p->L->omega_p), sv_out(k, SV_OUT_HZ, p->L->omega_p), w,
                  tex && *star ? "^*" : star, e, sv_out(k, SV_OUT_RAD_S, p->L->omega_v),
                  sv_out(k, SV_OUT_HZ, p->L->omega_v), sv_out(k, SV_OUT_DEG, p->psi_const), sv_out(k, SV_OUT_M, p->u_const));
    if (p->after)
        sv_buf_printf(b, "; pitch amplitude %.6g deg, tip amplitude %.4g m", sv_out(k, SV_OUT_DEG, p->A_p),
                      sv_out(k, SV_OUT_M, p->A_v));
    sv_buf_puts(b, tex ? "\\\\\n" : "\n");
}

void sv_physout_solve(sv_buf *b, const sv_out_scale *k, const sv_solution *s, sv_phys_layout layout)
{
    /* the constants as printed: during, (51)'s terms of frequency zero
       (terms.h); after, (52)'s psi0* + A13*, A23* */
    phase ph[2] = {
        {&s->d.lin, sv_const_psi_during(s), sv_const_u_during(s), 0, 0, 0},
        {&s->a.lin, s->a.lin.psi0 + s->a.A13, s->a.A23, 1, s->a.A_p, s->a.A_v},
    };
    if (layout == SV_PHYS_JSON) {
        sv_buf in;
        sv_buf_init(&in);
        sv_buf_puts(&in, "\"physical\": {");
        sv_json_knum(&in, "Omega_rad_s", k->Omega);
        sv_buf_puts(&in, ", ");
        sv_json_knum(&in, "l_m", k->l);
        sv_buf_puts(&in, ", ");
        kout(&in, k, "delta_theta", SV_OUT_S, s->c.dtheta, 1);
        sv_buf_puts(&in, "\"during\": ");
        phase_json(&in, k, &ph[0]);
        sv_buf_puts(&in, ", \"after\": ");
        phase_json(&in, k, &ph[1]);
        sv_buf_puts(&in, "}");
        insert_buf(b, 0, &in);
        return;
    }
    const int tex = layout == SV_PHYS_TEX;
    if (tex)
        sv_buf_printf(b, "\\noindent In physical units ($\\Omega = %.10g$ rad/s, $t = \\theta/\\Omega$, tip deflection "
                         "$l u$ with $l = %.6g$ m): the slew takes %.6g s.\\\\\n",
                      k->Omega, k->l, sv_out(k, SV_OUT_S, s->c.dtheta));
    else
        sv_buf_printf(b, "In physical units (Omega = %.10g rad/s, t = theta/Omega, tip deflection l u with l = %.6g m): "
                         "the slew takes %.6g s\n",
                      k->Omega, k->l, sv_out(k, SV_OUT_S, s->c.dtheta));
    for (int i = 0; i < 2; i++)
        phase_text(b, k, &ph[i], tex);
}

static void stats_json(sv_buf *b, const sv_out_scale *k, const char *key, sv_out_unit u, const sv_err_stats *st, int comma)
{
    sv_json_key(b, key);
    sv_buf_puts(b, "{");
    sv_json_ke(b, "max", sv_out(k, u, st->max));
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "rms", sv_out(k, u, st->rms));
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "max_during", sv_out(k, u, st->max_during));
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "max_after", st->has_after ? sv_out(k, u, st->max_after) : NAN);
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "amplitude", sv_out(k, u, st->amplitude));
    sv_buf_printf(b, "}%s", comma ? ", " : "");
}

static void stats_text(sv_buf *b, const sv_out_scale *k, const char *label, sv_out_unit u, const sv_err_stats *st)
{
    char after[32] = "-", name[32];
    if (st->has_after)
        snprintf(after, sizeof after, "%.3e", sv_out(k, u, st->max_after));
    snprintf(name, sizeof name, "%s %s", label, sv_out_word(u));
    sv_buf_printf(b, "%-16s %11.3e %11.3e %11.3e %11s %11.3e\n", name, sv_out(k, u, st->max), sv_out(k, u, st->rms),
                  sv_out(k, u, st->max_during), after, sv_out(k, u, st->amplitude));
}

void sv_physout_compare(sv_buf *b, sv_cmp_format f, const sv_out_scale *k, double end, const sv_comparison *cmp,
                        size_t at)
{
    if (f == SV_CMP_TSV)
        return;
    if (f == SV_CMP_TEXT) {
        sv_buf_printf(b, "in physical units (to t = %.6g s; tip deflection l u, l = %.6g m):\n", sv_out(k, SV_OUT_S, end),
                      k->l);
        sv_buf_printf(b, "%-16s %11s %11s %11s %11s %11s\n", "", "max", "rms", "max_during", "max_after", "amplitude");
        stats_text(b, k, "psi (51-52)", SV_OUT_DEG, &cmp->psi);
        stats_text(b, k, "tip (51-52)", SV_OUT_M, &cmp->u);
        stats_text(b, k, "psi (40)", SV_OUT_DEG, &cmp->lin_psi);
        stats_text(b, k, "tip (40)", SV_OUT_M, &cmp->lin_u);
        return;
    }
    sv_buf in;
    sv_buf_init(&in);
    sv_buf_puts(&in, "\"physical\": {");
    kout(&in, k, "end", SV_OUT_S, end, 1);
    stats_json(&in, k, "psi_deg", SV_OUT_DEG, &cmp->psi, 1);
    stats_json(&in, k, "tip_m", SV_OUT_M, &cmp->u, 1);
    sv_buf_puts(&in, "\"linear\": {");
    stats_json(&in, k, "psi_deg", SV_OUT_DEG, &cmp->lin_psi, 1);
    stats_json(&in, k, "tip_m", SV_OUT_M, &cmp->lin_u, 0);
    sv_buf_puts(&in, "}}");
    insert_buf(b, at, &in);
}
