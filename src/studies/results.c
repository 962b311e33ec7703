/* SPDX-License-Identifier: GPL-3.0-or-later */
/* results.c -- check and compare layouts (see results.h). */
#include "results.h"
#include "base/json.h"
#include "model/model.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <string.h>

/* the reason beside a verdict (check --why): the ledger row's source and
   source_reason, its kind when the ledger has no source column */
static void why_text(char *t, size_t n, const sv_check_row *w)
{
    if (strcmp(w->verdict, "match") == 0)
        snprintf(t, n, "-");
    else if (strcmp(w->verdict, "UNEXPLAINED") == 0)
        snprintf(t, n, "no ledger row covers it");
    else if (strcmp(w->verdict, "U1-inherited") == 0)
        snprintf(t, n, "open: inside the interval the printed during-slew rates (U1) propagate");
    else if (w->why && w->why->source[0])
        snprintf(t, n, "%s: %s", w->why->source, w->why->reason);
    else if (w->why)
        snprintf(t, n, "%s", w->why->kind);
    else
        snprintf(t, n, "-");
}

/* "E explained (A1 6, N3 1)": the verdicts of one class, each id with its
   count, in the order they first appear in the table */
static void count_ids(sv_buf *b, const sv_check_result *res, int n, const char *label, int open)
{
    sv_buf_printf(b, "%d %s", n, label);
    if (n == 0)
        return;
    sv_buf_puts(b, " (");
    int first = 1;
    for (int i = 0; i < res->n; i++) {
        const sv_check_row *w = &res->row[i];
        if (strcmp(w->verdict, "match") == 0 || strcmp(w->verdict, "UNEXPLAINED") == 0 ||
            sv_check_row_open(w) != open)
            continue;
        int seen = 0, k = 0;
        for (int j = 0; j < res->n; j++) {
            if (strcmp(res->row[j].verdict, w->verdict) != 0)
                continue;
            seen |= j < i;
            k++;
        }
        if (seen)
            continue;
        sv_buf_printf(b, "%s%s %d", first ? "" : ", ", w->verdict, k);
        first = 0;
    }
    sv_buf_puts(b, ")");
}

static void check_json(sv_buf *b, const char *casefile, const char *printedfile, sv_radians_mode mode,
                       const char *tag, const sv_check_result *res, sv_consts_set consts, int printed_rates, int why)
{
    sv_buf_puts(b, "{");
    sv_json_kstr(b, "case", casefile);
    sv_buf_puts(b, ", ");
    sv_json_kstr(b, "printed", printedfile);
    sv_buf_puts(b, ", ");
    sv_json_kstr(b, "radians", mode == SV_RAD_PAPER ? "paper" : "exact");
    sv_buf_puts(b, ", ");
    sv_json_kstr(b, "constants", sv_consts_set_name(consts));
    sv_buf_printf(b, ", \"with_printed_rates\": %s,\n \"rows\": [", printed_rates ? "true" : "false");
    for (int i = 0; i < res->n; i++) {
        const sv_check_row *w = &res->row[i];
        sv_buf_printf(b, "%s\n  {", i ? "," : "");
        sv_json_kstr(b, "name", w->name);
        sv_buf_puts(b, ", \"printed\": ");
        sv_json_num(b, w->printed, "%.*f", w->decimals, w->printed);
        if (gsl_finite(w->printed))
            sv_buf_printf(b, ", \"decimals\": %d", w->decimals);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "computed", w->computed);
        sv_buf_puts(b, ", ");
        if (gsl_finite(w->printed) && gsl_finite(w->computed)) {
            sv_json_key(b, "diff_units");
            sv_json_num(b, w->units, "%.6g", w->units == 0 ? 0.0 : w->units);
            sv_buf_puts(b, ", ");
        }
        if (w->has_range) {
            sv_buf_puts(b, "\"range\": [");
            sv_json_num(b, w->lo, "%.17g", w->lo);
            sv_buf_puts(b, ", ");
            sv_json_num(b, w->hi, "%.17g", w->hi);
            sv_buf_puts(b, "], ");
        }
        sv_json_kstr(b, "verdict", w->verdict);
        if (why) {
            char t[480];
            why_text(t, sizeof t, w);
            sv_buf_puts(b, ", ");
            sv_json_kstr(b, "why", t);
        }
        sv_buf_puts(b, "}");
    }
    sv_buf_puts(b, "],\n \"summary\": {");
    sv_json_kstr(b, "tag", tag);
    sv_buf_printf(b, ", \"numbers\": %d, \"match\": %d, \"explained\": %d, \"open\": %d, "
                     "\"unexplained\": %d, \"inputs\": %d, \"inputs_match\": %d, \"computed\": %d, "
                     "\"computed_match\": %d}}\n",
                  res->n, res->nmatch, res->nexplained, res->nopen, res->nunexplained, res->ninputs,
                  res->ninputs_match, res->ncomputed, res->ncomputed_match);
}

