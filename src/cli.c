#define _POSIX_C_SOURCE 200809L
/* cli.c -- argument parsing and the subcommands (see cli.h). */
#include "cli.h"
#include "butenin.h"
#include "caseini.h"
#include "checker.h"
#include "compare.h"
#include "trace.h"
#include "validity.h"
#include "printed.h"
#include "sweep.h"
#include "printer.h"
#include "integrator.h"
#include "output.h"
#include <errno.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_version.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SV_VERSION "1.0.0"

typedef struct {
    const char *cmd;
    const char *pos[4];
    int npos;
    sv_radians_mode rad;
    const char *to;
    long points;
    double tol;
    const char *stepper;
    const char *out;
    const char *format;
    int ascii;
    int linear;
    const char *ledger;
    const char *vary[2];
    int nvary;
    long jobs;
    int stats;
    long max_steps;
    sv_state_reading start;
} opts;

static int die(const char *fmt, const char *a, const char *b)
{
    fputs("slewvop: ", stderr);
    fprintf(stderr, fmt, a, b);
    fputc('\n', stderr);
    return 1;
}

static int fail(const sv_error *e)
{
    fprintf(stderr, "slewvop: %s\n", e->msg);
    return 1;
}

/* --format: dflt when not given, else one of the words of `allowed`
 * ("paper json tex"); an error message names them. */
static int pick_format(opts *o, const char *dflt, const char *allowed)
{
    if (!o->format) {
        o->format = dflt;
        return 0;
    }
    char words[64], msg[128] = "";
    snprintf(words, sizeof words, "%s", allowed);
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
    fprintf(stderr, "slewvop: %s: --format: '%s' is not %s\n", o->cmd, o->format, msg);
    return 1;
}

/* ---- help texts ---- */

static const char *help_main =
    "usage: slewvop COMMAND [ARGS] [OPTIONS]\n"
    "\n"
    "Reproduces 'Analytical Solution of Attitude Motion for Spacecraft with a\n"
    "Slewing Appendage': the exact pitch/vibration equations (12)-(15) and\n"
    "Butenin's closed-form solution (40)-(53).\n"
    "\n"
    "commands:\n"
    "  integrate CASE.ini   numerical solution of (12)-(15) as TSV\n"
    "  solve CASE.ini       Butenin's closed form: every coefficient, paper/json/tex\n"
    "  analytic CASE.ini    the closed form (51)/(52) evaluated, as TSV\n"
    "  check CASE.ini PRINTED  the paper's printed numbers against ours\n"
    "  compare CASE.ini     accuracy of the closed form against the numerics\n"
    "  trace CASE.ini       the method step by step, for teaching\n"
    "  sweep CASE.ini --vary KEY=FROM:TO:N  accuracy over a parameter grid\n"
    "\n"
    "'slewvop COMMAND --help' describes each command; --version the version.\n";

static const char *help_integrate =
    "usage: slewvop integrate CASE.ini [--radians paper|exact]\n"
    "         [--to slew|twelfth|orbit|THETA] [--points N] [--tol T]\n"
    "         [--stepper rk8pd|rkf45|rkck|msadams|msbdf] [-o FILE]\n"
    "\n"
    "Integrates the exact equations (12)-(13) during the slew and (14)-(15)\n"
    "after it with GSL's gsl_odeiv2 driver, split at theta = Delta theta.\n"
    "Writes TSV: '# theta psi dpsi u du', then N rows at evenly spaced theta\n"
    "from 0 to the end inclusive; psi is the total pitch (rad), theta the true\n"
    "anomaly (rad), dpsi = d psi/d theta, u the first-mode coordinate.\n"
    "\n"
    "  --radians paper|exact  deg values rounded to 4-decimal radians as the\n"
    "                         authors did (paper, default) or exact\n"
    "  --to END               slew (Delta theta), twelfth (pi/6, default),\n"
    "                         orbit (2 pi) or a number of radians > 0\n"
    "  --points N             rows, N >= 2 (default 1001)\n"
    "  --tol T                absolute and relative tolerance (default 1e-10)\n"
    "  --stepper S            GSL stepper (default rk8pd)\n"
    "  -o FILE                write FILE atomically instead of stdout\n"
    "  --max-steps N          step budget per phase (default 1e7); past it the\n"
    "                         integration fails with a message\n"
    "  --stats                print 'slewvop: stats: steps N failed N rhs N jac N'\n"
    "                         on stderr (the integrator's work)\n";

