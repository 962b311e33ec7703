/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* cli.c -- the commands of build/slewvop (see cli.h).
 *
 * Layout: options[] is every option once (name, takes a value, the setter
 * that checks and stores it in opts); commands[] is every command once
 * (name, handler, positional arguments, the options it takes), in the style
 * of Lua's luaL_Reg; its help texts are the rows of src/cli/help.c.  A handler
 * gets the parsed opts and returns the exit status; every error goes
 * through report(), the one printer of an sv_error.  To add an option: a
 * field in opts, a setter and a row of options[], its name in the commands
 * that take it and a line in their help (help.c). */
#include "cli.h"
#include "help.h"
#include "base/version.h"
#include "model/model.h"
#include "closed/butenin.h"
#include "model/caseini.h"
#include "model/casekeys.h"
#include "model/physical.h"
#include "checks/checker.h"
#include "studies/budget.h"
#include "studies/compare.h"
#include "closed/improved.h"
#include "studies/trace.h"
#include "numerics/truncation.h"
#include "studies/validity.h"
#include "checks/printed.h"
#include "studies/sweep.h"
#include "studies/scan.h"
#include "checks/inherit.h"
#include "print/printer.h"
#include "print/digits.h"
#include "print/slowcheb.h"
#include "studies/results.h"
#include "numerics/rotbeam.h"
#include "numerics/integrator.h"
#include "studies/frequencies.h"
#include "model/modes.h"
#include "base/output.h"
#include "base/textfile.h"
#include "base/progress.h"
#include "studies/warmup.h"
#include "studies/design.h"
#include "studies/verdict.h"
#include "studies/physout.h"
#include <errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_version.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>


typedef struct {
    const char *cmd;
    const char *formats; /* the command's --format words, the default first (its row) */
    int modes_max;       /* the command's largest --modes (its row) */
    char format_default[16];
    const char *pos[4];
    int npos;
    const char **more;  /* compare: the case files after the first (argv's, in order) */
    int nmore;
    sv_radians_mode rad;
    const char *to;
    long points;
    double tol;
    const char *stepper;
    const char *out;
    const char *format;
    int ascii;
    int explain;
    long exercise;
    int linear;
    const char *ledger;
    const char *vary[2];
    int nvary;
    long jobs;
    int stats;
    long max_steps;
    sv_state_reading start;
    sv_eom_kind model;  /* --model (default paper) */
    long digits;        /* solve --digits N (0: not given, sv_print_decimals) */
    sv_eom_kind closed_model; /* --closed-model: the closed form's model (compare, budget, sweep) */
    int closed_model_given;
    long modes;         /* --modes (0: not given, one mode) */
    long random;        /* sweep --random N (0: not given) */
    int to_given;       /* --to given (budget's default depends on the slew) */
    int allow_long;     /* truncation --allow-long: run an estimate over SV_TRUNC_MAX_SECONDS */
    unsigned long seed; /* sweep --seed S (default 1) */
    int seed_given;
    sv_form form;
    int handover_exact;
    sv_consts_set consts;                 /* --constants (default printed) */
    const char *scan[SV_SCAN_MAXKEYS];    /* check --scan */
    int nscan;
    int printed_rates;                    /* check --with-printed-rates */
    int why;                              /* check --why */
    int question;                         /* trace --exercise N --question */
    const char *rate, *hub;               /* rotating-beam --rate, --hub-radius */
    const char *wu[6];                    /* warmup --omega --eps --mu --beta --x0 --v0 (NULL: default) */
    const char *tip_max, *pitch_max, *from; /* design */
    int all_numerics;                     /* design --all-numerics */
    double tolerance;                     /* compare, analytic --tolerance (0: not given) */
    int nondim;                           /* --units nondim: a [physical] case without its physical values */
} opts;

/* ---- errors: one printer ---- */

/* the options of the command running (its row of commands[]), for the
   advice of an error: an error names only options the command takes
   (issue 26.2; tests/cli_advice.sh walks them) */
static const char *current_options = "";

static int takes(const char *list, const char *name);

const char *sv_cli_advice(const char *options, const char *msg, char *buf, size_t size)
{
    buf[0] = '\0';
    if (!strstr(msg, SV_STEP_BUDGET_OUT))
        return buf;
    int ms = takes(options, "--max-steps"), tol = takes(options, "--tol");
    if (ms || tol)
        snprintf(buf, size, ": %s%s%s", ms ? "raise --max-steps" : "", ms && tol ? " or " : "", tol ? "loosen --tol" : "");
    else
        snprintf(buf, size, " (this command sets its own budget: a shorter span or milder case values)");
    return buf;
}

/* "slewvop: FILE:LINE: KEY: reason"; file names the file the error is
   about when the error itself names none (NULL: leave it).  Returns 1. */
static int report(const char *file, const sv_error *e)
{
    sv_error c = *e;
    sv_error_in(&c, file);
    char advice[96];
    fprintf(stderr, "slewvop: %s%s\n", c.msg, sv_cli_advice(current_options, c.msg, advice, sizeof advice));
    return 1;
}