void sv_results_check(sv_buf *b, const char *casefile, const char *printedfile, sv_radians_mode mode,
                      const char *ledger, const char *tag, const sv_check_result *res, sv_consts_set consts,
                      int printed_rates, int json, int why)
{
    if (json) {
        check_json(b, casefile, printedfile, mode, tag, res, consts, printed_rates, why);
        return;
    }
    char extra[80] = "";
    if (consts != SV_CONSTS_PRINTED || printed_rates)
        snprintf(extra, sizeof extra, "constants: %s; %s", sv_consts_set_name(consts),
                 printed_rates ? "with printed rates; " : "");
    sv_buf_printf(b, "# slewvop check %s %s (radians: %s; %sledger %s)\n", casefile, printedfile,
                  mode == SV_RAD_PAPER ? "paper" : "exact", extra, ledger);
    sv_buf_printf(b, "# name\tprinted\tcomputed\tdiff_units\tverdict%s%s\n", why ? "\twhy" : "",
                  printed_rates ? "\trange" : "");
    for (int i = 0; i < res->n; i++) {
        const sv_check_row *w = &res->row[i];
        if (gsl_finite(w->printed))
            sv_buf_printf(b, "%s\t%.*f\t", w->name, w->decimals, w->printed);
        else
            sv_buf_printf(b, "%s\t-\t", w->name);
        if (!gsl_finite(w->printed) && gsl_finite(w->computed))
            sv_buf_printf(b, "%.*f\t-\t%s", w->decimals + 2, w->computed, w->verdict);
        else if (gsl_finite(w->computed) && !gsl_finite(w->units))
            sv_buf_printf(b, "%.*f\t-\t%s", w->decimals + 2, w->computed, w->verdict);
        else if (gsl_finite(w->computed))
            sv_buf_printf(b, "%.*f\t%.1f\t%s", w->decimals + 2, w->computed, w->units == 0 ? 0.0 : w->units, w->verdict);
        else
            sv_buf_printf(b, "-\t-\t%s", w->verdict);
        if (why) {
            char t[480];
            why_text(t, sizeof t, w);
            sv_buf_printf(b, "\t%s", t);
        }
        if (printed_rates)
            sv_buf_printf(b, w->has_range ? "\t%.*f:%.*f" : "\t-", w->decimals + 2, w->lo, w->decimals + 2, w->hi);
        sv_buf_puts(b, "\n");
    }
    sv_buf_printf(b, "# summary %s: %d numbers: %d match, ", tag, res->n, res->nmatch);
    count_ids(b, res, res->nexplained, "explained", 0);
    sv_buf_puts(b, ", ");
    count_ids(b, res, res->nopen, "open", 1);
    if (res->nunexplained) /* never "0 UNEXPLAINED": the open count stands there */
        sv_buf_printf(b, ", %d UNEXPLAINED", res->nunexplained);
    sv_buf_puts(b, "\n");
    sv_buf_printf(b, "# count %s: %d printed inputs (case header), %d match; %d computed numbers counted once "
                     "(a number printed in both lines or in two terms is one), %d match\n",
                  tag, res->ninputs, res->ninputs_match, res->ncomputed, res->ncomputed_match);
}

/* max_after: null (JSON) or '-' (text) when the span ends before the slew */
static void jstats(sv_buf *b, const char *key, const sv_err_stats *s, int comma)
{
    sv_json_key(b, key);
    sv_buf_puts(b, "{");
    sv_json_ke(b, "max", s->max);
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "rms", s->rms);
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "max_during", s->max_during);
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "max_after", s->has_after ? s->max_after : NAN); /* null: the span ends before the slew */
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "amplitude", s->amplitude);
    sv_buf_puts(b, ", ");
    sv_json_ke(b, "relative", s->relative);
    sv_buf_printf(b, "}%s", comma ? ", " : "");
}