static const char *help_solve =
    "usage: slewvop solve CASE.ini [--radians paper|exact] [--format paper|json|tex]\n"
    "         [--ascii] [-o FILE]\n"
    "\n"
    "Derives Butenin's variation-of-parameters solution (Sections 4-5): psi0\n"
    "(17), C11..C24 (22), (27), the forcing table (30)-(31), omega_p, omega_v,\n"
    "alpha_p, alpha_v (41)-(43), A1i, A2i (44)-(45), the initial amplitudes,\n"
    "F1..G4 (49), the rates (50); after the slew psi0*, C*, D23*, A13*, A23*\n"
    "(53) and the free amplitudes from the state at theta = Delta theta.\n"
    "\n"
    "  --format paper  the closed forms (51), (52) as Section 6 prints them\n"
    "                  (default; 4 decimals, Unicode; --ascii for plain ASCII)\n"
    "  --format json   every coefficient (keys: inputs, during, after)\n"
    "  --format tex    coefficient tables and closed forms as LaTeX fragments\n"
    "  --radians       as for integrate (default paper)\n"
    "  --start velocity|derivative\n"
    "                  how the after-slew free amplitudes are read off (51) at\n"
    "                  theta = Delta theta: Butenin's velocity form (default;\n"
    "                  amplitudes and phases frozen, linear omega) or the full\n"
    "                  theta-derivative of (51).  Also for analytic, check,\n"
    "                  compare, trace.\n"
    "  -o FILE         write FILE atomically instead of stdout\n";

static const char *help_analytic =
    "usage: slewvop analytic CASE.ini [--radians paper|exact] [--to END] [--points N]\n"
    "         [--linear] [-o FILE]\n"
    "\n"
    "Evaluates the closed form (51) during and (52) after the slew; the same\n"
    "TSV layout as integrate ('# theta psi dpsi u du'; dpsi, du the exact\n"
    "theta-derivatives of the closed form).  --linear evaluates the linear\n"
    "solution (40) instead (no variation-of-parameters corrections).\n"
    "  --to, --points, --radians, -o  as for integrate\n";

static const char *help_check =
    "usage: slewvop check CASE.ini PRINTED [--radians paper|exact] [--ledger FILE]\n"
    "         [-o FILE]\n"
    "\n"
    "Reads the paper's printed expressions for a case (e.g. paper/case1.printed),\n"
    "matches each printed number to the coefficient it stands for and prints a\n"
    "TSV table: name, printed, computed, difference in units of the last printed\n"
    "digit, verdict: 'match' (within half a unit; phases modulo 2 pi), the id of\n"
    "the errata-ledger row that explains it, or UNEXPLAINED.  The ledger is\n"
    "errata.tsv beside PRINTED unless --ledger names another.  Exit status 1 if\n"
    "any number is UNEXPLAINED.\n";

static const char *help_compare =
    "usage: slewvop compare CASE.ini [--radians paper|exact] [--to END] [--points N]\n"
    "         [--tol T] [--stepper S] [--format text|json|tsv] [-o FILE]\n"
    "\n"
    "The closed form (51)/(52) and the linear solution (40) against the numerical\n"
    "solution of (12)-(15) on N evenly spaced points (default 2001) to END\n"
    "(default twelfth): for psi and u the max and RMS error, the max during and\n"
    "after the slew, the response amplitude (half the peak-to-peak of the\n"
    "numerical response) and max/amplitude.  --format tsv writes the series\n"
    "'# theta psi_num psi_ana psi_lin u_num u_ana u_lin' for plotting.\n";

static const char *help_trace =
    "usage: slewvop trace CASE.ini [--radians paper|exact] [--format text|tex] [-o FILE]\n"
    "\n"
    "Walks through Butenin's method for one case, step by step: each step headed\n"
    "by its equation numbers, with its intermediate values and a one-line check.\n";

