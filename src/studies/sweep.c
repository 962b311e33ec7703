/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* sweep.c -- parameter grids (see sweep.h). */
#include "sweep.h"
#include "model/model.h"
#include "closed/butenin.h"
#include "model/caseini.h"
#include "model/casekeys.h"
#include "model/physical.h"
#include "model/units.h"
#include "base/json.h"
#include "compare.h"
#include "model/randcase.h"
#include "closed/improved.h"
#include "validity.h"
#include <errno.h>
#include <gsl/gsl_math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "NUMBER[deg|rad]"; a [physical] key (phys >= 0): NUMBER[UNIT] in its
   units (units.h), converted to the stored one; delta_theta also NUMBER s|min|h
   (*is_deg = 2: seconds) */
static int parse_val(const char *s, const char *end, int angle, double *v, int *is_deg, const char *spec, sv_error *err,
                     int phys)
{
    char buf[64];
    size_t n = (size_t)(end - s);
    if (n == 0 || n >= sizeof buf)
        return sv_fail(err, NULL, 0, "--vary", "'%s': empty or too long value", spec);
    memcpy(buf, s, n);
    buf[n] = '\0';
    /* the number syntax of case files */
    double x;
    const char *e;
    char why[200];
    if (sv_number_scan_why(buf, &x, &e, why, sizeof why))
        return sv_fail(err, NULL, 0, "--vary", "'%s': %s", spec, why);
    while (*e == ' ' || *e == '\t')
        e++;
    if (phys >= 0) {
        const sv_case_key *pk = &sv_physical_keys[phys];
        char words[64];
        sv_unit_words(pk->unit, words, sizeof words);
        if (*e && sv_unit_convert(pk->unit, e, x, &x))
            return sv_fail(err, NULL, 0, "--vary", "'%s': unknown unit '%s' for %s (expected %s)", spec, e, pk->name, words);
    } else if (angle) {
        if (strcmp(e, "deg") == 0) *is_deg = 1;
        else if (strcmp(e, "rad") == 0) *is_deg = 0;
        else if (sv_duration_unit(e, x, &x) == 0) *is_deg = 2;
        else return sv_fail(err, NULL, 0, "--vary", "'%s': an angle needs the unit deg or rad ('%s'; a slew duration of a "
                            "[physical] case: s, min or h)", spec, buf);
    } else if (*e) {
        return sv_fail(err, NULL, 0, "--vary", "'%s': unexpected text '%s' after the number", spec, e);
    }
    *v = x;
    return 0;
}

