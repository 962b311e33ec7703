/* SPDX-License-Identifier: GPL-3.0-or-later */
/* design.c -- the quiet slew (see design.h). */
#include "design.h"
#include "validity.h"
#include "base/json.h"
#include "closed/improved.h"
#include "model/casekeys.h"
#include "model/physical.h"
#include "model/units.h"
#include "numerics/integrator.h"
#include <gsl/gsl_math.h>
#include <gsl/gsl_multifit.h>
#include <stdlib.h>
#include <string.h>

/* the case with the slew duration dtheta (the physical duration with it) */
static void with_duration(const sv_case *c, double dtheta, sv_case *out)
{
    *out = *c;
    out->dtheta = dtheta;
    out->dtheta_deg = dtheta * 180 / M_PI;
    if (c->phys.given) {
        sv_physical_derived d;
        sv_physical_derive(&c->phys, &d);
        out->phys.slew_s = dtheta / d.Omega;
    }
}

/* the amplitude of the vibration in u after the slew, measured on the
   consistent model's numerics (design.h) */
static int measure(const sv_case *cs, double w, double *amp, char *why, size_t n)
{
    enum { M = SV_DESIGN_WINDOW_POINTS, P = 5 };
    double theta[M + 1], y[(M + 1) * 4];
    double W = SV_DESIGN_WINDOW * 2 * M_PI / w;
    theta[0] = 0;
    for (int j = 0; j < M; j++)
        theta[j + 1] = cs->dtheta + W * (double)(j + 1) / M;
    sv_integ_opts io = {.stepper = NULL, .tol = SV_DESIGN_TOL, .model = SV_EOM_CONSISTENT, .modes = 1};
    sv_integ_stats st;
    sv_error e;
    if (sv_integrate_modes(cs, &io, theta, M + 1, y, &st, &e)) {
        snprintf(why, n, "numerics: %.150s", e.msg);
        return -1;
    }
    gsl_matrix *X = gsl_matrix_alloc(M, P);
    gsl_vector *yv = gsl_vector_alloc(M), *cf = gsl_vector_alloc(P);
    gsl_matrix *cov = gsl_matrix_alloc(P, P);
    gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(M, P);
    int rc = 0;
    if (!X || !yv || !cf || !cov || !ws) {
        snprintf(why, n, "numerics: out of memory for the fit");
        rc = -1;
    } else {
        for (int j = 0; j < M; j++) {
            double t = theta[j + 1] - cs->dtheta, s = t / W; /* s in (0, 1]: a well-conditioned polynomial */
            gsl_matrix_set(X, j, 0, 1);
            gsl_matrix_set(X, j, 1, s);
            gsl_matrix_set(X, j, 2, s * s);
            gsl_matrix_set(X, j, 3, sin(w * t));
            gsl_matrix_set(X, j, 4, cos(w * t));
            gsl_vector_set(yv, j, y[(j + 1) * 4 + 2]);
        }
        double chi2;
        gsl_multifit_linear(X, yv, cf, cov, &chi2, ws);
        *amp = hypot(gsl_vector_get(cf, 3), gsl_vector_get(cf, 4));
        if (!gsl_finite(*amp)) {
            snprintf(why, n, "numerics: the fit of u after the slew is not finite");
            rc = -1;
        }
    }
    gsl_matrix_free(X);
    gsl_vector_free(yv);
    gsl_vector_free(cf);
    gsl_matrix_free(cov);
    gsl_multifit_linear_free(ws);
    return rc;
}

/* one row: the closed form at dtheta (and the numerics when asked); s is
   the caller's buffer; warn (or NULL) gets the closed form's warnings */