static const char *help_sweep =
    "usage: slewvop sweep CASE.ini --vary KEY=FROM:TO:N [--vary KEY2=FROM:TO:N]\n"
    "         [--radians paper|exact] [-j N] [-o FILE]\n"
    "\n"
    "Solves and integrates the case at every point of a grid over one or two\n"
    "case values (N points from FROM to TO inclusive, in the case file's units:\n"
    "e.g. --vary delta_theta=5deg:10deg:4 --vary r_v=60:120:4) and writes TSV:\n"
    "a '#' header naming the columns (the varied values, then psi_max psi_rel\n"
    "u_max u_rel status), one row per point, the first KEY varying slowest.\n"
    "Errors are against the numerical solution over 1/12 orbit (401 points);\n"
    "_rel is max error over half the peak-to-peak of the numerical response.\n"
    "  -j N  worker threads (default: the number of cores); the output does\n"
    "        not depend on it.  A progress line goes to stderr on a terminal.\n";

/* ---- option parsing ---- */

typedef struct {
    const char *name;
    int has_value;
} optspec;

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

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || *end || errno || !gsl_finite(x))
        return -1;
    *v = x;
    return 0;
}

/* Returns 0 ok, 1 error printed, 2 help printed. */
static int parse_opts(int argc, char **argv, const optspec *spec, int maxpos, const char *help, opts *o)
{
    memset(o, 0, sizeof *o);
    o->cmd = argv[1];
    o->rad = SV_RAD_PAPER;
    o->points = 0; /* not given: each command has its default */
    o->tol = SV_DEFAULT_TOL;
    o->stepper = SV_DEFAULT_STEPPER;
    o->to = "twelfth";
    o->format = NULL;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(help, stdout);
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
            const optspec *sp = NULL;
            for (const optspec *p = spec; p->name; p++)
                if (strcmp(p->name, name) == 0)
                    sp = p;
            if (!sp)
                return die("%s: unknown option '%s' (see --help)", o->cmd, name);
            if (sp->has_value) {
                if (eq)
                    val = eq + 1;
                else if (i + 1 < argc)
                    val = argv[++i];
                else
                    return die("%s: %s: missing value", o->cmd, name);
            } else if (eq) {
                return die("%s: %s: takes no value", o->cmd, name);
            }
            if (strcmp(name, "--radians") == 0) {
                if (strcmp(val, "paper") == 0) o->rad = SV_RAD_PAPER;
                else if (strcmp(val, "exact") == 0) o->rad = SV_RAD_EXACT;
                else return die("%s: --radians: '%s' is not paper or exact", o->cmd, val);
            } else if (strcmp(name, "--to") == 0) {
                o->to = val;
            } else if (strcmp(name, "--points") == 0) {
                long n;
                if (parse_long(val, &n) || n < 2 || n > 100000000)
                    return die("%s: --points: '%s' is not an integer from 2 to 1e8", o->cmd, val);
                o->points = n;
            } else if (strcmp(name, "--tol") == 0) {
                double t;
                if (parse_double(val, &t) || !(t >= 1e-15) || t >= 1)
                    return die("%s: --tol: '%s' is not a number in [1e-15, 1)", o->cmd, val);
                o->tol = t;
            } else if (strcmp(name, "--stepper") == 0) {
                if (!sv_stepper_known(val))
                    return die("%s: --stepper: unknown stepper '%s' (rk8pd, rkf45, rkck, msadams, msbdf)", o->cmd, val);
                o->stepper = val;
            } else if (strcmp(name, "-o") == 0) {
                o->out = val;
            } else if (strcmp(name, "--format") == 0) {
                o->format = val;
            } else if (strcmp(name, "--ascii") == 0) {
                o->ascii = 1;
            } else if (strcmp(name, "--vary") == 0) {
                if (o->nvary >= 2)
                    return die("%s: --vary: at most two%s", o->cmd, "");
                o->vary[o->nvary++] = val;
            } else if (strcmp(name, "-j") == 0) {
                long j;
                if (parse_long(val, &j) || j < 1 || j > 64)
                    return die("%s: -j: '%s' is not an integer from 1 to 64", o->cmd, val);
                o->jobs = j;
            } else if (strcmp(name, "--ledger") == 0) {
                o->ledger = val;
            } else if (strcmp(name, "--start") == 0) {
                if (strcmp(val, "velocity") == 0) o->start = SV_STATE_VELOCITY;
                else if (strcmp(val, "derivative") == 0) o->start = SV_STATE_DERIVATIVE;
                else return die("%s: --start: '%s' is not velocity or derivative", o->cmd, val);
            } else if (strcmp(name, "--max-steps") == 0) {
                long n;
                if (parse_long(val, &n) || n < 1 || n > 1000000000)
                    return die("%s: --max-steps: '%s' is not an integer from 1 to 1e9", o->cmd, val);
                o->max_steps = n;
            } else if (strcmp(name, "--stats") == 0) {
                o->stats = 1;
            } else if (strcmp(name, "--linear") == 0) {
                o->linear = 1;
            }
        } else {
            if (o->npos >= maxpos)
                return die("%s: unexpected argument '%s' (see --help)", o->cmd, a);
            o->pos[o->npos++] = a;
        }
    }
    if (o->npos < maxpos)
        return die("%s: missing argument%s (see --help)", o->cmd, maxpos > 1 ? "s" : "");
    return 0;
}