int sv_vary_parse(const char *spec, sv_vary *v, sv_error *err)
{
    memset(v, 0, sizeof *v);
    const char *eq = strchr(spec, '=');
    if (!eq || eq == spec || (size_t)(eq - spec) >= sizeof v->key)
        return sv_fail(err, NULL, 0, "--vary", "'%s' is not KEY=FROM:TO:N", spec);
    memcpy(v->key, spec, (size_t)(eq - spec));
    const sv_case_key *k = sv_case_key_find(v->key);
    v->phys = -1; /* a [physical] key of that name (J01-J03: either; sv_sweep settles it by the case) */
    for (int i = 0; i < SV_NPHYSKEYS; i++)
        if (strcmp(sv_physical_keys[i].name, v->key) == 0)
            v->phys = i;
    if (!k && v->phys == -1) {
        char keys[400] = "";
        for (int i = 0; i < SV_NCASEKEYS; i++) {
            size_t l = strlen(keys);
            snprintf(keys + l, sizeof keys - l, "%s%s", i ? ", " : "", sv_case_keys[i].name);
        }
        return sv_fail(err, NULL, 0, "--vary", "unknown key '%s' (a case-file key: %s)", v->key, keys);
    }
    v->angle = k && k->unit == SV_UNIT_ANGLE;
    const char *c1 = strchr(eq + 1, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2 || strchr(c2 + 1, ':'))
        return sv_fail(err, NULL, 0, "--vary", "'%s' is not KEY=FROM:TO:N", spec);
    int d1 = 0, d2 = 0;
    int pk = v->phys >= 0 && !k ? v->phys : -1; /* J01-J03: bare numbers, either reading */
    if (parse_val(eq + 1, c1, v->angle, &v->from, &d1, spec, err, pk) ||
        parse_val(c1 + 1, c2, v->angle, &v->to, &d2, spec, err, pk))
        return -1;
    if ((d1 == 2) != (d2 == 2))
        return sv_fail(err, NULL, 0, "--vary", "'%s': FROM and TO must have the same unit", spec);
    v->seconds = d1 == 2;
    if (v->seconds)
        d1 = d2 = 0;
    if (v->angle && d1 != d2)
        return sv_fail(err, NULL, 0, "--vary", "'%s': FROM and TO must have the same unit", spec);
    v->is_deg = d1;
    char *e;
    errno = 0;
    long n = strtol(c2 + 1, &e, 10);
    if (e == c2 + 1 || *e || errno || n < 1 || n > 10000)
        return sv_fail(err, NULL, 0, "--vary", "'%s': N must be an integer from 1 to 10000", spec);
    if (n == 1 && v->from != v->to) /* else TO was silently dropped */
        return sv_fail(err, NULL, 0, "--vary", "'%s': N = 1 is the one value FROM; give TO = FROM, or N >= 2", spec);
    v->n = n;
    return 0;
}

int sv_case_set(sv_case *c, const char *key, double x, int is_deg, sv_radians_mode mode, sv_error *err)
{
    const sv_case_key *k = sv_case_key_find(key);
    if (!k)
        return sv_fail(err, NULL, 0, key, "not a case value");
    sv_case_key_set(c, k, x, is_deg, mode);
    return 0;
}

typedef struct {
    double psi_max, psi_rel, u_max, u_rel;
    double psi_max_deg, tip_max_m; /* units out (sweep.h) */
    int coarse; /* the given --points is below sv_compare_points */
    int capped; /* the self-chosen count was cut to SV_COMPARE_MAX_POINTS */
    int fallback;    /* --form improved: the slow form not built, the paper form's numbers (improved.h) */
    int torus_first; /* --form improved: the torus did not converge, the first-order after-slew rates */
    int bad, nwarn; /* --random: error > SV_BAD_FRACTION of the response; warnings */
    char codes[160];
    char status[96];
} point_result;

typedef struct {
    const sv_case *base;
    sv_radians_mode mode;
    sv_form form;
    sv_eom_kind model, closed_model;
    const sv_vary *v;
    int nv;
    long points; /* --points, or 0: sv_compare_points with SV_SWEEP_POINTS at least */
    long random; /* --random N: N random spacecraft instead of the grid */
    int units_out; /* the grid's rows in physical units too (sweep.h) */
    double end;  /* --to (0: the default span) */
    unsigned long seed;
    long total, next, done;
    point_result *res;
    int progress;
    pthread_mutex_t lock;
} sweep_ctx;

static double grid_value(const sv_vary *v, long i)
{
    return v->n == 1 ? v->from : v->from + (v->to - v->from) * (double)i / (double)(v->n - 1);
}

/* the points of one comparison to end (see compare.h) */
static long points_for(const sweep_ctx *x, const sv_solution *s, double end, point_result *r)
{
    long need = sv_compare_points(s, end, 2);
    if (x->random && need > SV_RANDOM_MAX_POINTS)
        need = SV_RANDOM_MAX_POINTS; /* a closed form that fast is warned about (large-term, residual) */
    if (!x->points) {
        r->capped = need > SV_COMPARE_MAX_POINTS; /* the --vary grid: counted, warned by the CLI (compare.h) */
        if (r->capped)
            need = SV_COMPARE_MAX_POINTS;
        return need > SV_SWEEP_POINTS ? need : SV_SWEEP_POINTS;
    }
    r->coarse = x->points < need;
    return x->points;
}

