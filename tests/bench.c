#define _POSIX_C_SOURCE 200809L
/* bench -- `make bench`: steps, right-hand-side evaluations and CPU time of
 * the integration of each case over a full orbit (not part of make test). */
#include "caseini.h"
#include "integrator.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

static double cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(void)
{
    const char *steppers[] = {"rk8pd", "rkf45", "msadams"};
    printf("%-8s %-5s %8s %8s %8s %10s\n", "stepper", "case", "steps", "failed", "rhs", "cpu_ms");
    for (int s = 0; s < 3; s++) {
        double total = 0;
        for (int k = 1; k <= 8; k++) {
            char path[64];
            snprintf(path, sizeof path, "cases/case%d.ini", k);
            sv_case c;
            sv_error e;
            if (sv_case_read(path, SV_RAD_PAPER, &c, &e)) {
                fprintf(stderr, "bench: %s\n", e.msg);
                return 1;
            }
            double t[2] = {0, 2 * M_PI}, y[2][4];
            sv_integ_opts o = {steppers[s], SV_DEFAULT_TOL};
            sv_integ_stats st;
            const int reps = 20;
            double t0 = cpu();
            for (int r = 0; r < reps; r++)
                if (sv_integrate(&c, &o, t, 2, y, &st, &e)) {
                    fprintf(stderr, "bench: %s: %s\n", path, e.msg);
                    return 1;
                }
            double ms = (cpu() - t0) / reps * 1e3;
            total += ms;
            printf("%-8s %-5d %8lu %8lu %8lu %10.3f\n", steppers[s], k, st.steps, st.failed, st.evals, ms);
        }
        printf("%-8s all 8 cases, one orbit each, tol %.0e: %.2f ms CPU\n", steppers[s], SV_DEFAULT_TOL, total);
    }
    return 0;
}