static int eval_row(const sv_case *c, double dtheta, int numerics, sv_solution *s, sv_design_row *r,
                    sv_design_result *warn)
{
    memset(r, 0, sizeof *r);
    r->dtheta = dtheta;
    sv_case cs;
    with_duration(c, dtheta, &cs);
    sv_solve_opts so = {.state = SV_STATE_VELOCITY, .model = SV_EOM_DERIVED, .form = SV_FORM_IMPROVED};
    sv_error e;
    if (sv_solve_form(&cs, &so, s, &e)) {
        snprintf(r->why, sizeof r->why, "no closed form: %.150s", e.msg);
        return 0;
    }
    r->ok = 1;
    const sv_after *A = &s->a;
    r->tip = A->A_v;
    r->omega_v = A->lin.omega_v + A->dgamma_v;
    double pmax = fabs(A->lin.psi0 + A->A13) + A->A_p + fabs(A->lin.alpha_p) * A->A_v;
    for (int j = 0; j < SV_DESIGN_SLEW_SAMPLES; j++) {
        double y[4];
        sv_closed_form(s, dtheta * j / (SV_DESIGN_SLEW_SAMPLES - 1), y);
        if (fabs(y[0]) > pmax)
            pmax = fabs(y[0]);
    }
    r->pitch = pmax;
    if (!gsl_finite(r->tip) || !gsl_finite(r->pitch) || !(r->omega_v > 0)) {
        r->ok = 0;
        snprintf(r->why, sizeof r->why, "no closed form: its amplitude or frequency is not finite");
        return 0;
    }
    if (warn) {
        char w[8][256];
        int nw = sv_validity_warnings_on(s, SV_EOM_DERIVED, w, 8);
        for (int i = 0; i < nw && warn->nwarn < SV_DESIGN_MAXWARN; i++)
            snprintf(warn->warn[warn->nwarn++], sizeof warn->warn[0], "%.255s", w[i]);
    }
    if (numerics) {
        if (measure(&cs, r->omega_v, &r->tip_num, r->why, sizeof r->why) == 0)
            r->num_ok = 1;
    }
    return 0;
}

static int meets(const sv_design_opts *o, const sv_design_row *r)
{
    return r->ok && r->tip <= o->tip_max && (!(o->pitch_max > 0) || r->pitch <= o->pitch_max);
}

/* The bottom of a notch of the tip amplitude in [a, b] (a local minimum of
   the scan inside), by golden section: 1 and *x, *row when it meets the
   bounds, else 0. */
static int notch_bottom(const sv_case *c, const sv_design_opts *o, sv_solution *s, double a, double b, double *x,
                        sv_design_row *row)
{
    const double g = (sqrt(5.0) - 1) / 2;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    sv_design_row r1, r2;
    eval_row(c, x1, 0, s, &r1, NULL);
    eval_row(c, x2, 0, s, &r2, NULL);
    for (int k = 0; k < SV_DESIGN_GOLDEN && r1.ok && r2.ok; k++) {
        if (meets(o, &r1) || meets(o, &r2))
            break;
        if (r1.tip <= r2.tip) {
            b = x2, x2 = x1, r2 = r1;
            x1 = b - g * (b - a);
            eval_row(c, x1, 0, s, &r1, NULL);
        } else {
            a = x1, x1 = x2, r1 = r2;
            x2 = a + g * (b - a);
            eval_row(c, x2, 0, s, &r2, NULL);
        }
    }
    int m1 = meets(o, &r1), m2 = meets(o, &r2);
    if (!m1 && !m2)
        return 0;
    *x = m1 ? x1 : x2; /* the earlier one that meets */
    *row = m1 ? r1 : r2;
    return 1;
}

static void warnf(sv_design_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void warnf(sv_design_result *r, const char *fmt, ...)
{
    if (r->nwarn >= SV_DESIGN_MAXWARN)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->warn[r->nwarn++], sizeof r->warn[0], fmt, ap);
    va_end(ap);
}