/* the case of point idx: the grid values set into the base case, or random
   spacecraft idx.  A [physical] case: its physical keys and the slew
   duration in s set into its [physical] values, the nondimensional set
   derived again (physical.h), Delta theta = Omega t with the slew's duration
   in s held (a new altitude changes Omega, not the seconds); 0, or -1 with
   the status "physical:KEY" when the values are not physical. */
static int point_case(const sweep_ctx *x, long idx, sv_case *c, char *status, size_t n)
{
    if (x->random) {
        sv_random_case(x->seed, idx, x->mode, c);
        c->consts = x->base->consts; /* --constants (not in the file) applies too */
        return 0;
    }
    *c = *x->base;
    sv_error e;
    long rest = idx, ii[2] = {0, 0};
    for (int k = x->nv - 1; k >= 0; k--) {
        ii[k] = rest % x->v[k].n;
        rest /= x->v[k].n;
    }
    int phys = x->base->phys.given, changed = 0;
    sv_physical p = x->base->phys;
    double slew_s = p.slew_s;
    for (int k = 0; k < x->nv && phys; k++) {
        double g = grid_value(&x->v[k], ii[k]);
        if (x->v[k].phys >= 0) {
            *(double *)((char *)&p + sv_physical_keys[x->v[k].phys].field) = g;
            if (x->v[k].phys == SV_PHYS_EI)
                p.f1_given = 0;
            else if (x->v[k].phys == SV_PHYS_F1)
                p.f1_given = 1;
            changed = 1;
        } else if (x->v[k].seconds) {
            slew_s = g;
            changed = 1;
        }
    }
    if (changed) {
        sv_physical_derived d;
        const char *key;
        char why[300];
        if (sv_physical_to_case(&p, c, &d, &key, why, sizeof why)) {
            snprintf(status, n, "physical:%s", key);
            return -1;
        }
        c->dtheta = d.Omega * slew_s;
        c->dtheta_deg = c->dtheta * 180 / M_PI;
        c->phys.slew_s = slew_s;
    }
    for (int k = 0; k < x->nv; k++)
        if (!(phys && (x->v[k].phys >= 0 || x->v[k].seconds)))
            sv_case_set(c, x->v[k].key, grid_value(&x->v[k], ii[k]), x->v[k].is_deg, x->mode, &e);
    return 0;
}

/* --random: the warnings of the closed form, their codes, and whether the
   closed form is bad (the measured rule, validity.h) */
static void judge(const sv_solution *s, sv_eom_kind eqs, double end, const sv_comparison *cmp, point_result *r)
{
    sv_warning w[SV_MAXWARN];
    int n = sv_validity_check_span(s, eqs, end, w, SV_MAXWARN); /* the equations of the numerics, the span compared */
    /* warned: by a rule about the closed form's accuracy; "torus" is a
       notice of which rates (52) takes (issue 26.6), listed and counted in
       the "# form improved" line but not a flag: over one orbit (seed 1) 97
       bad and 79 good slow forms had it, no sign of a bad one (validity.h) */
    r->nwarn = 0;
    for (int i = 0; i < n; i++)
        r->nwarn += strcmp(w[i].code, "torus") != 0;
    r->bad = sv_closed_form_bad(cmp);
    size_t len = 0;
    r->codes[0] = '\0';
    for (int i = 0; i < n && len + 24 < sizeof r->codes; i++)
        len += (size_t)snprintf(r->codes + len, sizeof r->codes - len, "%s%s", i ? "," : "", w[i].code);
    if (!n)
        strcpy(r->codes, "-");
}

int sv_sweep_verdict_clear(const sv_comparison *cmp)
{
    return sv_closed_form_bad_by(cmp, SV_BAD_FRACTION * SV_RANDOM_MARGIN) ||
           !sv_closed_form_bad_by(cmp, SV_BAD_FRACTION / SV_RANDOM_MARGIN);
}

