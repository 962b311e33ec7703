/* SPDX-License-Identifier: GPL-3.0-or-later */
/* units.h -- the units a [physical] case file may be written in (issue 28
 * item 1), one table.
 *
 * Contract: every physical key of casekeys.h stores its value in one unit
 * (sv_case_key.unit: kg, m, km, kg m^2, N m^2, Hz); the file may write it in
 * any unit of the same dimension listed here, converted by an exact factor
 * num/den (the stored value is x * num / den, both factors small integers so
 * that 700000 m is exactly 700 km and 0.5 t exactly 500 kg):
 *   mass    kg, t
 *   length  m, km, mm          (stored in m, or in km for the altitude)
 * The slew duration of a [physical] case (delta_theta) is an angle of orbit
 * (deg, rad), a time (s, min, h) or a mean slew rate |Delta alpha| / t
 * (deg/s, rad/s); sv_duration_unit and sv_rate_unit give the factors to s
 * and rad/s.  Delta theta = Omega t (circular orbit: the true anomaly grows
 * at the orbit rate Omega = sqrt(mu/R^3), physical.h).  No allocation. */
#ifndef SV_UNITS_H
#define SV_UNITS_H

#include "casekeys.h"
#include <stddef.h>

/* x written in `word`, for a key stored in `stored`: 0 and *out in the
   stored unit, or -1 when word is not a unit of that dimension. */
int sv_unit_convert(sv_unit stored, const char *word, double x, double *out);

/* The words accepted for `stored`, for messages: "kg or t", "m, km or mm". */
void sv_unit_words(sv_unit stored, char *buf, size_t n);

/* A duration word: 0 and *seconds = x in s, or -1 (not s, min, h). */
int sv_duration_unit(const char *word, double x, double *seconds);

/* A rate word: 0 and *rad_per_s = x in rad/s, or -1 (not deg/s, rad/s). */
int sv_rate_unit(const char *word, double x, double *rad_per_s);

/* Units out (issue 28 item 2): a value of the paper's nondimensional
 * variables in an engineer's unit, one table for every command that prints
 * them.  theta is the orbit's true anomaly (rad), so a time is theta / Omega
 * and a rate per radian of theta is a rate per second times 1/Omega; u is the
 * tip deflection over the beam length l (physical.h):
 *   SV_OUT_S         theta -> t = theta / Omega                     s
 *   SV_OUT_PERIOD_S  a frequency w per rad of theta -> 2 pi/(w Omega) s
 *   SV_OUT_RAD_S     a frequency w -> w Omega                       rad/s
 *   SV_OUT_HZ        a frequency w -> w Omega / (2 pi)              Hz
 *   SV_OUT_DEG       psi (rad) -> psi 180 / pi                      deg
 *   SV_OUT_DEG_S     dpsi/dtheta -> dpsi/dtheta Omega 180 / pi      deg/s
 *   SV_OUT_M         u -> the tip deflection l u                    m
 *   SV_OUT_M_S       du/dtheta -> l Omega du/dtheta                 m/s
 * sv_out_suffix names the unit in JSON keys and TSV columns ("_hz", "_s",
 * "_deg", "_m", "_rad_s", "_deg_s", "_m_s"), sv_out_word in text ("Hz"). */
typedef enum {
    SV_OUT_S, SV_OUT_PERIOD_S, SV_OUT_RAD_S, SV_OUT_HZ, SV_OUT_DEG, SV_OUT_DEG_S, SV_OUT_M, SV_OUT_M_S
} sv_out_unit;

typedef struct {
    double Omega; /* the orbit rate, rad/s */
    double l;     /* the beam length, m (tip deflection for u = 1) */
} sv_out_scale;

double sv_out(const sv_out_scale *k, sv_out_unit unit, double x);
const char *sv_out_suffix(sv_out_unit unit);
const char *sv_out_word(sv_out_unit unit);

#endif