int sv_design(const sv_case *c, const sv_design_opts *o, sv_design_result *r, sv_error *err)
{
    memset(r, 0, sizeof *r);
    int n = o->points;
    sv_solution *s = malloc(sizeof *s);
    r->rows = calloc((size_t)n, sizeof *r->rows);
    if (!s || !r->rows) {
        free(s);
        free(r->rows);
        r->rows = NULL;
        return sv_fail(err, NULL, 0, "design", "out of memory for %d scan rows", n);
    }
    r->nrows = n;
    int best = -1, built = 0;
    for (int i = 0; i < n; i++) {
        double x = i + 1 < n ? o->from + (o->to - o->from) * i / (n - 1) : o->to;
        eval_row(c, x, o->numerics, s, &r->rows[i], NULL);
        built += r->rows[i].ok;
        if (r->rows[i].ok && (best < 0 || r->rows[i].tip < r->rows[best].tip))
            best = i;
    }
    if (!built) {
        char why[200];
        snprintf(why, sizeof why, "%s", r->rows[0].why);
        free(s);
        sv_design_free(r);
        return sv_fail(err, NULL, 0, "design", "no closed form at any duration of the range (%s)", why);
    }
    /* the first duration that meets the bounds: a row that meets them (its
       boundary with the row before), or, before it, a notch of the residual
       vibration between rows (a local minimum of the rows refined by golden
       section) whose bottom meets them */
    double x = r->rows[best].dtheta;
    int found = 0;
    for (int i = 0; i < n && !found; i++) {
        const sv_design_row *q = &r->rows[i];
        double lo, hi;
        if (meets(o, q)) {
            found = 1;
            if (i == 0 || !r->rows[i - 1].ok) {
                x = q->dtheta;
                break;
            }
            lo = r->rows[i - 1].dtheta, hi = q->dtheta;
        } else if (i > 0 && i + 1 < n && q->ok && r->rows[i - 1].ok && r->rows[i + 1].ok &&
                   q->tip < r->rows[i - 1].tip && q->tip <= r->rows[i + 1].tip) {
            double m;
            sv_design_row mr;
            if (!notch_bottom(c, o, s, r->rows[i - 1].dtheta, r->rows[i + 1].dtheta, &m, &mr))
                continue;
            found = 1;
            lo = r->rows[i - 1].dtheta, hi = m;
        } else {
            continue;
        }
        for (int k = 0; k < SV_DESIGN_BISECT && hi - lo > 1e-15 * hi; k++) {
            double mid = 0.5 * (lo + hi);
            sv_design_row m;
            eval_row(c, mid, 0, s, &m, NULL);
            if (meets(o, &m))
                hi = mid;
            else
                lo = mid;
        }
        x = hi;
    }
    r->found = found;
    r->robust = -1;
    for (int i = n - 1; i >= 0 && meets(o, &r->rows[i]); i--)
        r->robust = i;
    eval_row(c, x, 1, s, &r->answer, r);
    free(s);
    const sv_design_row *a = &r->answer;
    if (!a->num_ok) {
        warnf(r, "the consistent model's numerics did not confirm the answer (%s)", a->why);
    } else {
        if (r->found && a->tip_num > o->tip_max * (1 + SV_DESIGN_AGREE))
            warnf(r, "the consistent model's numerics measure a tip amplitude of %.3g (in u), over the bound %.3g: "
                  "the closed form's answer does not hold there", a->tip_num, o->tip_max);
        double scale = GSL_MAX(a->tip, o->tip_max);
        if (fabs(a->tip_num - a->tip) > SV_DESIGN_AGREE * scale)
            warnf(r, "the numerics (%.3g) and the closed form (%.3g) differ by %.2g of the larger of the amplitude and "
                  "the bound (over %.2g): the closed form is not trustworthy here", a->tip_num, a->tip,
                  fabs(a->tip_num - a->tip) / scale, SV_DESIGN_AGREE);
    }
    double step = n > 1 ? (o->to - o->from) / (n - 1) : 0;
    double period = 2 * M_PI / a->omega_v;
    if (step > period / 4) {
        long need = (long)ceil((o->to - o->from) / (period / 4)) + 1;
        char ss[32] = "", ps[32] = ""; /* a [physical] case: the same in s (units.h) */
        sv_out_scale k;
        if (sv_physical_scale(c, &k)) {
            snprintf(ss, sizeof ss, " (%.3g s)", sv_out(&k, SV_OUT_S, step));
            snprintf(ps, sizeof ps, " = %.3g s", sv_out(&k, SV_OUT_S, period));
        }
        warnf(r, "the scan steps %.3g rad of theta%s, over a quarter of the vibration period (%.3g%s): it may step over "
              "the lobes of the residual vibration; --points %ld resolves them", step, ss, period, ps, need);
    }
    return 0;
}