/* the comparison of one point; a random spacecraft that needs more than
   SV_RANDOM_FIRST_POINTS samples is first compared on that many (sweep.h);
   an unclear verdict or a failure there: on the full count */
static int compare_point(const sweep_ctx *x, const sv_solution *s, const sv_integ_opts *io, double end,
                         point_result *r, sv_comparison *cmp, sv_error *e)
{
    const long n = points_for(x, s, end, r);
    const int keep = x->random ? SV_COMPARE_NO_LINEAR : 0;
    if (x->random && !x->points && n > SV_RANDOM_FIRST_POINTS &&
        sv_compare(s, io, end, SV_RANDOM_FIRST_POINTS, keep, cmp, e) == 0 && sv_sweep_verdict_clear(cmp))
        return 0;
    return sv_compare(s, io, end, (size_t)n, keep, cmp, e);
}

static void one_point(const sweep_ctx *x, long idx, point_result *r)
{
    sv_case c;
    sv_error e;
    strcpy(r->status, "ok");
    if (point_case(x, idx, &c, r->status, sizeof r->status))
        return;
    if (sv_case_validate("point", &c, &e)) {
        snprintf(r->status, sizeof r->status, "out-of-range");
        return;
    }
    sv_solution *s = malloc(sizeof *s);
    if (!s) {
        strcpy(r->status, "out-of-memory");
        return;
    }
    sv_comparison cmp;
    /* a random spacecraft is compared over the slew and 1/12 orbit after it */
    double end = x->end > 0 ? x->end : x->random ? c.dtheta + M_PI / 6 : M_PI / 6;
    /* --model full: the derived closed form against the full numerics */
    sv_integ_opts io = {.stepper = "rk8pd", .tol = SV_DEFAULT_TOL, .max_steps = x->random ? SV_RANDOM_MAX_STEPS : 0,
                        .model = x->model};
    sv_solve_opts so = {.state = SV_STATE_VELOCITY, .form = x->form,
                        .model = x->closed_model};
    int solved = sv_solve_form(&c, &so, s, &e) == 0;
    if (solved && x->form == SV_FORM_IMPROVED) {
        r->fallback = s->sf.off[0] != '\0';
        r->torus_first = s->sf.on && !s->sf.torus_ok;
    }
    if (!solved) {
        /* the quantity named in the message, without spaces */
        char q[64] = "degenerate";
        sscanf(e.msg, "%63[^:]", q);
        for (char *p = q; *p; p++)
            if (*p == ' ') *p = '_';
        snprintf(r->status, sizeof r->status, "degenerate:%s", q);
    } else if (compare_point(x, s, &io, end, r, &cmp, &e)) {
        strcpy(r->status, "integrator-failed");
    } else {
        r->psi_max = cmp.psi.max;
        r->psi_rel = cmp.psi.relative;
        r->u_max = cmp.u.max;
        r->u_rel = cmp.u.relative;
        sv_out_scale k;
        if (x->units_out && sv_physical_scale(&c, &k)) { /* the point's own Omega and l (units.h) */
            r->psi_max_deg = sv_out(&k, SV_OUT_DEG, r->psi_max);
            r->tip_max_m = sv_out(&k, SV_OUT_M, r->u_max);
        }
        if (!gsl_finite(r->psi_max) || !gsl_finite(r->u_max) || !gsl_finite(r->psi_rel) || !gsl_finite(r->u_rel) ||
            !gsl_finite(r->psi_max_deg) || !gsl_finite(r->tip_max_m))
            strcpy(r->status, "non-finite");
        else if (x->random)
            judge(s, x->model, end, &cmp, r);
    }
    free(s);
}