/* A usage error of the command: "slewvop: CMD: reason".  Returns 1. */
static int usage(const opts *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static int usage(const opts *o, const char *fmt, ...)
{
    char why[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    /* a value refused for being subnormal ('1e-310'): say why, as the case
       reader does (issue 26.14); the value is the first quoted word */
    const char *q = strchr(why, '\''), *qe = q ? strchr(q + 1, '\'') : NULL;
    if (qe && qe - q < 64) {
        char val[64];
        double x;
        snprintf(val, sizeof val, "%.*s", (int)(qe - q - 1), q + 1);
        if (sv_number_parse(val, &x) == SV_NUM_TINY) {
            size_t l = strlen(why);
            snprintf(why + l, sizeof why - l, ": %s", SV_NUM_TINY_WHY);
        }
    }
    sv_error e;
    sv_fail(&e, NULL, 0, o->cmd, "%s", why);
    return report(NULL, &e);
}

/* --format: the first of the command's formats (its row: "paper json
 * tex") when not given, else one of them; an error message names them. */
static int pick_format(opts *o)
{
    if (!o->format) {
        snprintf(o->format_default, sizeof o->format_default, "%.*s", (int)strcspn(o->formats, " "), o->formats);
        o->format = o->format_default;
        return 0;
    }
    char words[64], msg[128] = "";
    snprintf(words, sizeof words, "%s", o->formats);
    int n = 0;
    const char *w[8];
    for (char *t = strtok(words, " "); t && n < 8; t = strtok(NULL, " "))
        w[n++] = t;
    for (int i = 0; i < n; i++)
        if (strcmp(o->format, w[i]) == 0)
            return 0;
    for (int i = 0; i < n; i++) {
        size_t l = strlen(msg);
        snprintf(msg + l, sizeof msg - l, "%s%s", i == 0 ? "" : i + 1 < n ? ", " : " or ", w[i]);
    }
    return usage(o, "--format: '%s' is not %s", o->format, msg);
}

/* ---- options: each once ---- */

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    long x = strtol(s, &end, 10);
    if (end == s || *end || errno)
        return -1;
    *v = x;
    return 0;
}

/* A number in the syntax of case files (casekeys.h): 0 or -1. */
static int parse_double(const char *s, double *v)
{
    return sv_number_parse(s, v) == SV_NUM_OK ? 0 : -1;
}

/* A setter checks val and stores it; 0, or 1 after printing the error. */
typedef int (*opt_setter)(opts *o, const char *val);

/* val one of two words: *which = 0 or 1; else the error "OPT: 'VAL' is not
   W0 or W1". */
static int two_words(const opts *o, const char *opt, const char *val, const char *w0, const char *w1, int *which)
{
    if (strcmp(val, w0) == 0) *which = 0;
    else if (strcmp(val, w1) == 0) *which = 1;
    else return usage(o, "%s: '%s' is not %s or %s", opt, val, w0, w1);
    return 0;
}

/* val an integer in [lo, hi]; else "OPT: 'VAL' is not an integer from LO
   to HI" (hi written as hi_text). */
static int int_in(const opts *o, const char *opt, const char *val, long lo, long hi, const char *hi_text, long *out)
{
    long n;
    if (parse_long(val, &n) || n < lo || n > hi)
        return usage(o, "%s: '%s' is not an integer from %ld to %s", opt, val, lo, hi_text);
    *out = n;
    return 0;
}

static int set_radians(opts *o, const char *val)
{
    int w = 0;
    if (two_words(o, "--radians", val, "paper", "exact", &w))
        return 1;
    o->rad = w ? SV_RAD_EXACT : SV_RAD_PAPER;
    return 0;
}

static int set_to(opts *o, const char *val) { o->to = val; o->to_given = 1; return 0; }

static int set_points(opts *o, const char *val) { return int_in(o, "--points", val, 2, 100000000, "1e8", &o->points); }

static int set_tol(opts *o, const char *val)
{
    double t;
    if (parse_double(val, &t) || !(t >= SV_TOL_MIN) || t >= 1)
        return usage(o, "--tol: '%s' is not a number in [1e-15, 1)", val);
    o->tol = t;
    return 0;
}

static int set_stepper(opts *o, const char *val)
{
    if (sv_stepper_known(val)) {
        o->stepper = val;
        return 0;
    }
    char list[128] = "";
    for (size_t i = 0; sv_stepper_name(i); i++) {
        size_t l = strlen(list);
        snprintf(list + l, sizeof list - l, "%s%s", i ? ", " : "", sv_stepper_name(i));
    }
    return usage(o, "--stepper: unknown stepper '%s' (%s)", val, list);
}

static int set_out(opts *o, const char *val)
{
    if (*val == '\0') /* else "cannot write: No such file or directory", naming neither */
        return usage(o, "-o: the empty path '' names no file (give a file name, or - for standard output)");
    o->out = val;
    return 0;
}
static int set_format(opts *o, const char *val) { o->format = val; return 0; }
static int set_ascii(opts *o, const char *val) { (void)val; o->ascii = 1; return 0; }
static int set_allow_long(opts *o, const char *val) { (void)val; o->allow_long = 1; return 0; }
static int set_explain(opts *o, const char *val) { (void)val; o->explain = 1; return 0; }

static int set_exercise(opts *o, const char *val)
{
    long n;
    if (parse_long(val, &n) || n < 1 || n > SV_EXERCISES)
        return usage(o, "--exercise: '%s' is not an exercise number from 1 to %d", val, SV_EXERCISES);
    o->exercise = n;
    return 0;
}
static int set_linear(opts *o, const char *val) { (void)val; o->linear = 1; return 0; }
static int set_stats(opts *o, const char *val) { (void)val; o->stats = 1; return 0; }
static int set_ledger(opts *o, const char *val) { o->ledger = val; return 0; }

static int set_vary(opts *o, const char *val)
{
    if (o->nvary >= 2)
        return usage(o, "--vary: at most two");
    o->vary[o->nvary++] = val;
    return 0;
}

static int set_jobs(opts *o, const char *val) { return int_in(o, "-j", val, 1, 64, "64", &o->jobs); }

static int set_random(opts *o, const char *val) { return int_in(o, "--random", val, 1, 100000, "100000", &o->random); }

static int set_seed(opts *o, const char *val)
{
    long n = 0;
    if (int_in(o, "--seed", val, 0, 2147483647L, "2147483647", &n))
        return 1;
    o->seed = (unsigned long)n;
    o->seed_given = 1;
    return 0;
}


static int set_start(opts *o, const char *val)
{
    int w = 0;
    if (two_words(o, "--start", val, "velocity", "derivative", &w))
        return 1;
    o->start = w ? SV_STATE_DERIVATIVE : SV_STATE_VELOCITY;
    return 0;
}

static int set_form(opts *o, const char *val)
{
    int w = 0;
    if (two_words(o, "--form", val, "paper", "improved", &w))
        return 1;
    o->form = w ? SV_FORM_IMPROVED : SV_FORM_PAPER;
    return 0;
}

static int set_handover(opts *o, const char *val)
{
    return two_words(o, "--handover", val, "closed", "exact", &o->handover_exact);
}

static int set_max_steps(opts *o, const char *val) { return int_in(o, "--max-steps", val, 1, 1000000000, "1e9", &o->max_steps); }

static int set_model(opts *o, const char *val)
{
    if (sv_eom_kind_parse(val, &o->model))
        return usage(o, "--model: '%s' is not %s", val, sv_model_names(0));
    return 0;
}

static int set_digits(opts *o, const char *val)
{
    return int_in(o, "--digits", val, 1, SV_PRINT_DEC_MAX, "12", &o->digits);
}

static int set_closed_model(opts *o, const char *val)
{
    if (sv_eom_kind_parse(val, &o->closed_model) || sv_eom_kind_no_closed_form(o->closed_model))
        return usage(o, "--closed-model: '%s' is not %s (the models with a closed form)", val, sv_model_names(1));
    o->closed_model_given = 1;
    return 0;
}

static int set_modes(opts *o, const char *val)
{
    char hi[24];
    snprintf(hi, sizeof hi, "%d", o->modes_max);
    return int_in(o, "--modes", val, 1, o->modes_max, hi, &o->modes);
}

static int set_rate(opts *o, const char *val) { o->rate = val; return 0; }
static int set_hub(opts *o, const char *val) { o->hub = val; return 0; }
/* warmup's parameters, in the order of SV_WARMUP_OPTIONS (sv_warmup_parse checks them) */
static int set_wu_omega(opts *o, const char *val) { o->wu[0] = val; return 0; }
static int set_wu_eps(opts *o, const char *val) { o->wu[1] = val; return 0; }
static int set_wu_mu(opts *o, const char *val) { o->wu[2] = val; return 0; }
static int set_wu_beta(opts *o, const char *val) { o->wu[3] = val; return 0; }
static int set_wu_x0(opts *o, const char *val) { o->wu[4] = val; return 0; }
static int set_wu_v0(opts *o, const char *val) { o->wu[5] = val; return 0; }

static int set_tip_max(opts *o, const char *val) { o->tip_max = val; return 0; }
static int set_pitch_max(opts *o, const char *val) { o->pitch_max = val; return 0; }
static int set_from(opts *o, const char *val) { o->from = val; return 0; }
static int set_all_numerics(opts *o, const char *val) { (void)val; o->all_numerics = 1; return 0; }

static int set_tolerance(opts *o, const char *val)
{
    double t;
    size_t n = strlen(val);
    char num[64];
    int pct = n > 0 && n < sizeof num && val[n - 1] == '%';
    snprintf(num, sizeof num, "%.*s", (int)(pct ? n - 1 : n), val);
    if (parse_double(num, &t) || !(t > 0) || (pct ? t / 100 : t) > 1)
        return usage(o, "--tolerance: '%s' is not a fraction in (0, 1] (or a percentage: 5%%)", val);
    o->tolerance = pct ? t / 100 : t;
    return 0;
}

static int set_units(opts *o, const char *val) { return two_words(o, "--units", val, "physical", "nondim", &o->nondim); }

static int set_constants(opts *o, const char *val)
{
    if (sv_consts_set_parse(val, &o->consts))
        return usage(o, "--constants: '%s' is not printed or authors", val);
    return 0;
}

static int set_scan(opts *o, const char *val)
{
    if (o->nscan >= SV_SCAN_MAXKEYS)
        return usage(o, "--scan: at most %d flags (a grid of up to %d keys)", SV_SCAN_MAXKEYS, SV_SCAN_MAXKEYS);
    o->scan[o->nscan++] = val;
    return 0;
}

static int set_printed_rates(opts *o, const char *val) { (void)val; o->printed_rates = 1; return 0; }
static int set_why(opts *o, const char *val) { (void)val; o->why = 1; return 0; }
static int set_question(opts *o, const char *val) { (void)val; o->question = 1; return 0; }

/* The closed form is built on paper, derived or consistent (model.h: the
   row's closed_form is its own kind). */
static int closed_form_model(const opts *o)
{
    if (sv_eom_kind_no_closed_form(o->model))
        return usage(o, "--model %s has no closed form (it keeps every term in u); use %s", sv_eom_kind_name(o->model),
                     sv_model_names(1));
    return 0;
}

/* The model of the closed form: --closed-model, else the model's own (its
   row's closed_form: derived for full). */
static sv_eom_kind cf_model(const opts *o)
{
    return o->closed_model_given ? o->closed_model : sv_model_row_of(o->model)->closed_form;
}

typedef struct {
    const char *name;
    int has_value;
    opt_setter set;
} option;

static const option options[] = {
    {"--radians", 1, set_radians},
    {"--to", 1, set_to},
    {"--points", 1, set_points},
    {"--tol", 1, set_tol},
    {"--stepper", 1, set_stepper},
    {"-o", 1, set_out},
    {"--format", 1, set_format},
    {"--ascii", 0, set_ascii},
    {"--allow-long", 0, set_allow_long},
    {"--explain", 0, set_explain},
    {"--exercise", 1, set_exercise},
    {"--linear", 0, set_linear},
    {"--stats", 0, set_stats},
    {"--ledger", 1, set_ledger},
    {"--vary", 1, set_vary},
    {"-j", 1, set_jobs},
    {"--random", 1, set_random},
    {"--seed", 1, set_seed},
    {"--start", 1, set_start},
    {"--max-steps", 1, set_max_steps},
    {"--model", 1, set_model},
    {"--modes", 1, set_modes},
    {"--closed-model", 1, set_closed_model},
    {"--digits", 1, set_digits},
    {"--form", 1, set_form},
    {"--handover", 1, set_handover},
    {"--constants", 1, set_constants},
    {"--scan", 1, set_scan},
    {"--with-printed-rates", 0, set_printed_rates},
    {"--why", 0, set_why},
    {"--question", 0, set_question},
    {"--rate", 1, set_rate},
    {"--hub-radius", 1, set_hub},
    {"--omega", 1, set_wu_omega},
    {"--eps", 1, set_wu_eps},
    {"--mu", 1, set_wu_mu},
    {"--beta", 1, set_wu_beta},
    {"--x0", 1, set_wu_x0},
    {"--v0", 1, set_wu_v0},
    {"--tip-max", 1, set_tip_max},
    {"--pitch-max", 1, set_pitch_max},
    {"--from", 1, set_from},
    {"--all-numerics", 0, set_all_numerics},
    {"--tolerance", 1, set_tolerance},
    {"--units", 1, set_units},
    {NULL, 0, NULL},
};

/* ---- commands ---- */

typedef struct command {
    const char *name;
    int (*run)(opts *o);
    int npos;            /* positional arguments, all required */
    const char *options; /* the names of options[] it takes, space-separated */
    const char *formats; /* its --format words, the default first (NULL: no --format) */
    int modes_max;       /* its largest --modes (0: no --modes) */
    int more;            /* 1: more of the last positional may follow (compare A.ini B.ini ...) */
} command;

/* the command's row of help.c: its line in the main help and its --help
   (tests/test_cli.c fails a command without one) */
static const sv_help *help_row(const command *c)
{
    static const sv_help none = {"", "", ""};
    const sv_help *h = sv_help_of(c->name);
    return h ? h : &none;
}

/* 1 if the space-separated list names the option */
static int takes(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

/* Returns 0 ok, 1 error printed, 2 help printed. */
static int parse_opts(int argc, char **argv, const command *cmd, opts *o)
{
    memset(o, 0, sizeof *o);
    o->cmd = argv[1];
    o->formats = cmd->formats;
    o->modes_max = cmd->modes_max;
    o->rad = SV_RAD_PAPER;
    o->points = 0; /* not given: each command has its default */
    o->tol = SV_DEFAULT_TOL;
    o->stepper = sv_stepper_name(0);
    o->to = "twelfth";
    o->format = NULL;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            errno = 0;
            fputs(help_row(cmd)->text, stdout);
            return 2;
        }
        if (a[0] == '-' && a[1] != '\0') {
            char name[64];
            const char *val = NULL;
            const char *eq = strchr(a, '=');
            size_t nl = eq ? (size_t)(eq - a) : strlen(a);
            if (nl >= sizeof name)
                nl = sizeof name - 1;
            memcpy(name, a, nl);
            name[nl] = '\0';
            const option *sp = NULL;
            for (const option *p = options; p->name; p++)
                if (strcmp(p->name, name) == 0 && takes(cmd->options, name))
                    sp = p;
            if (!sp)
                return usage(o, "unknown option '%s' (see --help)", name);
            if (sp->has_value) {
                if (eq)
                    val = eq + 1;
                else if (i + 1 < argc)
                    val = argv[++i];
                else
                    return usage(o, "%s: missing value", name);
            } else if (eq) {
                return usage(o, "%s: takes no value", name);
            }
            if (sp->set(o, val))
                return 1;
        } else {
            if (o->npos < cmd->npos) {
                o->pos[o->npos++] = sv_input_name(a); /* "-": standard input, named <stdin> */
            } else if (cmd->more && o->npos > 0) {
                if (!o->more && !(o->more = malloc((size_t)argc * sizeof *o->more)))
                    return usage(o, "out of memory for the argument list");
                o->more[o->nmore++] = sv_input_name(a);
            } else {
                return usage(o, "unexpected argument '%s' (see --help)", a);
            }
        }
    }
    if (o->npos < cmd->npos)
        return usage(o, "missing argument%s (see --help)", cmd->npos > 1 ? "s" : "");
    /* combinations that mean nothing: one error before any work */
    if (o->form == SV_FORM_IMPROVED && o->model == SV_EOM_FULL)
        return usage(o, "--form improved is built on the first-order models (12)-(15) or derived, or on consistent "
                     "(use --model paper|derived|consistent)");
    if (o->start == SV_STATE_DERIVATIVE && o->form == SV_FORM_IMPROVED)
        return usage(o, "--start derivative reads the paper form's hand-over; --form improved hands over its own "
                     "first-order state (src/closed/improved.h)");
    if (o->consts == SV_CONSTS_AUTHORS && o->model != SV_EOM_PAPER)
        return usage(o, "--constants authors reads the printed constants of (12)-(15); --model %s computes its "
                     "own from the mode shape (use --model paper)", sv_eom_kind_name(o->model));
    if (o->ascii && takes(cmd->options, "--explain") && !o->explain && !o->exercise)
        return usage(o, "--ascii goes with --explain or --exercise (the plain trace is ASCII already)");
    if (o->seed_given && !o->random)
        return usage(o, "--seed needs --random N (a --vary grid draws nothing)");
    if (o->linear && o->form == SV_FORM_IMPROVED)
        return usage(o, "--linear evaluates (40), which has no --form; drop one of them");
    if (o->digits && o->format && strcmp(o->format, "json") == 0)
        return usage(o, "--digits sets the decimals of the printed closed form (--format paper|tex|cheb); JSON has every digit");
    return 0;
}