void sv_design_free(sv_design_result *r)
{
    free(r->rows);
    r->rows = NULL;
    r->nrows = 0;
}

/* ---- units of the outputs ---- */

typedef struct {
    int phys;
    double l, Omega; /* tip per u (m), orbit rate (rad/s) */
} units;

static units units_of(const sv_case *c)
{
    units u = {0, 1, 1};
    if (c->phys.given) {
        sv_physical_derived d;
        sv_physical_derive(&c->phys, &d);
        u.phys = 1;
        u.l = d.tip_per_u;
        u.Omega = d.Omega;
    }
    return u;
}

static void json_row(sv_buf *b, const units *u, const sv_design_row *r, const char *ind)
{
    sv_buf_printf(b, "%s\"delta_theta\": ", ind);
    sv_json_num(b, r->dtheta, "%.10g", r->dtheta);
    if (u->phys) {
        sv_buf_puts(b, ", \"duration_s\": ");
        sv_json_num(b, r->dtheta / u->Omega, "%.10g", r->dtheta / u->Omega);
    }
    sv_buf_puts(b, ", \"tip_amplitude\": ");
    if (r->ok)
        sv_json_num(b, r->tip * u->l, "%.6e", r->tip * u->l);
    else
        sv_buf_puts(b, "null");
    sv_buf_puts(b, ", \"tip_amplitude_numerics\": ");
    if (r->num_ok)
        sv_json_num(b, r->tip_num * u->l, "%.6e", r->tip_num * u->l);
    else
        sv_buf_puts(b, "null");
    sv_buf_puts(b, ", \"pitch_excursion\": ");
    double p = u->phys ? r->pitch * 180 / M_PI : r->pitch;
    if (r->ok)
        sv_json_num(b, p, "%.6g", p);
    else
        sv_buf_puts(b, "null");
    if (!r->ok || (r->why[0] && !r->num_ok)) {
        sv_buf_puts(b, ", \"error\": ");
        sv_json_str(b, r->why);
    }
}

/* design's JSON (keys of sv_design_print's contract) */
static void design_json(sv_buf *b, const char *name, const sv_case *c, const sv_design_opts *o, const sv_design_result *r)
{
    units u = units_of(c);
    const char *tu = u.phys ? "m" : "u", *pu = u.phys ? "deg" : "rad";
    double pf = u.phys ? 180 / M_PI : 1;
    const sv_design_row *a = &r->answer;
    sv_buf_puts(b, "{\n  \"case\": ");
    sv_json_str(b, name);
    sv_buf_puts(b, ",\n  \"units\": ");
    sv_buf_puts(b, "{");
    sv_json_kstr(b, "tip_amplitude", tu);
    sv_buf_puts(b, ", ");
    sv_json_kstr(b, "pitch_excursion", pu);
    sv_buf_puts(b, ", ");
    sv_json_kstr(b, "delta_theta", "rad");
    if (u.phys) {
        sv_buf_puts(b, ", ");
        sv_json_kstr(b, "duration_s", "s");
    }
    sv_buf_puts(b, "},\n");
    sv_buf_puts(b, "  \"closed_form\": \"--model derived --form improved\", \"numerics\": \"--model consistent\",\n");
    sv_buf_puts(b, "  \"tip_max\": ");
    sv_json_num(b, o->tip_max * u.l, "%.6g", o->tip_max * u.l);
    sv_buf_puts(b, ", \"pitch_max\": ");
    if (o->pitch_max > 0)
        sv_json_num(b, o->pitch_max * pf, "%.6g", o->pitch_max * pf);
    else
        sv_buf_puts(b, "null");
    sv_buf_printf(b, ",\n  \"found\": %s,\n", r->found ? "true" : "false");
    json_row(b, &u, a, "  ");
    sv_buf_puts(b, ",\n  \"robust\": ");
    if (r->robust >= 0) {
        double x = r->rows[r->robust].dtheta;
        sv_buf_puts(b, "{\"delta_theta\": ");
        sv_json_num(b, x, "%.10g", x);
        if (u.phys) {
            sv_buf_puts(b, ", \"duration_s\": ");
            sv_json_num(b, x / u.Omega, "%.10g", x / u.Omega);
        }
        sv_buf_puts(b, "}");
    } else {
        sv_buf_puts(b, "null");
    }
    sv_buf_puts(b, ",\n  \"warnings\": [");
    for (int i = 0; i < r->nwarn; i++) {
        sv_buf_puts(b, i ? ", " : "");
        sv_json_str(b, r->warn[i]);
    }
    sv_buf_puts(b, "],\n  \"scan\": [\n");
    for (int i = 0; i < r->nrows; i++) {
        sv_buf_puts(b, "    {");
        json_row(b, &u, &r->rows[i], "");
        sv_buf_puts(b, i + 1 < r->nrows ? "},\n" : "}\n");
    }
    sv_buf_puts(b, "  ]\n}\n");
}