static void *worker(void *p)
{
    sweep_ctx *x = p;
    for (;;) {
        pthread_mutex_lock(&x->lock);
        long idx = x->next++;
        pthread_mutex_unlock(&x->lock);
        if (idx >= x->total)
            break;
        one_point(x, idx, &x->res[idx]);
        pthread_mutex_lock(&x->lock);
        x->done++;
        if (x->progress && (x->done % 10 == 0 || x->done == x->total))
            fprintf(stderr, "\rsweep: %ld/%ld points", x->done, x->total);
        pthread_mutex_unlock(&x->lock);
    }
    return NULL;
}

/* the rows of --random and its summary line */
static void random_rows(const sweep_ctx *x, sv_buf *out)
{
    /* --points given: named here and in the summary (issue 26.15), the
       sample count of every comparison instead of the automatic one */
    char pts[48] = "";
    if (x->points)
        snprintf(pts, sizeof pts, " --points %ld", x->points);
    char to[48] = "delta_theta + pi/6";
    if (x->end > 0)
        snprintf(to, sizeof to, "%.10g (--to)", x->end);
    sv_buf_printf(out, "# sweep --random %ld --seed %lu%s: random spacecraft (randcase.h), the closed form against the "
                       "numerics from 0 to %s; bad: error above %g of the response (validity.h)\n",
                  x->random, x->seed, pts, to, SV_BAD_FRACTION);
    sv_buf_puts(out, "# index");
    for (int k = 0; k < SV_NCASEKEYS; k++)
        sv_buf_printf(out, " %s%s", sv_case_keys[k].name, sv_case_keys[k].unit == SV_UNIT_ANGLE ? "[rad]" : "");
    sv_buf_puts(out, " psi_rel u_rel bad warnings status\n");
    long nerr = 0, nint = 0, nbad = 0, nbadw = 0, ngood = 0, ngoodw = 0;
    for (long idx = 0; idx < x->total; idx++) {
        const point_result *r = &x->res[idx];
        sv_case c;
        char st[96];
        point_case(x, idx, &c, st, sizeof st);
        sv_buf_printf(out, "%ld", idx);
        for (int k = 0; k < SV_NCASEKEYS; k++)
            sv_buf_printf(out, "\t%.10g", sv_case_key_get(&c, &sv_case_keys[k]));
        if (strcmp(r->status, "ok") == 0) {
            sv_buf_printf(out, "\t%.6e\t%.6e\t%d\t%s\tok\n", r->psi_rel, r->u_rel, r->bad, r->codes);
            if (r->bad) {
                nbad++;
                nbadw += r->nwarn > 0;
            } else {
                ngood++;
                ngoodw += r->nwarn > 0;
            }
        } else {
            sv_buf_printf(out, "\t-\t-\t-\t-\t%s\n", r->status);
            if (strncmp(r->status, "degenerate", 10) == 0)
                nerr++;
            else
                nint++;
        }
    }
    /* a rate of nothing is not a rate: 0 bad (or good) closed forms say so */
    char catch[96], flags[96];
    if (nbad)
        snprintf(catch, sizeof catch, "%ld bad, %ld of them warned (catch %.2f%%)", nbad, nbadw,
                 100.0 * (double)nbadw / (double)nbad);
    else
        snprintf(catch, sizeof catch, "0 bad (no bad closed form, no catch rate)");
    if (ngood)
        snprintf(flags, sizeof flags, "%ld good, %ld of them warned (false flags %.2f%%)", ngood, ngoodw,
                 100.0 * (double)ngoodw / (double)ngood);
    else
        snprintf(flags, sizeof flags, "0 good (no good closed form, no false-flag rate)");
    char each[64] = "";
    if (x->points)
        snprintf(each, sizeof each, " (--points %ld each)", x->points);
    sv_buf_printf(out, "# summary: %ld spacecraft%s: %ld refused with an error, %ld not integrated, %ld compared: %s; %s\n",
                  x->total, each, nerr, nint, nbad + ngood, catch, flags);
}

/* a column's name: the key and its unit ([deg], [rad]; a [physical] key's
   stored unit, its spaces as '*'; [s] for a slew duration) */