/* --to as a time for a [physical] case ("600 s", "600s", "10 min", "2 h"):
   0 and *end = t Omega (theta, rad), or -1 when o->to is not a positive
   number followed by a duration word (units.h), or the case not physical. */
static int to_duration(const opts *o, const sv_case *c, double *end)
{
    sv_out_scale k;
    char *rest;
    errno = 0;
    double x = strtod(o->to, &rest);
    if (rest == o->to || errno || !(x > 0) || !isfinite(x))
        return -1;
    while (*rest == ' ')
        rest++;
    double t;
    if (!*rest || sv_duration_unit(rest, x, &t) || !sv_physical_scale(c, &k) || !(k.Omega > 0))
        return -1;
    *end = t * k.Omega;
    return *end > 0 && *end <= 1000 * M_PI ? 0 : -1;
}

/* Resolve --to against the case. */
static int resolve_end(const opts *o, const sv_case *c, double *end)
{
    if (strcmp(o->to, "slew") == 0) *end = c->dtheta;
    else if (strcmp(o->to, "twelfth") == 0) *end = M_PI / 6;
    else if (strcmp(o->to, "orbit") == 0) *end = 2 * M_PI;
    else if (to_duration(o, c, end) == 0) {
        return 0;
    } else {
        double t;
        if ((parse_double(o->to, &t) || !(t > 0) || t > 1000 * M_PI) && c->phys.given)
            return usage(o, "--to: '%s' is not slew, twelfth, orbit, a number of radians in (0, 1000 pi] "
                            "or a time (s, min or h) of at most 1000 pi / Omega", o->to);
        if (parse_double(o->to, &t) || !(t > 0) || t > 1000 * M_PI)
            return usage(o, "--to: '%s' is not slew, twelfth, orbit or a number of radians in (0, 1000 pi]", o->to);
        *end = t;
    }
    return 0;
}

