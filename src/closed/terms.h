/* SPDX-License-Identifier: GPL-3.0-or-later */
/* terms.h -- the closed forms (51), (52) as lists of printed terms, and the
 * names of the numbers in them.
 *
 * A term is  [coef] [(slope theta + amp)] [sin(freq theta + phase)]  or a
 * constant.  Every number of a term has a stable name, e.g.
 *   during.psi.const  during.psi.p.slope  during.u.p.coef  during.psi.f4.amp
 *   after.psi.v.product  after.u.v.phase
 * (p = pitch mode, v = vibration mode, fI = forcing component I = 4..9,
 * tK = (52)'s forced torus term K of the consistent improved form).
 * sv_quantity maps a name to the computed value; it is the single source of
 * truth for both the paper-format printer and the checker. */
#ifndef SV_TERMS_H
#define SV_TERMS_H

#include "butenin.h"

typedef struct {
    char mode[8];   /* "const", "p", "v", "f4".."f9", "t1".."t24" */
    int has_coef, has_group, has_sin;
    double coef, slope, amp, freq, phase;
    /* names of the numbers: coef (or product/amp), slope, amp, freq, phase */
    char ncoef[40], nslope[40], namp[40], nfreq[40], nphase[40];
} sv_term;

#define SV_MAXTERMS 32 /* const, two modes, six forced terms or SV_AFTER_NT torus terms */

/* Terms of one expression (after = 0 during, 1 after; is_u = 0 psi, 1 u),
   dropping terms whose amplitude rounds to zero at `decimals`. */
int sv_terms(const sv_solution *s, int after, int is_u, int decimals, sv_term out[SV_MAXTERMS]);

/* Value of a named number; returns 0, or -1 if the name is unknown. */
int sv_quantity(const sv_solution *s, const char *name, double *value);

/* Is a name a phase (compared modulo 2 pi)? */
int sv_name_is_phase(const char *name);

#endif