static void column_name(const sv_vary *v, int phys_case, char *buf, size_t n)
{
    char unit[32] = "";
    if (v->seconds)
        snprintf(unit, sizeof unit, "[s]");
    else if (phys_case && v->phys >= 0) {
        snprintf(unit, sizeof unit, "[%s]", sv_unit_name(sv_physical_keys[v->phys].unit));
        for (char *q = unit; *q; q++)
            if (*q == ' ')
                *q = '*';
    } else if (v->angle)
        snprintf(unit, sizeof unit, "%s", v->is_deg ? "[deg]" : "[rad]");
    snprintf(buf, n, "%s%s", v->key, unit);
}

/* the grid's rows: TSV (as always), JSON or aligned text */
static void grid_rows(const sweep_ctx *x, const sv_case *base, const sv_sweep_opts *o, sv_buf *out)
{
    const sv_sweep_format f = o->format;
    static const char *res_names[4] = {"psi_max", "psi_rel", "u_max", "u_rel"};
    static const char *phys_names[2] = {"psi_max_deg", "tip_max_m"}; /* units out (sweep.h) */
    char col[2][64];
    for (int k = 0; k < x->nv; k++)
        column_name(&x->v[k], base->phys.given, col[k], sizeof col[k]);
    if (f == SV_SWEEP_JSON) {
        sv_buf_puts(out, "{\"keys\": [");
        for (int k = 0; k < x->nv; k++) {
            sv_buf_puts(out, k ? ", " : "");
            sv_json_str(out, col[k]);
        }
        /* what the text formats say in their '#' lines */
        sv_buf_puts(out, "],\n ");
        sv_json_kstr(out, "model", sv_eom_kind_name(o->model));
        sv_buf_puts(out, ", ");
        sv_json_kstr(out, "closed_model", sv_eom_kind_name(o->closed_model));
        sv_buf_puts(out, ", ");
        sv_json_kstr(out, "form", o->form == SV_FORM_IMPROVED ? "improved" : "paper");
        sv_buf_puts(out, ", ");
        sv_json_kstr(out, "constants", sv_consts_set_name(base->consts.set));
        sv_buf_puts(out, ",\n \"rows\": [\n");
    } else if (f == SV_SWEEP_TEXT) {
        for (int k = 0; k < x->nv; k++)
            sv_buf_printf(out, "%-16s ", col[k]);
        sv_buf_puts(out, x->units_out ? "psi_max      psi_rel      u_max        u_rel        status           "
                                        "psi_max_deg  tip_max_m\n"
                                      : "psi_max      psi_rel      u_max        u_rel        status\n");
    } else {
        sv_buf_puts(out, "#");
        for (int k = 0; k < x->nv; k++)
            sv_buf_printf(out, " %s", col[k]);
        sv_buf_puts(out, x->units_out ? " psi_max psi_rel u_max u_rel status psi_max_deg tip_max_m\n"
                                      : " psi_max psi_rel u_max u_rel status\n");
    }
    for (long idx = 0; idx < x->total; idx++) {
        long rest = idx, ii[2] = {0, 0};
        for (int k = x->nv - 1; k >= 0; k--) {
            ii[k] = rest % x->v[k].n;
            rest /= x->v[k].n;
        }
        const point_result *r = &x->res[idx];
        int ok = strcmp(r->status, "ok") == 0;
        /* --form improved fell back: the paper form's numbers (issue 26.5) */
        const char *status = ok && r->fallback ? "paper-form" : r->status;
        double val[4] = {r->psi_max, r->psi_rel, r->u_max, r->u_rel};
        double pval[2] = {r->psi_max_deg, r->tip_max_m};
        if (f == SV_SWEEP_JSON) {
            sv_buf_puts(out, "  {");
            for (int k = 0; k < x->nv; k++) {
                sv_json_knum(out, col[k], grid_value(&x->v[k], ii[k]));
                sv_buf_puts(out, ", ");
            }
            for (int q = 0; q < 4; q++) {
                sv_json_key(out, res_names[q]);
                if (ok)
                    sv_json_num(out, val[q], "%.6e", val[q]);
                else
                    sv_buf_puts(out, "null");
                sv_buf_puts(out, ", ");
            }
            sv_json_kstr(out, "status", status);
            if (x->units_out)
                for (int q = 0; q < 2; q++) {
                    sv_buf_puts(out, ", ");
                    sv_json_key(out, phys_names[q]);
                    if (ok)
                        sv_json_num(out, pval[q], "%.6e", pval[q]);
                    else
                        sv_buf_puts(out, "null");
                }
            sv_buf_puts(out, idx + 1 < x->total ? "},\n" : "}\n");
            continue;
        }
        for (int k = 0; k < x->nv; k++)
            sv_buf_printf(out, f == SV_SWEEP_TEXT ? "%-16.10g " : "%.10g\t", grid_value(&x->v[k], ii[k]));
        if (f == SV_SWEEP_TEXT) {
            for (int q = 0; q < 4; q++) {
                if (ok)
                    sv_buf_printf(out, "%-12.4e ", val[q]);
                else
                    sv_buf_printf(out, "%-12s ", "-");
            }
            if (!x->units_out)
                sv_buf_printf(out, "%s\n", status);
            else if (ok)
                sv_buf_printf(out, "%-16s %-12.4e %.4e\n", status, pval[0], pval[1]);
            else
                sv_buf_printf(out, "%-16s %-12s -\n", status, "-");
        } else if (ok) {
            sv_buf_printf(out, "%.6e\t%.6e\t%.6e\t%.6e\t%s", r->psi_max, r->psi_rel, r->u_max, r->u_rel, status);
            if (x->units_out)
                sv_buf_printf(out, "\t%.6e\t%.6e", pval[0], pval[1]);
            sv_buf_puts(out, "\n");
        } else
            sv_buf_printf(out, x->units_out ? "-\t-\t-\t-\t%s\t-\t-\n" : "-\t-\t-\t-\t%s\n", r->status);
    }
    if (f == SV_SWEEP_JSON)
        sv_buf_puts(out, " ]}\n");
}