/* Resolve --to against the case. */
static int resolve_end(const opts *o, const sv_case *c, double *end)
{
    if (strcmp(o->to, "slew") == 0) *end = c->dtheta;
    else if (strcmp(o->to, "twelfth") == 0) *end = M_PI / 6;
    else if (strcmp(o->to, "orbit") == 0) *end = 2 * M_PI;
    else {
        double t;
        if (parse_double(o->to, &t) || !(t > 0) || t > 1000 * M_PI)
            return die("%s: --to: '%s' is not slew, twelfth, orbit or a number of radians in (0, 1000 pi]", o->cmd, o->to);
        *end = t;
    }
    return 0;
}

static double *grid(double end, long n)
{
    double *t = malloc((size_t)n * sizeof *t);
    if (t)
        sv_theta_grid(end, (size_t)n, t);
    return t;
}

/* Parse the options of a command; returns 1 when the command must return at
 * once with *code (help printed, or an error). */
static int begin(int argc, char **argv, const optspec *spec, int npos, const char *help, opts *o, int *code)
{
    int r = parse_opts(argc, argv, spec, npos, help, o);
    *code = r == 2 ? 0 : 1;
    return r != 0;
}

/* Write the finished output (stdout or -o FILE, atomically) and free it. */
static int finish(const opts *o, sv_buf *b)
{
    sv_error e;
    int rc = sv_buf_commit(b, o->out, &e) ? fail(&e) : 0;
    sv_buf_free(b);
    return rc;
}

/* The theta grid of --to/--points (default 1001) and room for the states;
 * on failure prints the message and returns 1. */
static int alloc_grid(opts *o, double end, double **t, double (**y)[4])
{
    if (!o->points)
        o->points = 1001;
    *t = grid(end, o->points);
    *y = malloc((size_t)o->points * sizeof **y);
    if (!*t || !*y) {
        free(*t);
        free(*y);
        return die("%s: out of memory for %s points", o->cmd, "--points");
    }
    return 0;
}

/* ---- integrate ---- */

static int cmd_integrate(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--to", 1}, {"--points", 1}, {"--tol", 1},
                                   {"--stepper", 1}, {"-o", 1}, {"--stats", 0}, {"--max-steps", 1}, {NULL, 0}};
    opts o;
    int code;
    if (begin(argc, argv, spec, 1, help_integrate, &o, &code))
        return code;
    sv_case c;
    sv_error e;
    if (sv_case_read(o.pos[0], o.rad, &c, &e))
        return fail(&e);
    double end;
    if (resolve_end(&o, &c, &end))
        return 1;
    double *t;
    double (*y)[4];
    if (alloc_grid(&o, end, &t, &y))
        return 1;
    sv_integ_opts io = {o.stepper, o.tol, (unsigned long)o.max_steps};
    sv_integ_stats st;
    int rc = 0;
    if (sv_integrate(&c, &io, t, (size_t)o.points, y, &st, &e)) {
        char msg[1400];
        snprintf(msg, sizeof msg, "%s: %s", o.pos[0], e.msg);
        fprintf(stderr, "slewvop: %s\n", msg);
        rc = 1;
    } else {
        sv_buf b;
        sv_buf_init(&b);
        sv_buf_state_table(&b, t, y, (size_t)o.points);
        if (sv_buf_commit(&b, o.out, &e))
            rc = fail(&e);
        else if (o.stats)
            fprintf(stderr, "slewvop: stats: steps %lu failed %lu rhs %lu jac %lu\n", st.steps, st.failed, st.evals, st.jac);
        sv_buf_free(&b);
    }
    free(t);
    free(y);
    return rc;
}