/* -o naming an input file (the same st_dev and st_ino) is an error: the
   output would destroy what it is computed from.  Returns 1 after the
   message, 0 when distinct. */
static int out_is_input(const opts *o, const char *in)
{
    if (!sv_output_is_input(o->out, in))
        return 0;
    sv_error e;
    sv_fail(&e, o->out, 0, "-o", "is the input file %s; write the output elsewhere", in);
    return report(NULL, &e);
}

/* Write the finished output (stdout or -o FILE) and free it. */
static int finish(const opts *o, sv_buf *b)
{
    sv_error e;
    int rc = sv_buf_commit(b, o->out, &e) ? report(NULL, &e) : 0;
    sv_buf_free(b);
    return rc;
}

/* The theta grid of --to/--points (default 1001) and room for states of
 * dim values each; on failure prints the message and returns 1. */
static int alloc_grid(opts *o, double end, size_t dim, double **t, double **y)
{
    if (!o->points)
        o->points = 1001;
    *t = malloc((size_t)o->points * sizeof **t);
    *y = malloc((size_t)o->points * dim * sizeof **y);
    if (!*t || !*y) {
        free(*t);
        free(*y);
        return usage(o, "--points %ld: out of memory for the table (%.3g MB); give fewer points", o->points,
                     (double)o->points * (double)(dim + 1) * sizeof(double) / 1e6);
    }
    sv_theta_grid(end, (size_t)o->points, *t);
    return 0;
}

static int read_case(const opts *o, sv_case *c)
{
    sv_error e;
    if (sv_case_read(o->pos[0], o->rad, c, &e))
        return report(NULL, &e);
    c->consts.set = o->consts; /* --constants: flows to the model and the coefficients */
    return 0;
}

/* a warning line: on stderr as it comes, or into held (NULL: stderr), for
   compare's several case files, which print theirs once all succeeded */
static void cli_warn(sv_buf *held, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void cli_warn(sv_buf *held, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (held)
        sv_buf_vprintf(held, fmt, ap);
    else
        vfprintf(stderr, fmt, ap);
    va_end(ap);
}

/* the warnings of the closed form against the equations of --model (full:
   the derived closed form against the full model's equations), through
   cli_warn */
/* units out (issue 28 item 2, physout.h): k for a [physical] case without
   --units nondim, else NULL */
static const sv_out_scale *units_out(const opts *o, const sv_case *c, sv_out_scale *k)
{
    return !o->nondim && sv_physical_scale(c, k) ? k : NULL;
}

/* " (X Hz)" of a frequency w per radian of theta with units out, else "" */
static const char *hz_note(const sv_out_scale *k, double w, char *buf, size_t n)
{
    buf[0] = '\0';
    if (k)
        snprintf(buf, n, " (%.6g %s)", sv_out(k, SV_OUT_HZ, w), sv_out_word(SV_OUT_HZ));
    return buf;
}

static void print_warnings(const opts *o, const sv_solution *s, sv_buf *held, double end)
{
    char w[8][256];
    sv_out_scale k;
    /* end: the span reported (0: none); a [physical] case's frequencies in Hz too */
    int n = sv_validity_warnings_units(s, o->model, end, units_out(o, &s->c, &k), w, 8);
    for (int i = 0; i < n; i++)
        cli_warn(held, "slewvop: warning: %s: %s\n", o->pos[0], w[i]);
}

/* Solve the case read from o->pos[0]; on failure prints the message and
   returns 1. */
static int solve_case(const opts *o, const sv_case *c, sv_solution *s)
{
    sv_error e;
    /* compare --model full holds the derived closed form against the full
       numerics; --closed-model another model's */
    sv_solve_opts so = {.state = o->start, .model = cf_model(o), .form = o->form};
    if (sv_solve_form(c, &so, s, &e))
        return report(o->pos[0], &e);
    return 0;
}

/* Read the case and solve; on failure prints the message and returns 1. */
static int load_and_solve(const opts *o, sv_case *c, sv_solution *s)
{
    return read_case(o, c) || solve_case(o, c, s);
}

/* ---- integrate ---- */

static int cmd_integrate(opts *o)
{
    sv_case c;
    double end;
    if (read_case(o, &c) || resolve_end(o, &c, &end))
        return 1;
    if (o->modes > 1 && sv_model_row_of(o->model)->max_modes < 2)
        return usage(o, "--modes %ld needs --model full or consistent", o->modes);
    int nm = o->modes > 1 ? (int)o->modes : 1;
    double *t, *y;
    if (alloc_grid(o, end, 2 + 2 * (size_t)nm, &t, &y))
        return 1;
    sv_integ_opts io = {.stepper = o->stepper, .tol = o->tol, .max_steps = (unsigned long)o->max_steps,
                        .model = o->model, .modes = nm};
    sv_integ_stats st;
    sv_error e;
    int rc = 0;
    if (sv_integrate_modes(&c, &io, t, (size_t)o->points, y, &st, &e)) {
        rc = report(o->pos[0], &e);
    } else {
        sv_buf b;
        sv_buf_init(&b);
        sv_out_scale k;
        if (units_out(o, &c, &k))
            sv_physout_state_table(&b, &k, t, y, (size_t)o->points, nm);
        else
            sv_buf_modes_table(&b, t, y, (size_t)o->points, nm);
        if (sv_buf_commit(&b, o->out, &e))
            rc = report(NULL, &e);
        else if (o->stats)
            fprintf(stderr, "slewvop: stats: steps %lu failed %lu rhs %lu jac %lu\n", st.steps, st.failed, st.evals, st.jac);
        sv_buf_free(&b);
    }
    free(t);
    free(y);
    return rc;
}

/* ---- solve, analytic ---- */

static int cmd_solve(opts *o)
{
    if (closed_form_model(o))
        return 1;
    if (pick_format(o))
        return 1;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(o, &c, &s))
        return 1;
    print_warnings(o, &s, NULL, 0);
    sv_buf b;
    sv_buf_init(&b);
    /* the closed form's decimals: --digits, else the fewest from 4 that keep
       the printed text within 0.5 % of analytic (digits.h) */
    const int json = strcmp(o->format, "json") == 0;
    if (strcmp(o->format, "cheb") == 0) { /* the corrected form's slow functions (slowcheb.h) */
        if (!s.sf.on)
            return usage(o, "--format cheb: the slow functions of the corrected form; needs --form improved%s%s",
                         s.sf.off[0] ? " (" : "", s.sf.off[0] ? "its slow form was not built)" : "");
        sv_slow_cheb(&b, &s, o->digits ? (int)o->digits : SV_CHEB_DECIMALS);
        return finish(o, &b);
    }
    int dec = o->digits ? (int)o->digits : json ? 4 : sv_print_decimals(&s);
    sv_out_scale k;
    const int phys = units_out(o, &c, &k) != NULL;
    if (phys && !json) { /* no false zero (issue 28 item 3, digits.h); --digits N: said if it prints one */
        if (!o->digits)
            dec = sv_print_decimals_nonzero(&s, dec);
        int nz = sv_print_false_zeros(&s, dec);
        if (nz)
            fprintf(stderr, "slewvop: warning: %s: %d nonzero number%s of the closed form print%s as 0 at %d decimals "
                            "(--format json has every digit)\n", o->pos[0], nz, nz == 1 ? "" : "s", nz == 1 ? "s" : "", dec);
    }
    if (json)
        sv_print_json(&b, &s, o->rad);
    else if (strcmp(o->format, "tex") == 0)
        sv_print_tex(&b, &s, o->rad, dec);
    else
        sv_print_paper(&b, &s, o->rad, o->ascii, dec);
    if (phys)
        sv_physout_solve(&b, &k, &s, json ? SV_PHYS_JSON : strcmp(o->format, "tex") == 0 ? SV_PHYS_TEX : SV_PHYS_TEXT);
    return finish(o, &b);
}