/* the text's header and its scan, a row per duration */
static void design_text_scan(sv_buf *b, const char *name, const sv_case *c, const sv_design_opts *o, const sv_design_result *r)
{
    units u = units_of(c);
    const char *tu = u.phys ? "m" : "u", *pu = u.phys ? "deg" : "rad";
    double pf = u.phys ? 180 / M_PI : 1;
    sv_buf_printf(b, "%s: %s\n", name, c->title[0] ? c->title : name);
    sv_buf_printf(b, "design: the shortest slew of Delta alpha = %.6g deg whose after-slew tip amplitude stays at most "
                  "%.6g %s%s", c->dalpha_deg, o->tip_max * u.l, tu, o->pitch_max > 0 ? "" : "\n");
    if (o->pitch_max > 0)
        sv_buf_printf(b, " and pitch excursion at most %.6g %s\n", o->pitch_max * pf, pu);
    sv_buf_puts(b, "  closed form: --model derived --form improved; numerics: --model consistent\n");
    sv_buf_printf(b, "# %s%-15s %-15s %-15s %-12s\n", u.phys ? "duration_s      " : "", "delta_theta", u.phys ? "tip_m" : "tip_u",
                  u.phys ? "tip_numerics_m" : "tip_numerics_u", u.phys ? "pitch_deg" : "pitch_rad");
    for (int i = 0; i < r->nrows; i++) {
        const sv_design_row *q = &r->rows[i];
        if (u.phys)
            sv_buf_printf(b, "  %-15.6g ", q->dtheta / u.Omega);
        else
            sv_buf_puts(b, "  ");
        sv_buf_printf(b, "%-15.8g ", q->dtheta);
        if (!q->ok) {
            sv_buf_printf(b, "%s\n", q->why);
            continue;
        }
        sv_buf_printf(b, "%-15.6e ", q->tip * u.l);
        if (q->num_ok)
            sv_buf_printf(b, "%-15.6e ", q->tip_num * u.l);
        else
            sv_buf_printf(b, "%-15s ", "-");
        sv_buf_printf(b, "%-12.6g\n", q->pitch * pf);
    }
}