/* ---- solve, analytic ---- */

/* Read the case and solve; on failure prints the message and returns 1. */
static void print_warnings(const char *file, const sv_solution *s)
{
    char w[8][256];
    int n = sv_validity_warnings(s, w, 8);
    for (int i = 0; i < n; i++)
        fprintf(stderr, "slewvop: warning: %s: %s\n", file, w[i]);
}

static int load_and_solve(const opts *o, sv_case *c, sv_solution *s)
{
    sv_error e;
    if (sv_case_read(o->pos[0], o->rad, c, &e))
        return fail(&e);
    sv_solve_opts so = {o->start};
    if (sv_solve(c, &so, s, &e)) {
        fprintf(stderr, "slewvop: %s: %s\n", o->pos[0], e.msg);
        return 1;
    }
    return 0;
}

/* begin(), then read and solve the case. */
static int begin_solved(int argc, char **argv, const optspec *spec, int npos, const char *help, opts *o,
                        sv_case *c, sv_solution *s, int *code)
{
    if (begin(argc, argv, spec, npos, help, o, code))
        return 1;
    *code = 1;
    return load_and_solve(o, c, s);
}

static int cmd_solve(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--format", 1}, {"--ascii", 0}, {"-o", 1}, {"--start", 1}, {NULL, 0}};
    opts o;
    int code;
    if (begin(argc, argv, spec, 1, help_solve, &o, &code))
        return code;
    if (pick_format(&o, "paper", "paper json tex"))
        return 1;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(&o, &c, &s))
        return 1;
    print_warnings(o.pos[0], &s);
    sv_buf b;
    sv_buf_init(&b);
    if (strcmp(o.format, "json") == 0)
        sv_print_json(&b, &s, o.rad);
    else if (strcmp(o.format, "tex") == 0)
        sv_print_tex(&b, &s, o.rad);
    else
        sv_print_paper(&b, &s, o.rad, o.ascii);
    return finish(&o, &b);
}

static int cmd_analytic(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--to", 1}, {"--points", 1}, {"--linear", 0},
                                   {"-o", 1}, {"--start", 1}, {NULL, 0}};
    opts o;
    sv_case c;
    static sv_solution s;
    int code;
    if (begin_solved(argc, argv, spec, 1, help_analytic, &o, &c, &s, &code))
        return code;
    double end;
    if (resolve_end(&o, &c, &end))
        return 1;
    double *t;
    double (*y)[4];
    if (alloc_grid(&o, end, &t, &y))
        return 1;
    for (long j = 0; j < o.points; j++)
        (o.linear ? sv_linear_form : sv_closed_form)(&s, t[j], y[j]);
    sv_buf b;
    sv_buf_init(&b);
    sv_buf_state_table(&b, t, y, (size_t)o.points);
    free(t);
    free(y);
    return finish(&o, &b);
}

/* ---- check ---- */