/* --form improved: its fallbacks counted (issue 26.5, 26.6) */
static void improved_summary(const sweep_ctx *x, sv_buf *out)
{
    long nf = 0, nt = 0, n = 0;
    for (long idx = 0; idx < x->total; idx++) {
        const point_result *r = &x->res[idx];
        if (strcmp(r->status, "ok") != 0)
            continue;
        n++;
        nf += r->fallback;
        nt += r->torus_first;
    }
    sv_buf_printf(out, "# form improved: %ld of %ld compared points fell back to the paper form (the slow form not built%s), "
                       "%ld kept the first-order after-slew rates (the torus did not converge)\n",
                  nf, n, x->random ? "" : "; status paper-form", nt);
}

int sv_sweep(const sv_case *base, const sv_vary *v, int nv, const sv_sweep_opts *o, sv_buf *out, long *coarse,
             sv_error *err)
{
    long total = 1;
    for (int k = 0; k < nv; k++)
        total *= v[k].n;
    if (o->random)
        total = o->random;
    if (total > SV_SWEEP_MAXN)
        return sv_fail(err, NULL, 0, o->random ? "--random" : "--vary", "%ld points is more than %d", total, SV_SWEEP_MAXN);
    /* every grid value finite and inside its key's range, as the case
       reader requires of a case file */
    for (int k = 0; k < nv; k++) {
        const sv_case_key *ck = sv_case_key_find(v[k].key);
        if ((v[k].phys >= 0 && !ck) || v[k].seconds) { /* [physical] values: checked at each point (physical.h) */
            if (!base->phys.given)
                return sv_fail(err, NULL, 0, "--vary", "%s%s needs a [physical] case (the case has [spacecraft])", v[k].key,
                               v[k].seconds ? " in s" : "");
            for (long i = 0; i < v[k].n; i++)
                if (!gsl_finite(grid_value(&v[k], i)))
                    return sv_fail(err, NULL, 0, "--vary", "%s: grid point %ld of %ld is not a finite number", v[k].key,
                                   i + 1, v[k].n);
            continue;
        }
        if (ck && v[k].phys >= 0 && base->phys.given)
            continue; /* J01-J03 of a [physical] case */
        if (!ck)
            return sv_fail(err, NULL, 0, "--vary", "unknown key '%s'", v[k].key);
        for (long i = 0; i < v[k].n; i++) {
            double g = grid_value(&v[k], i);
            if (!gsl_finite(g))
                return sv_fail(err, NULL, 0, "--vary", "%s: grid point %ld of %ld is not a finite number (FROM:TO too wide)",
                               v[k].key, i + 1, v[k].n);
            sv_case c = *base;
            sv_case_key_set(&c, ck, g, v[k].is_deg, o->mode);
            char why[200];
            if (sv_case_key_check(ck, sv_case_key_get(&c, ck), why, sizeof why))
                return sv_fail(err, NULL, 0, "--vary", "%s: grid point %ld of %ld (%.10g%s): %s", v[k].key, i + 1, v[k].n,
                               g, v[k].angle ? (v[k].is_deg ? " deg" : " rad") : "", why);
        }
    }
    sweep_ctx x = {base, o->mode, o->form, o->model, o->closed_model, v, nv, o->points, o->random,
                   o->units_out && !o->random && base->phys.given, o->end, o->seed, total, 0, 0, NULL,
                   o->progress, PTHREAD_MUTEX_INITIALIZER};
    x.res = calloc((size_t)total, sizeof *x.res);
    if (!x.res)
        return sv_fail(err, NULL, 0, NULL, "out of memory");
    int jobs = o->jobs;
    if (jobs < 1)
        jobs = 1;
    if (jobs > 64)
        jobs = 64;
    pthread_t th[64];
    int started = 0;
    for (int j = 0; j < jobs; j++)
        if (pthread_create(&th[j], NULL, worker, &x) == 0)
            started++;
    if (started == 0)
        worker(&x);
    for (int j = 0; j < started; j++)
        pthread_join(th[j], NULL);
    if (o->progress)
        fputc('\n', stderr);
    *coarse = 0;
    if (o->capped)
        *o->capped = 0;
    for (long idx = 0; idx < total; idx++) {
        *coarse += x.res[idx].coarse;
        if (o->capped)
            *o->capped += x.res[idx].capped;
    }
    /* what is not the default is named, so that a saved table tells its
       reading (the default output stays as it was) */
    const sv_model_row *mr = sv_model_row_of(o->model);
    const int json = !o->random && o->format == SV_SWEEP_JSON; /* JSON names them as keys */
    if (!json && (o->model != SV_EOM_PAPER || o->closed_model != mr->closed_form)) {
        sv_buf_printf(out, "# model: %s", sv_eom_kind_name(o->model));
        if (o->closed_model != mr->closed_form)
            sv_buf_printf(out, ", closed form %s", sv_eom_kind_name(o->closed_model));
        sv_buf_puts(out, "\n");
    }
    if (!json && o->form == SV_FORM_IMPROVED)
        sv_buf_puts(out, "# form: improved\n");
    if (!json && base->consts.set != SV_CONSTS_PRINTED)
        sv_buf_printf(out, "# constants: %s\n", sv_consts_set_name(base->consts.set));
    if (o->random) {
        random_rows(&x, out);
        if (o->form == SV_FORM_IMPROVED)
            improved_summary(&x, out);
        free(x.res);
        return 0;
    }
    grid_rows(&x, base, o, out);
    if (o->form == SV_FORM_IMPROVED && o->format != SV_SWEEP_JSON)
        improved_summary(&x, out);
    free(x.res);
    return 0;
}
