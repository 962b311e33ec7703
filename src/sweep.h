/* sweep.h -- grids over one or two case values, solving and integrating at
 * every point.
 *
 * --vary KEY=FROM:TO:N : N >= 1 points from FROM to TO inclusive, in the case
 * file's units (angles need deg or rad, e.g. delta_theta=5deg:10deg:4) and
 * number syntax.  Every grid value must be finite and inside its key's range
 * (casekeys.h), else sv_sweep fails "--vary: KEY: grid point I of N (V): value
 * V out of range ..." before any point is solved, as the case reader would.
 * Each point: the case with the varied values (degrees converted with the
 * --radians mode), validated, solved, and compared with the numerical
 * solution over 1/12 orbit (points: SV_SWEEP_POINTS, or more when needed
 * for 20 per period of the fastest component (sv_compare_points); a given
 * points > 0 is used as it is, and *coarse counts the grid points where it
 * is below that need).  Rows come out in grid
 * order (first KEY slowest) whatever the number of worker threads, so the
 * output bytes do not depend on -j.  A point that is degenerate gets its
 * reason in the status column and '-' for its errors. */
#ifndef SV_SWEEP_H
#define SV_SWEEP_H

#include "error.h"
#include "output.h"
#include "butenin.h"
#include "params.h"

#define SV_SWEEP_POINTS 401
#define SV_SWEEP_MAXN 100000

typedef struct {
    char key[32];
    double from, to;
    long n;
    int angle, is_deg;
} sv_vary;

int sv_vary_parse(const char *spec, sv_vary *v, sv_error *err);

/* Set one case value given in file units (is_deg for angles). */
int sv_case_set(sv_case *c, const char *key, double value, int is_deg, sv_radians_mode mode, sv_error *err);

/* model: the equations of the numerics (params.h); the closed form is the
   paper's for paper, the derived one for derived and full.  A model other
   than paper adds a first line '# model: NAME'. */
int sv_sweep(const sv_case *base, sv_radians_mode mode, sv_form form, sv_eom_kind model, const sv_vary *v, int nv,
             long points, int jobs, int progress, sv_buf *out, long *coarse, sv_error *err);

#endif