static int cmd_analytic(opts *o)
{
    if (closed_form_model(o))
        return 1;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(o, &c, &s))
        return 1;
    double end;
    if (resolve_end(o, &c, &end))
        return 1;
    print_warnings(o, &s, NULL, end); /* as solve, over the span it evaluates */
    double *t, *yv;
    if (alloc_grid(o, end, 4, &t, &yv))
        return 1;
    double (*y)[4] = (double (*)[4])yv;
    for (long j = 0; j < o->points; j++)
        (o->linear ? sv_linear_form : sv_closed_form)(&s, t[j], y[j]);
    if (c.phys.given || o->tolerance > 0) { /* the verdict line on stderr (verdict.h): the estimate */
        sv_verdict v;
        sv_verdict_analytic(&c, &s, o->model, end, o->tolerance > 0 ? o->tolerance : SV_VERDICT_TOL, &v);
        fprintf(stderr, "slewvop: verdict: %s: %s\n", o->pos[0], v.text);
    }
    sv_buf b;
    sv_buf_init(&b);
    sv_out_scale k;
    if (units_out(o, &c, &k))
        sv_physout_state_table(&b, &k, t, yv, (size_t)o->points, 1);
    else
        sv_buf_state_table(&b, t, y, (size_t)o->points);
    free(t);
    free(y);
    return finish(o, &b);
}

/* ---- check ---- */

/* check's exit status: 0 every number matches or is explained, 1 an error
   (one line on stderr, no output), 2 the table was written and some number
   is UNEXPLAINED (check --help) */
#define SV_EXIT_UNEXPLAINED 2

static int cmd_check(opts *o)
{
    sv_case c;
    static sv_solution s;
    if (load_and_solve(o, &c, &s))
        return 1;
    static sv_printed p;
    static sv_ledger L;
    sv_error e;
    if (sv_printed_read(o->pos[1], &p, &e))
        return report(NULL, &e);
    char ledger[1024], tag[64];
    sv_ledger_beside(o->pos[1], o->ledger, ledger, sizeof ledger, tag, sizeof tag);
    if (out_is_input(o, ledger))
        return 1;
    if (sv_ledger_read(ledger, &L, &e))
        return report(NULL, &e);
    if (pick_format(o))
        return 1;
    int json = strcmp(o->format, "json") == 0;
    sv_buf b;
    sv_buf_init(&b);
    if (o->nscan) {
        if (o->printed_rates)
            return usage(o, "--scan and --with-printed-rates do not combine");
        sv_scan_job job = {&c, o->rad, {.state = o->start, .model = o->model}, &p, &L, tag, o->pos[0], o->pos[1],
                           json, isatty(STDERR_FILENO)};
        int rc = sv_scan(&job, o->scan, o->nscan, &b, &e);
        if (rc) {
            sv_buf_free(&b);
            return rc == SV_SCAN_USAGE ? usage(o, "%s", e.msg) : report(NULL, &e);
        }
        return finish(o, &b); /* a scan is a report, not a verdict: exit 0 */
    }
    sv_check_result res;
    if (sv_check(&s, &p, &L, tag, &res, &e))
        return report(o->pos[1], &e);
    if (o->printed_rates && sv_inherit_printed_rates(&s, &res, &e)) {
        sv_check_result_free(&res);
        return report(o->pos[1], &e);
    }
    sv_results_check(&b, o->pos[0], o->pos[1], o->rad, ledger, tag, &res, c.consts.set, o->printed_rates, json,
                     o->why);
    int rc = finish(o, &b);
    if (rc == 0 && res.nunexplained)
        rc = SV_EXIT_UNEXPLAINED;
    sv_check_result_free(&res);
    return rc;
}

/* ---- compare, trace ---- */

/* the closed form's options of the command */
static sv_solve_opts so_of(const opts *o)
{
    sv_solve_opts so = {.state = o->start, .model = cf_model(o), .form = o->form};
    return so;
}

/* compare's verdict: a last line of the text, a "verdict" key of the JSON
   object (written from at), on stderr beside a TSV table */
static void add_verdict(const opts *o, const sv_case *c, const sv_solve_opts *so, const sv_integ_opts *io, double end,
                        const sv_comparison *cmp, sv_cmp_format f, sv_buf *b, size_t at, sv_buf *held)
{
    sv_verdict v;
    sv_verdict_compare(c, so, io, end, (size_t)o->points, cmp->psi.relative, cmp->u.relative,
                       o->tolerance > 0 ? o->tolerance : SV_VERDICT_TOL, &v);
    if (f == SV_CMP_TSV) {
        cli_warn(held, "slewvop: verdict: %s: %s\n", o->pos[0], v.text);
    } else if (f == SV_CMP_TEXT) {
        sv_buf_printf(b, "verdict: %s\n", v.text);
    } else { /* before the object's closing brace (physout.h) */
        sv_buf vj;
        sv_buf_init(&vj);
        sv_verdict_json(&vj, &v);
        sv_buf_puts(&vj, "\n");
        if (vj.oom || !vj.data)
            b->oom = 1;
        else
            sv_json_insert_key(b, at, ",\n  ", vj.data);
        sv_buf_free(&vj);
    }
}

