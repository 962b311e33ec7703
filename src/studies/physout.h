/* SPDX-License-Identifier: GPL-3.0-or-later */
/* physout.h -- units out (issue 28 item 2): a [physical] case's results in
 * an engineer's units beside the nondimensional ones, for solve, integrate,
 * analytic and compare (frequencies: results.h).
 *
 * Contract: every conversion is the one table of units.h (sv_out, k the
 * case's scale: Omega in rad/s, l in m; sv_physical_scale); the caller
 * writes the nondimensional output first, as it always was, and calls these
 * only for a [physical] case without --units nondim, so that a
 * nondimensional case and --units nondim keep their bytes.  Each function
 * appends to an sv_buf, never prints, never fails.
 *   state table  the columns of sv_buf_modes_table (output.h), then
 *                t_s psi_deg dpsi_deg_s tip_m dtip_m_s (one mode; with N
 *                modes the modal u_j are no tip deflection: t_s psi_deg
 *                dpsi_deg_s only)
 *   solve        text: a block "In physical units" after the closed form --
 *                the slew duration in s, each phase's frequencies in rad/s
 *                and Hz, its pitch constant in deg and tip constant in m,
 *                after the slew the pitch amplitude A_p* in deg and the tip
 *                amplitude l A_v* in m; tex: the same as a paragraph; JSON:
 *                the object's last key "physical" (Omega_rad_s, l_m,
 *                delta_theta_s, during {omega_p_rad_s, omega_p_hz,
 *                omega_v_rad_s, omega_v_hz, psi_const_deg, tip_const_m},
 *                after {the same, A_p_deg, tip_amplitude_m})
 *   compare      text: the four error rows again in deg and m (max, rms,
 *                max_during, max_after, amplitude); JSON: "physical" {end_s,
 *                psi_deg, tip_m, linear {psi_deg, tip_m}}; TSV: the columns
 *                t_s psi_num_deg psi_ana_deg psi_lin_deg tip_num_m tip_ana_m
 *                tip_lin_m after the seven of results.h (sv_results_compare
 *                with k). */
#ifndef SV_PHYSOUT_H
#define SV_PHYSOUT_H

#include "closed/butenin.h"
#include "results.h"
#include "base/output.h"
#include "model/units.h"

typedef enum { SV_PHYS_TEXT, SV_PHYS_TEX, SV_PHYS_JSON } sv_phys_layout;

void sv_physout_state_table(sv_buf *b, const sv_out_scale *k, const double *theta, const double *y, size_t n,
                            int modes);
/* JSON: b holds the solution's object (sv_print_json), its closing brace
   reopened for the key */
void sv_physout_solve(sv_buf *b, const sv_out_scale *k, const sv_solution *s, sv_phys_layout layout);
/* text: rows after the table; JSON: the key inserted into the object that
   starts at b->data + at (before its closing brace); TSV: nothing */
void sv_physout_compare(sv_buf *b, sv_cmp_format f, const sv_out_scale *k, double end, const sv_comparison *cmp,
                        size_t at);
/* insert sep ins before the last closing brace of the JSON object that
   starts at b->data + at, the white space before that brace kept after ins
   (the verdict and units out share it); out of memory: b->oom, so that
   sv_buf_commit refuses the output rather than write it without the key */
void sv_json_insert_key(sv_buf *b, size_t at, const char *sep, const char *ins);

#endif
