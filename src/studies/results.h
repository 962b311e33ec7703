/* SPDX-License-Identifier: GPL-3.0-or-later */
/* results.h -- the layouts of the command results that are not a solution
 * (printer.h prints the solution itself): check's verdict table and
 * compare's statistics.
 *
 * Contract: each function appends to an sv_buf, never prints, never fails;
 * the bytes are the command's documented output (src/cli/help.c, --help). */
#ifndef SV_RESULTS_H
#define SV_RESULTS_H

#include "checks/checker.h"
#include "compare.h"
#include "numerics/exact.h"
#include "numerics/linfreq.h"
#include "base/output.h"
#include "model/params.h"
#include "model/units.h"

/* check: "# slewvop check CASE PRINTED (radians: M; [constants: S; with
   printed rates; ]ledger L)", the column header, one row per number (name
   printed computed diff_units verdict [range], '-' for what is not finite),
   the "# summary" line and the "# count" line (the honest count: inputs, and
   computed numbers counted once).  consts: named when not "printed";
   printed_rates: the 'range' column of --with-printed-rates; why: a 'why'
   column (check --why) after the verdict, the ledger row's source and
   source_reason ('-' for a match); json: one JSON object instead (rows,
   summary, "constants"; "why" in each row with --why).  The summary line:
   "# summary TAG: N numbers: M match, E explained (ID n, ...), O open (ID n,
   ...)", then ", K UNEXPLAINED" only when K > 0. */
void sv_results_check(sv_buf *b, const char *casefile, const char *printedfile, sv_radians_mode mode,
                      const char *ledger, const char *tag, const sv_check_result *res, sv_consts_set consts,
                      int printed_rates, int json, int why);

typedef enum { SV_CMP_TEXT, SV_CMP_JSON, SV_CMP_TSV } sv_cmp_format;

/* compare: the text table, the JSON object or (when the series were kept)
   the TSV series.  name: the case title, or the case file when untitled
   (text); casefile: the case file (JSON, with "constants"); k: a
   [physical] case's units out (TSV: columns in s, deg and m appended,
   physout.h), NULL: none. */
void sv_results_compare(sv_buf *b, sv_cmp_format f, const char *casefile, const char *name, double end,
                        long points, const sv_comparison *cmp, sv_consts_set consts, const sv_out_scale *k);

/* slewvop frequencies: the after-slew linear frequencies of the exact
   equations of `model` (x, gyroscopic terms included, and its damping) and,
   when cf is not NULL, of the closed form's C*; modes (not NULL for --modes
   N > 1): the N + 1 frequencies of the N-mode model.  With modes, the JSON
   top level (psi_e, u_e, omega_p, omega_v, without_c) is the N-mode model's
   (its equilibrium and first two frequencies), as the command asked. */
/* The physical values of frequencies for a [physical] case (issue 28 item
   2): k the case's scale (units.h: Omega in rad/s, l in m): the frequencies
   per radian of theta times Omega in rad/s and Hz, their periods in s, the
   equilibrium pitch in deg and tip deflection l u_e in m.  Text: one line;
   JSON: the object's last key "physical" (b is the JSON object just
   written, its closing brace replaced). */
void sv_results_frequencies_physical(sv_buf *b, int json, const sv_out_scale *k, const sv_exact_linear *x);
void sv_results_frequencies(sv_buf *b, int json, const char *casefile, sv_eom_kind model, const sv_exact_linear *x,
                            const sv_linear *cf, const sv_linfreq *modes);

#endif
