/* SPDX-License-Identifier: GPL-3.0-or-later */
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

#include "base/error.h"
#include "base/output.h"
#include "closed/butenin.h"
#include "compare.h"
#include "model/params.h"

#define SV_SWEEP_POINTS 401
#define SV_SWEEP_MAXN 100000

typedef struct {
    char key[32];
    double from, to;
    long n;
    int angle, is_deg;
    int phys;    /* a [physical] key (issue 28): its index in sv_physical_keys, the
                    values in its stored unit (kg, m, km, ...: units.h); else -1 */
    int seconds; /* delta_theta of a [physical] case as a slew duration in s */
} sv_vary;

/* The output of a grid (sweep --format): SV_SWEEP_TSV, as always (the
   default); SV_SWEEP_JSON {"keys": [...], "rows": [{...}]}; SV_SWEEP_TEXT the
   same table in aligned columns. */
typedef enum { SV_SWEEP_TSV = 0, SV_SWEEP_JSON = 1, SV_SWEEP_TEXT = 2 } sv_sweep_format;

int sv_vary_parse(const char *spec, sv_vary *v, sv_error *err);

/* Set one case value given in file units (is_deg for angles). */
int sv_case_set(sv_case *c, const char *key, double value, int is_deg, sv_radians_mode mode, sv_error *err);

typedef struct {
    sv_radians_mode mode;
    sv_form form;
    sv_eom_kind model;  /* the equations of the numerics (params.h); a model other than
                           paper adds a first line '# model: NAME' */
    sv_eom_kind closed_model; /* the closed form's model (the model row's closed_form: its own,
                           derived for full; or --closed-model), named on the '# model:'
                           line (', closed form NAME') when it is not the row's */
    long points;        /* points per comparison; 0: automatic (see above) */
    int jobs, progress; /* worker threads; a progress line on stderr */
    long random;        /* 0: the grid of v; N: N random spacecraft (randcase.h) */
    unsigned long seed; /* of --random */
    sv_sweep_format format; /* of the grid (--random: TSV only) */
    double end;         /* sweep --to: compare (and judge the warnings) over [0, end]; 0: the
                           default, pi/6 for the grid, delta_theta + pi/6 for --random */
    long *capped;       /* out, may be NULL: the points whose self-chosen count was cut to
                           SV_COMPARE_MAX_POINTS (compare.h) */
    int units_out;      /* units out (issue 28 item 2): a [physical] case without --units
                           nondim; the grid's rows then end with psi_max_deg tip_max_m, the
                           max errors of psi in deg and of the tip deflection l u in m (the
                           point's own l: units.h, sv_physical_scale) -- TSV columns after
                           status, JSON keys after "status", text columns; '-' or null where
                           the point has no errors.  0: the output as it was */
} sv_sweep_opts;

/* The grid of v (nv = 1, 2), or with o->random the measured warning rule:
 * N random spacecraft, each solved, compared with the numerics from 0 to
 * delta_theta + pi/6, judged bad or good (sv_closed_form_bad) and checked for
 * warnings (sv_validity_check); one row per spacecraft (its case values, the
 * relative errors, bad, the warning codes, the status) and a last line
 * "# summary: ..." with the share of bad closed forms warned about (catch)
 * and of good ones warned about (false flags).
 * The samples of a random spacecraft: 20 per period of the closed form's
 * fastest component (sv_compare_points), at least SV_SWEEP_POINTS, at most
 * SV_RANDOM_MAX_POINTS.  Where that is above SV_RANDOM_FIRST_POINTS (closed
 * forms with a frequency of thousands per radian: a stiff beam, or a
 * divergent frequency correction of (52)) the comparison is first made on
 * SV_RANDOM_FIRST_POINTS samples; its verdict stands when it is clear by
 * the factor SV_RANDOM_MARGIN (an error above SV_RANDOM_MARGIN x
 * SV_BAD_FRACTION of its response: bad; both below SV_BAD_FRACTION /
 * SV_RANDOM_MARGIN: good), and the row then holds those errors; otherwise
 * the comparison is made again on the full count (tests/test_sweep.c).
 * (Issue 20: the fewer samples cut the report's seven sweeps from 88 s to
 * 56 s of CPU.  Against the full count, on 11 sweeps of 400 -- seeds 1-3 of
 * the paper model and of the corrected form, seeds 1-2 of derived and full
 * -- 38-53 rows of 400 change their errors, by at most 2.0 %, and no verdict,
 * warning or status changes.)
 * --form improved (issue 26.5, 26.6): a point where the slow form was not
 * built holds the paper form's numbers; its --vary row says "paper-form" in
 * place of "ok", and a last line "# form improved: ..." counts those and
 * the points that kept the first-order after-slew rates (the torus did not
 * converge), for --vary and --random alike.  The grid's self-chosen sample
 * count is capped at SV_COMPARE_MAX_POINTS (o->capped counts it). */
int sv_sweep(const sv_case *base, const sv_vary *v, int nv, const sv_sweep_opts *o, sv_buf *out, long *coarse,
             sv_error *err);

#define SV_RANDOM_MAX_STEPS 2000000
#define SV_RANDOM_MAX_POINTS 200000
#define SV_RANDOM_FIRST_POINTS 20000
#define SV_RANDOM_MARGIN 1.5

/* Is the verdict of cmp clear by the factor SV_RANDOM_MARGIN (above)? bad
   at SV_BAD_FRACTION x SV_RANDOM_MARGIN, or good at SV_BAD_FRACTION /
   SV_RANDOM_MARGIN (sv_closed_form_bad_by, validity.h). */
int sv_sweep_verdict_clear(const sv_comparison *cmp);

#endif