/* the text's answer: the duration, its amplitudes, where the bounds hold */
static void design_text_answer(sv_buf *b, const sv_case *c, const sv_design_result *r)
{
    units u = units_of(c);
    const char *tu = u.phys ? "m" : "u", *pu = u.phys ? "deg" : "rad";
    double pf = u.phys ? 180 / M_PI : 1;
    const sv_design_row *a = &r->answer;
    char dur[64];
    if (u.phys)
        snprintf(dur, sizeof dur, "%.6g s (Delta theta = %.8g rad)", a->dtheta / u.Omega, a->dtheta);
    else
        snprintf(dur, sizeof dur, "Delta theta = %.8g rad", a->dtheta);
    if (r->found)
    {
        char num[64] = "not measured";
        if (a->num_ok)
            snprintf(num, sizeof num, "%.4g %s", a->tip_num * u.l, tu);
        sv_buf_printf(b, "answer: %s; tip amplitude %.4g %s (the consistent model's numerics: %s), pitch excursion "
                      "%.4g %s\n", dur, a->tip * u.l, tu, num, a->pitch * pf, pu);
    }
    if (r->found && r->robust >= 0) {
        double x = r->rows[r->robust].dtheta;
        if (u.phys)
            sv_buf_printf(b, "every scanned duration from %.6g s on meets the bounds (the answer above may sit in a notch "
                          "of the residual vibration, lost to a small error in the frequency)\n", x / u.Omega);
        else
            sv_buf_printf(b, "every scanned duration from Delta theta = %.8g rad on meets the bounds (the answer above may "
                          "sit in a notch of the residual vibration, lost to a small error in the frequency)\n", x);
    } else if (r->found) {
        sv_buf_puts(b, "the longest scanned duration does not meet the bounds: the answer sits in a notch of the residual "
                    "vibration\n");
    }
    if (!r->found)
        sv_buf_printf(b, "answer: no duration in the range keeps the bounds; the smallest tip amplitude is %.4g %s at %s, "
                      "pitch excursion %.4g %s\n", a->tip * u.l, tu, dur, a->pitch * pf, pu);
}

void sv_design_print(sv_buf *b, const char *name, const sv_case *c, const sv_design_opts *o,
                     const sv_design_result *r, int json)
{
    if (json) {
        design_json(b, name, c, o, r);
        return;
    }
    design_text_scan(b, name, c, o, r);
    design_text_answer(b, c, r);
}

int sv_design_value(const sv_case *c, char kind, const char *text, double *out, char *why, size_t n)
{
    double x;
    const char *end;
    if (sv_number_scan_why(text, &x, &end, why, n))
        return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    units u = units_of(c);
    if (kind == 't') {
        double m = x;
        if (*end && (!u.phys || sv_unit_convert(SV_UNIT_M, end, x, &m)))
            return snprintf(why, n, "'%s': unknown unit '%s' (%s)", text, end,
                            u.phys ? "expected m, km or mm" : "a tip amplitude in u, the unit of the case: a bare number"), -1;
        *out = m / u.l;
        if (!(*out > 0) || !gsl_finite(*out))
            return snprintf(why, n, "'%s' is not a positive tip amplitude", text), -1;
        return 0;
    }
    if (kind == 'p') {
        if (strcmp(end, "deg") == 0)
            x *= M_PI / 180;
        else if (strcmp(end, "rad") != 0)
            return snprintf(why, n, "'%s': give the angle with its unit, deg or rad", text), -1;
        if (!(x > 0))
            return snprintf(why, n, "'%s' is not a positive angle", text), -1;
        *out = x;
        return 0;
    }
    double t;
    if (strcmp(end, "deg") == 0)
        x *= M_PI / 180;
    else if (strcmp(end, "rad") == 0 || (!*end && !u.phys))
        ;
    else if (u.phys && (!*end || sv_duration_unit(end, x, &t) == 0))
        x = (*end ? t : x) * u.Omega;
    else
        return snprintf(why, n, "'%s': unknown unit '%s' (expected %s)", text, end,
                        u.phys ? "s, min, h, or deg, rad of orbit" : "deg or rad of orbit (a duration needs a [physical] case)"), -1;
    if (!(x > 0) || !(x <= 2 * M_PI))
        return snprintf(why, n, "'%s' is not a slew duration in (0, one orbit]", text), -1;
    *out = x;
    return 0;
}