static void tstats(sv_buf *b, const char *label, const sv_err_stats *s)
{
    char after[32] = "-";
    if (s->has_after)
        snprintf(after, sizeof after, "%.3e", s->max_after);
    sv_buf_printf(b, "%-12s %11.3e %11.3e %11.3e %11s %11.3e %9.3f\n", label, s->max, s->rms, s->max_during,
                  after, s->amplitude, s->relative);
}

/* compare --format tsv: the series, with units out (physout.h) the same
   columns in s, deg and m after them (k NULL: none) */
static void compare_tsv(sv_buf *b, const sv_comparison *cmp, const sv_out_scale *k)
{
    sv_buf_puts(b, "# theta psi_num psi_ana psi_lin u_num u_ana u_lin");
    if (k) /* units out (physout.h): the same columns in s, deg and m after them */
        sv_buf_printf(b, " t%s psi_num%s psi_ana%s psi_lin%s tip_num%s tip_ana%s tip_lin%s", sv_out_suffix(SV_OUT_S),
                      sv_out_suffix(SV_OUT_DEG), sv_out_suffix(SV_OUT_DEG), sv_out_suffix(SV_OUT_DEG),
                      sv_out_suffix(SV_OUT_M), sv_out_suffix(SV_OUT_M), sv_out_suffix(SV_OUT_M));
    sv_buf_puts(b, "\n");
    for (size_t j = 0; j < cmp->n; j++) {
        sv_buf_printf(b, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", cmp->theta[j], cmp->num[j][0],
                      cmp->ana[j][0], cmp->lin[j][0], cmp->num[j][2], cmp->ana[j][2], cmp->lin[j][2]);
        if (k)
            sv_buf_printf(b, "\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g", sv_out(k, SV_OUT_S, cmp->theta[j]),
                          sv_out(k, SV_OUT_DEG, cmp->num[j][0]), sv_out(k, SV_OUT_DEG, cmp->ana[j][0]),
                          sv_out(k, SV_OUT_DEG, cmp->lin[j][0]), sv_out(k, SV_OUT_M, cmp->num[j][2]),
                          sv_out(k, SV_OUT_M, cmp->ana[j][2]), sv_out(k, SV_OUT_M, cmp->lin[j][2]));
        sv_buf_puts(b, "\n");
    }
}

