/* SPDX-License-Identifier: GPL-3.0-or-later */
/* digits.h -- what the printed closed form says, at its printed digits
 * (issue 27 item 3; solve --digits).
 *
 * solve's paper and tex layouts print the closed form's constants,
 * amplitudes, rates, frequencies and phases with N decimals (the paper's 4),
 * the slow form's polynomials with 10 significant digits.  A reader who
 * evaluates that text gets the closed form with every number rounded as
 * printed; sv_printed_eval is that evaluation (the printer's rounding: a
 * number below half a unit of the last decimal is 0, a term whose amplitude
 * rounds to zero is left out, terms.h), never the text parsed.
 *
 * sv_printed_error: the largest |printed - closed form| of psi and of u on n
 * evenly spaced points of [0, end], over the closed form's response there
 * (half its peak-to-peak).  sv_print_decimals: the default of solve
 * --digits, the fewest decimals from SV_PRINT_DEC_MIN (the paper's 4) to
 * SV_PRINT_DEC_MAX whose printed text stays within SV_PRINT_LIMIT of the
 * response in psi and u over one orbit (at least the slew and 1/12 orbit
 * after it), 20 points per period of the fastest printed frequency, 2001
 * to 200000 points; SV_PRINT_DEC_MAX where none does. */
#ifndef SV_DIGITS_H
#define SV_DIGITS_H

#include "closed/butenin.h"

#define SV_PRINT_LIMIT 0.005
#define SV_PRINT_DEC_MIN 4
#define SV_PRINT_DEC_MAX 12

/* psi, u of the text printed with dec decimals at theta */
void sv_printed_eval(const sv_solution *s, int dec, double theta, double pu[2]);
void sv_printed_error(const sv_solution *s, int dec, double end, long n, double rel[2]);
/* the span and points of the default's test */
void sv_print_span(const sv_solution *s, double *end, long *n);
int sv_print_decimals(const sv_solution *s);

/* No false zero (issue 28 item 3): a [physical] case's default.  The
   printer leaves out a term whose amplitude rounds to zero and prints a
   number below half a unit of its last decimal as 0: at dec decimals
   sv_print_false_zeros counts the nonzero numbers of the printed closed
   form (constants, amplitudes, shape factors, rates, frequencies, phases of
   every term, the dropped ones included) that would print as 0;
   sv_print_decimals_nonzero is the fewest decimals from `from` up to
   SV_PRINT_DEC_NONZERO_MAX with none (that maximum where some remain). */
#define SV_PRINT_DEC_NONZERO_MAX 17
int sv_print_false_zeros(const sv_solution *s, int dec);
int sv_print_decimals_nonzero(const sv_solution *s, int from);

#endif