/* compare of the case c read from o->pos[0], its output appended to b, its
   warnings through cli_warn(held); 1 after the error message */
static int compare_one(opts *o, const sv_case *c, sv_buf *b, sv_buf *held)
{
    static sv_solution s;
    memset(&s, 0, sizeof s); /* each case file from the state of the first (a zero static) */
    if (solve_case(o, c, &s))
        return 1;
    double end;
    if (resolve_end(o, c, &end))
        return 1;
    print_warnings(o, &s, held, end); /* over the span it reports (issue 26.8) */
    sv_out_scale ks;
    const sv_out_scale *k = units_out(o, c, &ks);
    char hz[48];
    /* enough points for the fastest component, unless --points says otherwise */
    long need = sv_compare_points(&s, end, 2);
    if (!o->points) {
        int capped = 0;
        o->points = sv_compare_points_capped(&s, end, 2001, &capped);
        if (capped) /* issue 26.2: Delta theta = 1e-6 rad asked for 11.3 million */
            cli_warn(held, "slewvop: warning: %s: the fastest component (omega = %.6g%s) needs %ld points over the span "
                           "for %d per period; capped at %d (--points N samples more or fewer)\n",
                     o->pos[0], sv_fastest_frequency(&s, end), hz_note(k, sv_fastest_frequency(&s, end), hz, sizeof hz),
                     need, SV_POINTS_PER_PERIOD, SV_COMPARE_MAX_POINTS);
    } else if (o->points < need)
        cli_warn(held, "slewvop: warning: %s: --points %ld is too coarse: fewer than %d points per period of the "
                       "fastest component (omega = %.6g%s); %ld would resolve it\n",
                 o->pos[0], o->points, SV_POINTS_PER_PERIOD, sv_fastest_frequency(&s, end),
                 hz_note(k, sv_fastest_frequency(&s, end), hz, sizeof hz), need);
    sv_integ_opts io = {.stepper = o->stepper, .tol = o->tol, .max_steps = 0, .model = o->model};
    sv_comparison cmp;
    sv_error e;
    sv_cmp_format f = strcmp(o->format, "json") == 0 ? SV_CMP_JSON : strcmp(o->format, "tsv") == 0 ? SV_CMP_TSV : SV_CMP_TEXT;
    if (sv_compare_handover(&s, &io, end, (size_t)o->points, f == SV_CMP_TSV, o->handover_exact, f == SV_CMP_JSON,
                            &cmp, &e))
        return report(o->pos[0], &e);
    size_t at = b->len;
    sv_results_compare(b, f, o->pos[0], c->title[0] ? c->title : o->pos[0], end, o->points, &cmp, c->consts.set, k);
    if (k) /* units out before the verdict, which stays the last line */
        sv_physout_compare(b, f, k, end, &cmp, at);
    if (c->phys.given || o->tolerance > 0 || f == SV_CMP_TEXT) { /* the verdict line (verdict.h) */
        sv_solve_opts so = so_of(o);
        add_verdict(o, c, &so, &io, end, &cmp, f, b, at, held);
    }
    if (f == SV_CMP_TSV)
        sv_comparison_free(&cmp);
    return 0;
}

/* one case file, as compare always was: warnings as they come */
static int finish_compare(opts *o)
{
    sv_case c;
    if (read_case(o, &c))
        return 1;
    sv_buf b;
    sv_buf_init(&b);
    if (compare_one(o, &c, &b, NULL)) {
        sv_buf_free(&b);
        return 1;
    }
    return finish(o, &b);
}

/* compare A.ini [B.ini ...]: one case file as it always was; several (JSON
   only) each as if alone -- its own default --points, its warnings naming it
   on stderr -- their objects in one JSON array, in order.  An error in any of
   them is its one line, exit 1 and no output: every file is read before
   any is solved, and the warnings are held until all have succeeded.  One
   process for many small compares (the report's random spacecraft: a
   process start is ~3 ms of a 7 ms compare). */
static int cmd_compare(opts *o)
{
    if (pick_format(o))
        return 1;
    if (o->nmore && strcmp(o->format, "json") != 0)
        return usage(o, "unexpected argument '%s' (several case files need --format json: one JSON array)", o->more[0]);
    if (!o->nmore)
        return finish_compare(o);
    /* every file read first (bad input: its one line before any work) */
    const int nfiles = o->nmore + 1;
    const char *first = o->pos[0];
    sv_case *cases = malloc((size_t)nfiles * sizeof *cases);
    if (!cases)
        return usage(o, "out of memory for %d case files", nfiles);
    for (int i = 0; i < nfiles; i++) {
        o->pos[0] = i ? o->more[i - 1] : first;
        if (read_case(o, &cases[i])) {
            free(cases);
            return 1;
        }
    }
    const long points = o->points;
    sv_buf b, warn;
    sv_buf_init(&b);
    sv_buf_init(&warn);
    sv_buf_puts(&b, "[\n");
    for (int i = 0; i < nfiles; i++) {
        o->pos[0] = i ? o->more[i - 1] : first;
        o->points = points; /* not given: each file its own default */
        if (i)
            sv_buf_puts(&b, ",\n");
        if (compare_one(o, &cases[i], &b, &warn)) {
            free(cases);
            sv_buf_free(&b);
            sv_buf_free(&warn);
            return 1;
        }
    }
    free(cases);
    sv_buf_puts(&b, "]\n");
    if (warn.len)
        fwrite(warn.data, 1, warn.len, stderr);
    if (warn.oom)
        fputs("slewvop: warning: out of memory for the warnings: some are missing\n", stderr);
    sv_buf_free(&warn);
    return finish(o, &b);
}

static int cmd_budget(opts *o)
{
    if (pick_format(o))
        return 1;
    sv_case c;
    double end;
    if (read_case(o, &c) || resolve_end(o, &c, &end))
        return 1;
    if (!o->to_given && end <= c.dtheta)
        end = c.dtheta + M_PI / 6; /* a slew of 30 deg or more: the slew and 1/12 orbit after it */
    if (end <= c.dtheta)
        return usage(o, "--to: the budget needs an end after the slew (Delta theta = %.6g)", c.dtheta);
    sv_integ_opts io = {.stepper = o->stepper, .tol = o->tol, .model = o->model};
    sv_budget_result r;
    sv_error e;
    if (sv_budget(&c, &io, cf_model(o), end, &r, &e))
        return report(o->pos[0], &e);
    if (r.improved_fallback[0]) /* issue 26.5 */
        fprintf(stderr, "slewvop: warning: %s: the improved form fell back to the paper form (%s): its rows are the "
                        "paper form's\n", o->pos[0], r.improved_fallback);
    if (r.capped)
        fprintf(stderr, "slewvop: warning: %s: %d of the after-slew comparisons need up to %.0f points for %d per period "
                        "of the fastest component; capped at %d\n", o->pos[0], r.capped, r.points_needed,
                SV_POINTS_PER_PERIOD, SV_COMPARE_MAX_POINTS);
    sv_buf b;
    sv_buf_init(&b);
    sv_out_scale k;
    sv_budget_print(&b, o->pos[0], strcmp(o->format, "json") == 0, o->model, cf_model(o), &r, units_out(o, &c, &k));
    return finish(o, &b);
}

