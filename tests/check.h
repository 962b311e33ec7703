/* check.h -- GSL-style assertions for the test programs.
 * Each assertion prints one line:
 *   PASS name: observed X, expected Y, |diff| D <= tol T [source]
 *   FAIL name: observed X, expected Y, |diff| D > tol T [source]
 * and check_done() prints "<program>: N passed, M failed" and returns the
 * exit status.  tests/run.sh counts the PASS and FAIL lines. */
#ifndef SV_TEST_CHECK_H
#define SV_TEST_CHECK_H

#include "error.h"
#include <gsl/gsl_math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int check_npass, check_nfail;

/* The library's one setup (GSL errors returned, not aborted), before main:
   the test programs run the library as the CLI does. */
__attribute__((constructor)) static void check_init(void) { sv_init(); }

static inline void check_report(int ok, const char *name, const char *src, const char *fmt, ...)
{
    va_list ap;
    printf("%s %s: ", ok ? "PASS" : "FAIL", name);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf(" [%s]\n", src);
    if (ok) check_npass++; else check_nfail++;
}

/* |obs - exp| <= tol (absolute); NaN never passes. */
static inline void check_abs(const char *name, double obs, double exp, double tol, const char *src)
{
    double d = fabs(obs - exp);
    int ok = d <= tol;
    check_report(ok, name, src, "observed %.12g, expected %.12g, |diff| %.3g %s tol %.3g",
                 obs, exp, d, ok ? "<=" : ">", tol);
}

/* |obs - exp| <= tol * max(|exp|, tiny) (relative). */
static inline void check_rel(const char *name, double obs, double exp, double tol, const char *src)
{
    double d = fabs(obs - exp), s = fabs(exp) > 1e-300 ? fabs(exp) : 1e-300;
    int ok = d <= tol * s;
    check_report(ok, name, src, "observed %.12g, expected %.12g, rel diff %.3g %s tol %.3g",
                 obs, exp, d / s, ok ? "<=" : ">", tol);
}

/* obs < bound */
static inline void check_below(const char *name, double obs, double bound, const char *src)
{
    int ok = obs < bound;
    check_report(ok, name, src, "observed %.6g %s bound %.6g", obs, ok ? "<" : ">=", bound);
}

static inline void check_int(const char *name, long obs, long exp, const char *src)
{
    check_report(obs == exp, name, src, "observed %ld, expected %ld", obs, exp);
}

static inline void check_true(const char *name, int ok, const char *src, const char *what)
{
    check_report(ok, name, src, "%s", what);
}

/* A call that must succeed (return 0); msg: its error message.  Returns rc,
   so that a test can stop using a result it does not have. */
static inline int check_rc(const char *name, int rc, const char *msg)
{
    check_report(rc == 0, name, "return value", "returned %d%s%s", rc, rc ? ": " : "", rc ? msg : "");
    return rc;
}

static inline int check_done(const char *prog)
{
    printf("%s: %d passed, %d failed\n", prog, check_npass, check_nfail);
    return check_nfail ? 1 : 0;
}

#endif