void sv_results_compare(sv_buf *b, sv_cmp_format f, const char *casefile, const char *name, double end,
                        long points, const sv_comparison *cmp, sv_consts_set consts, const sv_out_scale *k)
{
    if (f == SV_CMP_JSON) {
        sv_buf_puts(b, "{");
        sv_json_kstr(b, "case", casefile);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "end", end);
        sv_buf_printf(b, ", \"points\": %ld, ", points);
        if (cmp->model != SV_EOM_PAPER) /* the default output stays as it was */
            sv_json_kstr(b, "model", sv_eom_kind_name(cmp->model)), sv_buf_puts(b, ", ");
        if (cmp->closed_model != sv_model_row_of(cmp->model)->closed_form) /* --closed-model */
            sv_json_kstr(b, "closed_model", sv_eom_kind_name(cmp->closed_model)), sv_buf_puts(b, ", ");
        if (consts != SV_CONSTS_PRINTED) /* the default output stays as it was */
            sv_json_kstr(b, "constants", sv_consts_set_name(consts)), sv_buf_puts(b, ", ");
        if (cmp->form == SV_FORM_IMPROVED) /* the default output stays as it was */
            sv_buf_puts(b, "\"form\": \"improved\", "), sv_buf_puts(b, cmp->slow ? "\"slew_form\": \"slow\", " : "\"slew_form\": \"paper\", ");
        jstats(b, "psi", &cmp->psi, 1);
        jstats(b, "u", &cmp->u, 1);
        sv_buf_puts(b, "\"linear\": {");
        jstats(b, "psi", &cmp->lin_psi, 1);
        jstats(b, "u", &cmp->lin_u, 0);
        sv_buf_puts(b, "}");
        if (cmp->has_handover) {
            sv_buf_puts(b, ", \"handover\": {");
            sv_json_kstr(b, "mode", cmp->handover_exact ? "exact" : "closed");
            const char *hk[4] = {"psi", "dpsi", "u", "du"};
            for (int k = 0; k < 4; k++) {
                sv_buf_puts(b, ", ");
                sv_json_ke(b, hk[k], cmp->handover[k]);
            }
            sv_buf_puts(b, "}");
        }
        /* the closed form's jump at Dtheta: right limit (52) minus left limit */
        {
            sv_buf_puts(b, ", \"jump\": {");
            const char *jk[4] = {"psi", "dpsi", "u", "du"};
            for (int k = 0; k < 4; k++) {
                sv_buf_puts(b, k ? ", " : "");
                sv_json_ke(b, jk[k], cmp->jump[k]);
            }
            sv_buf_puts(b, "}");
        }
        sv_buf_puts(b, "}\n");
    } else if (f == SV_CMP_TSV) {
        compare_tsv(b, cmp, k);
    } else {
        /* a reading other than the default is named (the default line stays as it was) */
        char reading[160] = "";
        size_t l = 0;
        if (cmp->model != SV_EOM_PAPER)
            l += (size_t)snprintf(reading + l, sizeof reading - l, ", model %s", sv_eom_kind_name(cmp->model));
        if (cmp->closed_model != sv_model_row_of(cmp->model)->closed_form)
            l += (size_t)snprintf(reading + l, sizeof reading - l, ", closed form of model %s",
                                  sv_eom_kind_name(cmp->closed_model));
        if (cmp->form == SV_FORM_IMPROVED)
            l += (size_t)snprintf(reading + l, sizeof reading - l, ", form improved");
        if (consts != SV_CONSTS_PRINTED)
            l += (size_t)snprintf(reading + l, sizeof reading - l, ", constants %s", sv_consts_set_name(consts));
        if (cmp->has_handover && cmp->handover_exact)
            snprintf(reading + l, sizeof reading - l, ", hand-over exact");
        sv_buf_printf(b, "%s: closed form against the numerical solution, %ld points to theta = %.6g%s\n", name,
                      points, end, reading);
        sv_buf_printf(b, "%-12s %11s %11s %11s %11s %11s %9s\n", "", "max", "rms", "max_during", "max_after",
                      "amplitude", "relative");
        tstats(b, "psi (51-52)", &cmp->psi);
        tstats(b, "u (51-52)", &cmp->u);
        tstats(b, "psi (40)", &cmp->lin_psi);
        tstats(b, "u (40)", &cmp->lin_u);
    }
}

void sv_results_frequencies_physical(sv_buf *b, int json, const sv_out_scale *k, const sv_exact_linear *x)
{
    double wp = x->omega_p, wv = x->omega_v;
    if (!json) {
        sv_buf_printf(b, "  physical (Omega = %.10g rad/s): omega_p* = %.6g rad/s = %.6g Hz (period %.6g s), omega_v* = "
                      "%.6g rad/s = %.6g Hz (period %.6g s); equilibrium pitch %.6g deg, tip deflection %.6g m\n",
                      k->Omega, sv_out(k, SV_OUT_RAD_S, wp), sv_out(k, SV_OUT_HZ, wp), sv_out(k, SV_OUT_PERIOD_S, wp),
                      sv_out(k, SV_OUT_RAD_S, wv), sv_out(k, SV_OUT_HZ, wv), sv_out(k, SV_OUT_PERIOD_S, wv),
                      sv_out(k, SV_OUT_DEG, x->psi_e), sv_out(k, SV_OUT_M, x->u_e));
        return;
    }
    while (b->len > 0 && (b->data[b->len - 1] == '\n' || b->data[b->len - 1] == '}'))
        if (b->data[--b->len] == '}')
            break;
    sv_buf_puts(b, ", \"physical\": {");
    sv_json_knum(b, "Omega_rad_s", k->Omega);
    const struct { const char *name; sv_out_unit unit; double x; } keys[] = {
        {"omega_p", SV_OUT_RAD_S, wp}, {"omega_p", SV_OUT_HZ, wp}, {"period_p", SV_OUT_PERIOD_S, wp},
        {"omega_v", SV_OUT_RAD_S, wv}, {"omega_v", SV_OUT_HZ, wv}, {"period_v", SV_OUT_PERIOD_S, wv},
        {"psi_e", SV_OUT_DEG, x->psi_e}, {"tip_e", SV_OUT_M, x->u_e},
    };
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        char key[32];
        snprintf(key, sizeof key, "%s%s", keys[i].name, sv_out_suffix(keys[i].unit));
        sv_buf_puts(b, ", ");
        sv_json_knum(b, key, sv_out(k, keys[i].unit, keys[i].x));
    }
    sv_buf_puts(b, "}}\n");
}

