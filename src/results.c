/* results.c -- check and compare layouts (see results.h). */
#include "results.h"
#include <gsl/gsl_math.h>
#include <stdio.h>

static void check_json(sv_buf *b, const char *casefile, const char *printedfile, sv_radians_mode mode,
                       const char *tag, const sv_check_result *res, sv_consts_set consts, int printed_rates)
{
    sv_buf_printf(b, "{\"case\": \"%s\", \"printed\": \"%s\", \"radians\": \"%s\", \"constants\": \"%s\", "
                     "\"with_printed_rates\": %s,\n \"rows\": [",
                  casefile, printedfile, mode == SV_RAD_PAPER ? "paper" : "exact", sv_consts_set_name(consts),
                  printed_rates ? "true" : "false");
    for (int i = 0; i < res->n; i++) {
        const sv_check_row *w = &res->row[i];
        sv_buf_printf(b, "%s\n  {\"name\": \"%s\", ", i ? "," : "", w->name);
        if (gsl_finite(w->printed))
            sv_buf_printf(b, "\"printed\": %.*f, \"decimals\": %d, ", w->decimals, w->printed, w->decimals);
        else
            sv_buf_puts(b, "\"printed\": null, ");
        if (gsl_finite(w->computed))
            sv_buf_printf(b, "\"computed\": %.17g, ", w->computed);
        else
            sv_buf_puts(b, "\"computed\": null, ");
        if (gsl_finite(w->printed) && gsl_finite(w->computed))
            sv_buf_printf(b, "\"diff_units\": %.6g, ", w->units == 0 ? 0.0 : w->units);
        if (w->has_range)
            sv_buf_printf(b, "\"range\": [%.17g, %.17g], ", w->lo, w->hi);
        sv_buf_printf(b, "\"verdict\": \"%s\"}", w->verdict);
    }
    sv_buf_printf(b, "],\n \"summary\": {\"tag\": \"%s\", \"numbers\": %d, \"match\": %d, \"explained\": %d, "
                     "\"unexplained\": %d, \"inputs\": %d, \"inputs_match\": %d, \"computed\": %d, "
                     "\"computed_match\": %d}}\n",
                  tag, res->n, res->nmatch, res->nexplained, res->nunexplained, res->ninputs, res->ninputs_match,
                  res->ncomputed, res->ncomputed_match);
}

void sv_results_check(sv_buf *b, const char *casefile, const char *printedfile, sv_radians_mode mode,
                      const char *ledger, const char *tag, const sv_check_result *res, sv_consts_set consts,
                      int printed_rates, int json)
{
    if (json) {
        check_json(b, casefile, printedfile, mode, tag, res, consts, printed_rates);
        return;
    }
    char extra[80] = "";
    if (consts != SV_CONSTS_PRINTED || printed_rates)
        snprintf(extra, sizeof extra, "constants: %s; %s", sv_consts_set_name(consts),
                 printed_rates ? "with printed rates; " : "");
    sv_buf_printf(b, "# slewvop check %s %s (radians: %s; %sledger %s)\n", casefile, printedfile,
                  mode == SV_RAD_PAPER ? "paper" : "exact", extra, ledger);
    sv_buf_printf(b, "# name\tprinted\tcomputed\tdiff_units\tverdict%s\n", printed_rates ? "\trange" : "");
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
        if (printed_rates)
            sv_buf_printf(b, w->has_range ? "\t%.*f:%.*f" : "\t-", w->decimals + 2, w->lo, w->decimals + 2, w->hi);
        sv_buf_puts(b, "\n");
    }
    sv_buf_printf(b, "# summary %s: %d numbers: %d match, %d explained by the ledger, %d UNEXPLAINED\n", tag,
                  res->n, res->nmatch, res->nexplained, res->nunexplained);
    sv_buf_printf(b, "# count %s: %d printed inputs (case header), %d match; %d computed numbers counted once "
                     "(a number printed in both lines or in two terms is one), %d match\n",
                  tag, res->ninputs, res->ninputs_match, res->ncomputed, res->ncomputed_match);
}

/* max_after: null (JSON) or '-' (text) when the span ends before the slew */
static void jstats(sv_buf *b, const char *key, const sv_err_stats *s, int comma)
{
    char after[32] = "null";
    if (s->has_after)
        snprintf(after, sizeof after, "%.6e", s->max_after);
    sv_buf_printf(b, "\"%s\": {\"max\": %.6e, \"rms\": %.6e, \"max_during\": %.6e, \"max_after\": %s, "
                     "\"amplitude\": %.6e, \"relative\": %.6e}%s",
                  key, s->max, s->rms, s->max_during, after, s->amplitude, s->relative, comma ? ", " : "");
}