static int cmd_trace(opts *o)
{
    if (closed_form_model(o))
        return 1;
    if (pick_format(o))
        return 1;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(o, &c, &s))
        return 1;
    print_warnings(o, &s, NULL, 0);
    sv_buf b;
    sv_buf_init(&b);
    sv_error e;
    if (o->question && !o->exercise)
        return usage(o, "--question goes with --exercise N");
    sv_trace_opts to = {strcmp(o->format, "tex") == 0, o->explain, o->ascii, o->question};
    if (o->exercise ? sv_trace_exercise(&b, &s, (int)o->exercise, &to, &e) : sv_trace_ex(&b, &s, &to, &e)) {
        sv_buf_free(&b);
        return report(o->pos[0], &e);
    }
    return finish(o, &b);
}

/* ---- sweep ---- */

static int cmd_sweep(opts *o)
{
    if (o->nvary == 0 && !o->random)
        return usage(o, "--vary KEY=FROM:TO:N is required (or --random N)");
    if (o->nvary && o->random)
        return usage(o, "--vary and --random exclude each other");
    sv_vary v[2];
    sv_error e;
    for (int k = 0; k < o->nvary; k++)
        if (sv_vary_parse(o->vary[k], &v[k], &e))
            return usage(o, "%s", e.msg); /* "sweep: --vary: ...", like the other flags */
    if (o->nvary == 2 && strcmp(v[0].key, v[1].key) == 0)
        return usage(o, "--vary: '%s' given twice", v[0].key);
    sv_case c;
    if (read_case(o, &c))
        return 1;
    if (pick_format(o))
        return 1;
    sv_sweep_format sf = strcmp(o->format, "json") == 0 ? SV_SWEEP_JSON : strcmp(o->format, "text") == 0 ? SV_SWEEP_TEXT
                                                                                                      : SV_SWEEP_TSV;
    if (o->random && sf != SV_SWEEP_TSV)
        return usage(o, "--format %s: the grid of --vary; --random writes TSV", o->format);
    long jobs = o->jobs ? o->jobs : sysconf(_SC_NPROCESSORS_ONLN);
    sv_buf b;
    sv_buf_init(&b);
    long coarse = 0, capped = 0;
    double end = 0; /* --to: the span compared and judged (default: the command's own) */
    if (o->to_given && resolve_end(o, &c, &end))
        return 1;
    sv_sweep_opts so = {.capped = &capped, .end = end, .mode = o->rad, .form = o->form, .model = o->model,
                        .closed_model = cf_model(o), .points = o->points,
                        .jobs = (int)(jobs > 0 ? jobs : 1), .progress = isatty(STDERR_FILENO), .random = o->random,
                        .seed = o->seed_given ? o->seed : 1, .format = sf, .units_out = c.phys.given && !o->nondim};
    if (sv_sweep(&c, v, o->nvary, &so, &b, &coarse, &e)) {
        sv_buf_free(&b);
        return usage(o, "%s", e.msg);
    }
    if (coarse)
        fprintf(stderr, "slewvop: warning: %s: --points %ld is too coarse at %ld grid point%s: fewer than %d points per "
                        "period of the fastest component\n", o->pos[0], o->points, coarse, coarse == 1 ? "" : "s",
                SV_POINTS_PER_PERIOD);
    if (capped)
        fprintf(stderr, "slewvop: warning: %s: %ld grid point%s need more than %d points for %d per period of the fastest "
                        "component; capped at %d (--points N samples every point alike)\n", o->pos[0], capped,
                capped == 1 ? "" : "s", SV_COMPARE_MAX_POINTS, SV_POINTS_PER_PERIOD, SV_COMPARE_MAX_POINTS);
    return finish(o, &b);
}

/* ---- frequencies ---- */

static int cmd_frequencies(opts *o)
{
    sv_case c;
    if (pick_format(o) || read_case(o, &c))
        return 1;
    if (o->modes > sv_model_row_of(o->model)->max_modes)
        return usage(o, "--modes %ld: --model %s has %d mode(s)", o->modes, sv_eom_kind_name(o->model),
                     sv_model_row_of(o->model)->max_modes);
    static sv_frequencies_result r;
    sv_error e;
    if (sv_frequencies(&c, o->model, (int)o->modes, &r, &e))
        return report(o->pos[0], &e);
    sv_buf b;
    sv_buf_init(&b);
    sv_results_frequencies(&b, strcmp(o->format, "json") == 0, o->pos[0], o->model, &r.lin, r.has_cf ? &r.cf : NULL,
                           r.modes.dof ? &r.modes : NULL);
    if (c.phys.given && !o->nondim) { /* units out (issue 28): rad/s, Hz, s, deg, m */
        sv_out_scale k;
        sv_physical_scale(&c, &k);
        sv_results_frequencies_physical(&b, strcmp(o->format, "json") == 0, &k, &r.lin);
    }
    return finish(o, &b);
}

/* ---- truncation ---- */

static int cmd_truncation(opts *o)
{
    sv_case c;
    double end;
    if (pick_format(o) || read_case(o, &c) || resolve_end(o, &c, &end))
        return 1;
    static sv_truncation_result r;
    sv_error e;
    if (o->model != SV_EOM_PAPER && sv_model_row_of(o->model)->max_modes < 2)
        return usage(o, "--model: truncation integrates full or consistent, not %s", sv_eom_kind_name(o->model));
    sv_eom_kind tm = o->model == SV_EOM_CONSISTENT ? SV_EOM_CONSISTENT : SV_EOM_FULL;
    int n = o->modes ? (int)o->modes : 2;
    double periods, sec, mb;
    if (sv_truncation_cost(&c, tm, n, end, o->points, &periods, &sec, &mb, &e))
        return report(o->pos[0], &e);
    if (sec > SV_TRUNC_MAX_SECONDS && !o->allow_long) /* refused before any work, with its cost */
        return usage(o, "about %.0f s of CPU and %.0f MB: %.3g periods of mode %d's frequency over theta 0..%.4g; "
                     "--allow-long runs it (fewer --modes or a shorter --to are quicker)", sec, mb, periods, n, end);
    if (sv_truncation(&c, tm, n, end, o->points, &r, &e))
        return report(o->pos[0], &e);
    sv_buf b;
    sv_buf_init(&b);
    sv_truncation_print(&b, strcmp(o->format, "json") == 0, o->pos[0], &r);
    return finish(o, &b);
}

/* ---- params ---- */

static int cmd_params(opts *o)
{
    sv_case c;
    if (pick_format(o) || read_case(o, &c))
        return 1;
    sv_buf b;
    sv_buf_init(&b);
    sv_print_params(&b, o->pos[0], &c, strcmp(o->format, "json") == 0);
    return finish(o, &b);
}

/* ---- design ---- */