static int cmd_check(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--ledger", 1}, {"-o", 1}, {"--start", 1}, {NULL, 0}};
    opts o;
    sv_case c;
    static sv_solution s;
    int code;
    if (begin_solved(argc, argv, spec, 2, help_check, &o, &c, &s, &code))
        return code;
    static sv_printed p;
    static sv_ledger L;
    sv_error e;
    if (sv_printed_read(o.pos[1], &p, &e))
        return fail(&e);
    char ledger[1024], tag[64];
    const char *pr = o.pos[1], *slash = strrchr(pr, '/');
    if (o.ledger)
        snprintf(ledger, sizeof ledger, "%s", o.ledger);
    else if (slash)
        snprintf(ledger, sizeof ledger, "%.*s/errata.tsv", (int)(slash - pr), pr);
    else
        snprintf(ledger, sizeof ledger, "errata.tsv");
    const char *base = slash ? slash + 1 : pr;
    snprintf(tag, sizeof tag, "%.*s", (int)strcspn(base, "."), base);
    if (sv_ledger_read(ledger, &L, &e))
        return fail(&e);
    static sv_check_result res;
    if (sv_check(&s, &p, &L, tag, &res, &e)) {
        fprintf(stderr, "slewvop: %s:%s\n", o.pos[1], e.msg);
        return 1;
    }
    sv_buf b;
    sv_buf_init(&b);
    sv_buf_printf(&b, "# slewvop check %s %s (radians: %s; ledger %s)\n", o.pos[0], o.pos[1],
                  o.rad == SV_RAD_PAPER ? "paper" : "exact", ledger);
    sv_buf_puts(&b, "# name\tprinted\tcomputed\tdiff_units\tverdict\n");
    for (int i = 0; i < res.n; i++) {
        const sv_check_row *w = &res.row[i];
        if (gsl_finite(w->printed))
            sv_buf_printf(&b, "%s\t%.*f\t", w->name, w->decimals, w->printed);
        else
            sv_buf_printf(&b, "%s\t-\t", w->name);
        if (!gsl_finite(w->printed) && gsl_finite(w->computed))
            sv_buf_printf(&b, "%.*f\t-\t%s\n", w->decimals + 2, w->computed, w->verdict);
        else if (gsl_finite(w->computed))
            sv_buf_printf(&b, "%.*f\t%.1f\t%s\n", w->decimals + 2, w->computed, w->units == 0 ? 0.0 : w->units, w->verdict);
        else
            sv_buf_printf(&b, "-\t-\t%s\n", w->verdict);
    }
    sv_buf_printf(&b, "# summary %s: %d numbers: %d match, %d explained by the ledger, %d UNEXPLAINED\n", tag,
                  res.n, res.nmatch, res.nexplained, res.nunexplained);
    int rc = sv_buf_commit(&b, o.out, &e) ? fail(&e) : 0;
    sv_buf_free(&b);
    if (rc == 0 && res.nunexplained)
        rc = 1;
    return rc;
}

/* ---- compare, trace ---- */

static void jstats(sv_buf *b, const char *key, const sv_err_stats *s, int comma)
{
    sv_buf_printf(b, "\"%s\": {\"max\": %.6e, \"rms\": %.6e, \"max_during\": %.6e, \"max_after\": %.6e, "
                     "\"amplitude\": %.6e, \"relative\": %.6e}%s",
                  key, s->max, s->rms, s->max_during, s->max_after, s->amplitude, s->relative, comma ? ", " : "");
}

static void tstats(sv_buf *b, const char *label, const sv_err_stats *s)
{
    sv_buf_printf(b, "%-12s %11.3e %11.3e %11.3e %11.3e %11.3e %9.3f\n", label, s->max, s->rms, s->max_during,
                  s->max_after, s->amplitude, s->relative);
}

static int cmd_compare(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--to", 1}, {"--points", 1}, {"--tol", 1},
                                   {"--stepper", 1}, {"--format", 1}, {"-o", 1}, {"--start", 1}, {NULL, 0}};
    opts o;
    int code;
    if (begin(argc, argv, spec, 1, help_compare, &o, &code))
        return code;
    if (pick_format(&o, "text", "text json tsv"))
        return 1;
    if (!o.points)
        o.points = 2001;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(&o, &c, &s))
        return 1;
    print_warnings(o.pos[0], &s);
    double end;
    if (resolve_end(&o, &c, &end))
        return 1;
    sv_integ_opts io = {o.stepper, o.tol, 0};
    sv_comparison cmp;
    sv_error e;
    int keep = strcmp(o.format, "tsv") == 0;
    if (sv_compare(&s, &io, end, (size_t)o.points, keep, &cmp, &e)) {
        fprintf(stderr, "slewvop: %s: %s\n", o.pos[0], e.msg);
        return 1;
    }
    sv_buf b;
    sv_buf_init(&b);
    if (strcmp(o.format, "json") == 0) {
        sv_buf_printf(&b, "{\"case\": ");
        sv_buf_printf(&b, "\"%s\", \"end\": %.17g, \"points\": %ld, ", o.pos[0], end, o.points);
        jstats(&b, "psi", &cmp.psi, 1);
        jstats(&b, "u", &cmp.u, 1);
        sv_buf_puts(&b, "\"linear\": {");
        jstats(&b, "psi", &cmp.lin_psi, 1);
        jstats(&b, "u", &cmp.lin_u, 0);
        sv_buf_puts(&b, "}}\n");
    } else if (keep) {
        sv_buf_puts(&b, "# theta psi_num psi_ana psi_lin u_num u_ana u_lin\n");
        for (size_t j = 0; j < cmp.n; j++)
            sv_buf_printf(&b, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", cmp.theta[j], cmp.num[j][0],
                          cmp.ana[j][0], cmp.lin[j][0], cmp.num[j][2], cmp.ana[j][2], cmp.lin[j][2]);
        sv_comparison_free(&cmp);
    } else {
        sv_buf_printf(&b, "%s: closed form against the numerical solution, %ld points to theta = %.6g\n",
                      c.title[0] ? c.title : o.pos[0], o.points, end);
        sv_buf_printf(&b, "%-12s %11s %11s %11s %11s %11s %9s\n", "", "max", "rms", "max_during", "max_after",
                      "amplitude", "relative");
        tstats(&b, "psi (51-52)", &cmp.psi);
        tstats(&b, "u (51-52)", &cmp.u);
        tstats(&b, "psi (40)", &cmp.lin_psi);
        tstats(&b, "u (40)", &cmp.lin_u);
    }
    return finish(&o, &b);
}