static void tstats(sv_buf *b, const char *label, const sv_err_stats *s)
{
    char after[32] = "-";
    if (s->has_after)
        snprintf(after, sizeof after, "%.3e", s->max_after);
    sv_buf_printf(b, "%-12s %11.3e %11.3e %11.3e %11s %11.3e %9.3f\n", label, s->max, s->rms, s->max_during,
                  after, s->amplitude, s->relative);
}

void sv_results_compare(sv_buf *b, sv_cmp_format f, const char *casefile, const char *name, double end,
                        long points, const sv_comparison *cmp, sv_consts_set consts)
{
    if (f == SV_CMP_JSON) {
        sv_buf_printf(b, "{\"case\": ");
        sv_buf_printf(b, "\"%s\", \"end\": %.17g, \"points\": %ld, ", casefile, end, points);
        if (cmp->model != SV_EOM_PAPER) /* the default output stays as it was */
            sv_buf_printf(b, "\"model\": \"%s\", ", sv_eom_kind_name(cmp->model));
        if (consts != SV_CONSTS_PRINTED) /* the default output stays as it was */
            sv_buf_printf(b, "\"constants\": \"%s\", ", sv_consts_set_name(consts));
        if (cmp->form == SV_FORM_IMPROVED) /* the default output stays as it was */
            sv_buf_puts(b, "\"form\": \"improved\", ");
        jstats(b, "psi", &cmp->psi, 1);
        jstats(b, "u", &cmp->u, 1);
        sv_buf_puts(b, "\"linear\": {");
        jstats(b, "psi", &cmp->lin_psi, 1);
        jstats(b, "u", &cmp->lin_u, 0);
        sv_buf_puts(b, "}");
        if (cmp->has_handover)
            sv_buf_printf(b, ", \"handover\": {\"mode\": \"%s\", \"psi\": %.6e, \"dpsi\": %.6e, \"u\": %.6e, "
                             "\"du\": %.6e}", cmp->handover_exact ? "exact" : "closed", cmp->handover[0],
                          cmp->handover[1], cmp->handover[2], cmp->handover[3]);
        sv_buf_puts(b, "}\n");
    } else if (f == SV_CMP_TSV) {
        sv_buf_puts(b, "# theta psi_num psi_ana psi_lin u_num u_ana u_lin\n");
        for (size_t j = 0; j < cmp->n; j++)
            sv_buf_printf(b, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", cmp->theta[j], cmp->num[j][0],
                          cmp->ana[j][0], cmp->lin[j][0], cmp->num[j][2], cmp->ana[j][2], cmp->lin[j][2]);
    } else {
        /* a reading other than the default is named (the default line stays as it was) */
        char reading[160] = "";
        size_t l = 0;
        if (cmp->model != SV_EOM_PAPER)
            l += (size_t)snprintf(reading + l, sizeof reading - l, ", model %s", sv_eom_kind_name(cmp->model));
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

void sv_results_frequencies(sv_buf *b, int json, const char *casefile, sv_eom_kind model, const sv_exact_linear *x,
                            const sv_linear *cf)
{
    const char *m = sv_eom_kind_name(model);
    if (json) {
        sv_buf_printf(b, "{\"case\": \"%s\", \"model\": \"%s\", \"psi_e\": %.17g, \"u_e\": %.17g, "
                         "\"omega_p\": %.17g, \"omega_v\": %.17g, \"closed_form\": ",
                      casefile, m, x->psi_e, x->u_e, x->omega_p, x->omega_v);
        if (cf)
            sv_buf_printf(b, "{\"psi0\": %.17g, \"omega_p\": %.17g, \"omega_v\": %.17g}}\n", cf->psi0, cf->omega_p,
                          cf->omega_v);
        else
            sv_buf_puts(b, "null}\n");
        return;
    }
    sv_buf_printf(b, "%s: after the slew, the %s equations linearised about their static equilibrium at alpha_f\n",
                  casefile, m);
    sv_buf_printf(b, "  equilibrium  psi = %.10f  u = %.10f\n", x->psi_e, x->u_e);
    sv_buf_printf(b, "  omega_p* = %.10f  omega_v* = %.10f\n", x->omega_p, x->omega_v);
    if (cf)
        sv_buf_printf(b, "  closed form (C* of (35)-(37) at psi0* = %.10f): omega_p* = %.10f  omega_v* = %.10f\n",
                      cf->psi0, cf->omega_p, cf->omega_v);
    else
        sv_buf_puts(b, "  closed form: none for this model (it keeps every term in u)\n");
}
