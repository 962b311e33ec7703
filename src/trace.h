/* trace.h -- the method step by step, for teaching.
 *
 * Contract: sv_trace writes, for one solved case, each step of Butenin's
 * method headed by its equation numbers -- (17)-(19), (22), (27), (30)-(31),
 * (41)-(43), (44)-(45), initial amplitudes, (46)-(50), (51), (52)-(53) --
 * with its intermediate values and a one-line check (a residual computed
 * independently).  tex = 1 writes LaTeX for the report; else plain text.
 * It integrates the exact equations once for the check of (51). */
#ifndef SV_TRACE_H
#define SV_TRACE_H

#include "butenin.h"
#include "output.h"

int sv_trace(sv_buf *b, const sv_solution *s, int tex, sv_error *err);

#endif