static int cmd_trace(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--format", 1}, {"-o", 1}, {"--start", 1}, {NULL, 0}};
    opts o;
    int code;
    if (begin(argc, argv, spec, 1, help_trace, &o, &code))
        return code;
    if (pick_format(&o, "text", "text tex"))
        return 1;
    sv_case c;
    static sv_solution s;
    if (load_and_solve(&o, &c, &s))
        return 1;
    print_warnings(o.pos[0], &s);
    sv_buf b;
    sv_buf_init(&b);
    sv_error e;
    int rc = 0;
    if (sv_trace(&b, &s, strcmp(o.format, "tex") == 0, &e)) {
        fprintf(stderr, "slewvop: %s: %s\n", o.pos[0], e.msg);
        rc = 1;
    } else if (sv_buf_commit(&b, o.out, &e)) {
        rc = fail(&e);
    }
    sv_buf_free(&b);
    return rc;
}

/* ---- sweep ---- */

static int cmd_sweep(int argc, char **argv)
{
    static const optspec spec[] = {{"--radians", 1}, {"--vary", 1}, {"-j", 1}, {"-o", 1}, {NULL, 0}};
    opts o;
    int code;
    if (begin(argc, argv, spec, 1, help_sweep, &o, &code))
        return code;
    if (o.nvary == 0)
        return die("%s: --vary KEY=FROM:TO:N is required%s", o.cmd, "");
    sv_vary v[2];
    sv_error e;
    for (int k = 0; k < o.nvary; k++)
        if (sv_vary_parse(o.vary[k], &v[k], &e))
            return fail(&e);
    if (o.nvary == 2 && strcmp(v[0].key, v[1].key) == 0)
        return die("%s: --vary: '%s' given twice", o.cmd, v[0].key);
    sv_case c;
    if (sv_case_read(o.pos[0], o.rad, &c, &e))
        return fail(&e);
    long jobs = o.jobs ? o.jobs : sysconf(_SC_NPROCESSORS_ONLN);
    sv_buf b;
    sv_buf_init(&b);
    int rc = 0;
    if (sv_sweep(&c, o.rad, v, o.nvary, (int)(jobs > 0 ? jobs : 1), isatty(STDERR_FILENO), &b, &e))
        rc = fail(&e);
    else if (sv_buf_commit(&b, o.out, &e))
        rc = fail(&e);
    sv_buf_free(&b);
    return rc;
}

/* ---- dispatch ---- */

typedef struct {
    const char *name;
    int (*fn)(int, char **);
} command;

static const command commands[] = {
    {"integrate", cmd_integrate},
    {"solve", cmd_solve},
    {"analytic", cmd_analytic},
    {"check", cmd_check},
    {"compare", cmd_compare},
    {"trace", cmd_trace},
    {"sweep", cmd_sweep},
    {NULL, NULL},
};

int sv_cli_main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    if (argc < 2)
        return fputs(help_main, stderr), 1;
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0)
        return fputs(help_main, stdout), 0;
    if (strcmp(argv[1], "--version") == 0)
        return printf("slewvop %s (GSL %s)\n", SV_VERSION, gsl_version), 0;
    for (const command *c = commands; c->name; c++)
        if (strcmp(c->name, argv[1]) == 0)
            return c->fn(argc, argv);
    fprintf(stderr, "slewvop: unknown command '%s' (see slewvop --help)\n", argv[1]);
    return 1;
}