static int cmd_design(opts *o)
{
    sv_case c;
    if (pick_format(o) || read_case(o, &c))
        return 1;
    if (!o->tip_max)
        return usage(o, "--tip-max L is required (the bound on the after-slew tip amplitude)");
    sv_design_opts d = {.pitch_max = 0, .from = c.dtheta / 4, .to = GSL_MIN(2 * c.dtheta, 2 * M_PI),
                        .points = o->points ? (int)GSL_MIN(o->points, 100000) : SV_DESIGN_POINTS,
                        .numerics = o->all_numerics};
    char why[300];
    const char *names[4] = {"--tip-max", "--pitch-max", "--from", "--to"};
    const char *vals[4] = {o->tip_max, o->pitch_max, o->from, o->to_given ? o->to : NULL};
    double *dst[4] = {&d.tip_max, &d.pitch_max, &d.from, &d.to};
    for (int i = 0; i < 4; i++)
        if (vals[i] && sv_design_value(&c, "tpdd"[i], vals[i], dst[i], why, sizeof why))
            return usage(o, "%s: %s", names[i], why);
    if (!(d.from < d.to))
        return usage(o, "--from must be shorter than --to (Delta theta %.6g and %.6g rad)", d.from, d.to);
    sv_design_result r;
    sv_error e;
    if (sv_design(&c, &d, &r, &e))
        return report(o->pos[0], &e);
    for (int i = 0; i < r.nwarn; i++)
        fprintf(stderr, "slewvop: warning: %s: %s\n", o->pos[0], r.warn[i]);
    sv_buf b;
    sv_buf_init(&b);
    sv_design_print(&b, o->pos[0], &c, &d, &r, strcmp(o->format, "json") == 0);
    sv_design_free(&r);
    return finish(o, &b);
}

/* ---- warmup ---- */

static int cmd_warmup(opts *o)
{
    if (pick_format(o))
        return 1;
    sv_warmup_problem p;
    sv_error e;
    if (sv_warmup_parse(o->wu, &p, &e))
        return usage(o, "%s", e.msg);
    double end = 4 * M_PI / p.omega; /* two cycles */
    if (strcmp(o->to, "twelfth") != 0 && (parse_double(o->to, &end) || !(end > 0) || end > 1000))
        return usage(o, "--to: '%s' is not a number of radians in (0, 1000]", o->to);
    sv_warmup_result r;
    sv_buf b;
    sv_buf_init(&b);
    if (sv_warmup(&p, end, (size_t)(o->points ? o->points : 801), strcmp(o->format, "json") == 0, &b, &r, &e)) {
        sv_buf_free(&b);
        return report(NULL, &e);
    }
    return finish(o, &b);
}

/* ---- rotating-beam ---- */

static int cmd_rotating_beam(opts *o)
{
    if (pick_format(o))
        return 1;
    double rate, hub;
    sv_rotbeam_result r;
    sv_error e;
    if (sv_rotbeam_parse(o->rate, o->hub, &rate, &hub, &e))
        return usage(o, "%s", e.msg);
    /* the basis by the convergence test of rotbeam.h; --modes: the frequencies printed */
    if (sv_rotbeam_converged(rate, hub, o->modes ? (int)o->modes : SV_ROTBEAM_ROWS, &r, &e))
        return usage(o, "%s", e.msg);
    sv_buf b;
    sv_buf_init(&b);
    sv_rotbeam_print(&b, strcmp(o->format, "json") == 0, &r);
    return finish(o, &b);
}

/* ---- the commands table ---- */

static const command commands[] = {
    {"integrate", cmd_integrate, 1, "--radians --to --points --tol --stepper -o --stats --max-steps --model --modes --units",
     NULL, SV_MODES_MAX, 0},
    {"solve", cmd_solve, 1, "--radians --format --ascii -o --start --model --form --constants --digits --units",
     "paper json tex cheb", 0, 0},
    {"analytic", cmd_analytic, 1, "--radians --to --points --linear -o --start --model --form --constants --tolerance --units",
     NULL, 0, 0},
    {"check", cmd_check, 2, "--radians --ledger -o --start --constants --scan --format --with-printed-rates --why",
     "tsv json", 0, 0},
    {"compare", cmd_compare, 1, "--radians --to --points --tol --stepper --format -o --start --model --closed-model --form --handover --constants --tolerance --units",
     "text json tsv", 0, 1},
    {"budget", cmd_budget, 1, "--radians --to --tol --stepper --format -o --model --closed-model --units",
     "text json", 0, 0},
    {"trace", cmd_trace, 1, "--radians --format --explain --ascii --exercise --question -o --start --model --form --constants",
     "text tex", 0, 0},
    {"sweep", cmd_sweep, 1, "--radians --vary --random --seed --points -j -o --form --constants --model --closed-model --format --to --units",
     "tsv json text", 0, 0},
    {"frequencies", cmd_frequencies, 1, "--radians --model --modes --format -o --units",
     "text json", SV_MODES_MAX, 0},
    {"truncation", cmd_truncation, 1, "--radians --modes --model --to --points --format -o --allow-long",
     "text json", SV_MODES_MAX, 0},
    {"params", cmd_params, 1, "--radians --format -o",
     "text json", 0, 0},
    {"design", cmd_design, 1, "--radians --tip-max --pitch-max --from --to --points --all-numerics --format -o",
     "text json", 0, 0},
    {"rotating-beam", cmd_rotating_beam, 0, "--rate --hub-radius --modes --format -o",
     "text json", SV_ROTBEAM_ROWS_MAX, 0},
    {"warmup", cmd_warmup, 0, "--to --points --format -o --omega --eps --mu --beta --x0 --v0",
     "tsv json", 0, 0},
    {NULL, NULL, 0, NULL, NULL, 0, 0},
};

static void main_help(FILE *f)
{
    fputs(sv_help_head, f);
    for (const command *c = commands; c->name; c++)
        fprintf(f, "  %s\n", help_row(c)->summary);
    fputs(sv_help_tail, f);
}

/* --help and --version went to stdout: a write error (--help > /dev/full) is
   one line and exit 1, not a silent exit 0 */
static int help_written(void)
{
    const int during = errno; /* a text longer than stdout's buffer fails while it is written (errno cleared before) */
    errno = 0;
    if (fflush(stdout) == 0 && !ferror(stdout))
        return 0;
    fprintf(stderr, "slewvop: write error on standard output: %s\n", strerror(errno ? errno : during ? during : EIO));
    return 1;
}

int sv_cli_main(int argc, char **argv)
{
    sv_init();
    if (argc < 2)
        return main_help(stderr), 1;
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0)
        return errno = 0, main_help(stdout), help_written();
    if (strcmp(argv[1], "--version") == 0)
        return errno = 0, printf("slewvop %s (GSL %s)\n", SV_VERSION, gsl_version), help_written();
    for (const command *c = commands; c->name; c++)
        if (strcmp(c->name, argv[1]) == 0) {
            opts o;
            current_options = c->options;
            int r = parse_opts(argc, argv, c, &o);
            if (r) {
                free(o.more);
                return r == 2 ? help_written() : 1;
            }
            int rc = 0;
            for (int i = 0; i < o.npos + o.nmore && !rc; i++)
                rc = out_is_input(&o, i < o.npos ? o.pos[i] : o.more[i - o.npos]);
            if (!rc && o.ledger)
                rc = out_is_input(&o, o.ledger);
            if (!rc) {
                sv_progress_enable(isatty(STDERR_FILENO)); /* work over 2 s: a progress line */
                rc = c->run(&o);
                sv_progress_done();
            }
            free(o.more);
            return rc;
        }
    fprintf(stderr, "slewvop: unknown command '%s' (see slewvop --help)\n", argv[1]);
    return 1;
}

const char *sv_cli_command(int i, const char **options, const char **formats)
{
    if (i < 0 || i >= (int)(sizeof commands / sizeof *commands) - 1)
        return NULL;
    if (options)
        *options = commands[i].options;
    if (formats)
        *formats = commands[i].formats;
    return commands[i].name;
}

const char *sv_cli_option(int i, int *has_value)
{
    if (i < 0 || i >= (int)(sizeof options / sizeof *options) - 1)
        return NULL;
    if (has_value)
        *has_value = options[i].has_value;
    return options[i].name;
}