void sv_results_frequencies(sv_buf *b, int json, const char *casefile, sv_eom_kind model, const sv_exact_linear *x,
                            const sv_linear *cf, const sv_linfreq *modes)
{
    const char *m = sv_eom_kind_name(model);
    /* --modes N: the damping of the N-mode system */
    const double damping = modes ? fmax(x->damping, modes->damping) : x->damping;
    if (json) {
        /* the top level is the model and modes asked for (issue 26.10: with
           --modes N it was the one-mode system's, the N-mode values only in
           omega_modes): the N-mode equilibrium {psi_e, u_1e}, omega_p and
           the first vibration frequency */
        const int nm = modes && modes->dof >= 2;
        sv_buf_puts(b, "{");
        sv_json_kstr(b, "case", casefile);
        sv_buf_puts(b, ", ");
        sv_json_kstr(b, "model", m);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "psi_e", nm ? modes->x[0] : x->psi_e);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "u_e", nm ? modes->x[1] : x->u_e);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "omega_p", nm ? modes->omega[0] : x->omega_p);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "omega_v", nm ? modes->omega[1] : x->omega_v);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "damping", damping);
        sv_buf_puts(b, ", \"without_c\": {");
        sv_json_knum(b, "omega_p", nm ? modes->omega_noc[0] : x->omega_p_noc);
        sv_buf_puts(b, ", ");
        sv_json_knum(b, "omega_v", nm ? modes->omega_noc[1] : x->omega_v_noc);
        sv_buf_puts(b, "}");
        if (modes) {
            sv_buf_puts(b, ", \"omega_modes\": [");
            for (int i = 0; i < modes->dof; i++) {
                if (i)
                    sv_buf_puts(b, ", ");
                sv_json_num(b, modes->omega[i], "%.17g", modes->omega[i]);
            }
            sv_buf_puts(b, "]");
        }
        sv_buf_puts(b, ", \"closed_form\": ");
        if (cf) {
            sv_buf_puts(b, "{");
            sv_json_knum(b, "psi0", cf->psi0);
            sv_buf_puts(b, ", ");
            sv_json_knum(b, "omega_p", cf->omega_p);
            sv_buf_puts(b, ", ");
            sv_json_knum(b, "omega_v", cf->omega_v);
            sv_buf_puts(b, "}}\n");
        } else
            sv_buf_puts(b, "null}\n");
        return;
    }
    sv_buf_printf(b, "%s: after the slew, the %s equations linearised about their static equilibrium at alpha_f\n",
                  casefile, m);
    sv_buf_printf(b, "  equilibrium  psi = %.10f  u = %.10f\n", x->psi_e, x->u_e);
    sv_buf_printf(b, "  omega_p* = %.10f  omega_v* = %.10f\n", x->omega_p, x->omega_v);
    if (modes) {
        sv_buf_printf(b, "  with %d modes:", modes->dof - 1);
        sv_buf_printf(b, "  omega_p* = %.10f", modes->omega[0]);
        for (int i = 1; i < modes->dof; i++)
            sv_buf_printf(b, "  omega_v%d* = %.10f", i, modes->omega[i]);
        sv_buf_puts(b, "\n");
    }
    sv_buf_printf(b, "  damping (largest |Re lambda| of the first-order system with C) = %.3g\n", damping);
    if (cf)
        sv_buf_printf(b, "  closed form (C* of (35)-(37) at psi0* = %.10f): omega_p* = %.10f  omega_v* = %.10f\n",
                      cf->psi0, cf->omega_p, cf->omega_v);
    else
        sv_buf_puts(b, "  closed form: none for this model (it keeps every term in u)\n");
}
