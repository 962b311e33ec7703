/* SPDX-License-Identifier: GPL-3.0-or-later */
/* terms.c -- the printed terms of (51), (52) and the names of their numbers. */
#include "terms.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int rounds_to_zero(double x, int decimals)
{
    return fabs(x) < 0.5 * pow(10.0, -decimals);
}

int sv_name_is_phase(const char *name)
{
    size_t n = strlen(name);
    return n > 6 && strcmp(name + n - 6, ".phase") == 0;
}

int sv_quantity(const sv_solution *s, const char *name, double *v)
{
    char ph[8], ex[8], mode[8], slot[12];
    if (sscanf(name, "%7[a-z].%7[a-z].%7[a-z0-9].%11[a-z]", ph, ex, mode, slot) != 4) {
        if (sscanf(name, "%7[a-z].%7[a-z].%7[a-z]", ph, ex, mode) == 3 && strcmp(mode, "const") == 0) {
            int u = strcmp(ex, "u") == 0;
            if (strcmp(ph, "during") == 0)
                *v = u ? sv_const_u_during(s) : sv_const_psi_during(s);
            else if (strcmp(ph, "after") == 0)
                *v = u ? s->a.A23 : s->a.lin.psi0 + s->a.A13;
            else
                return -1;
            return 0;
        }
        return -1;
    }
    int after = strcmp(ph, "after") == 0, u = strcmp(ex, "u") == 0;
    if (!after && strcmp(ph, "during") != 0) return -1;
    if (!u && strcmp(ex, "psi") != 0) return -1;
    const sv_during *d = &s->d;
    const sv_after *a = &s->a;
    if (mode[0] == 't') { /* (52)'s forced torus terms t1..t<nt> (butenin.h sv_after nt) */
        int t = atoi(mode + 1) - 1, ui = u ? 1 : 0;
        if (!after || t < 0 || t >= a->nt) return -1;
        if (strcmp(slot, "amp") == 0) *v = a->ta[ui][t];
        else if (strcmp(slot, "freq") == 0) *v = a->tw[t];
        else if (strcmp(slot, "phase") == 0) *v = a->tg[ui][t];
        else return -1;
        return 0;
    }
    if (mode[0] == 'f') {
        int i = atoi(mode + 1);
        if (after || i < 3 || i > 9) return -1;
        const sv_forcing *f = &d->f[i - 3];
        if (strcmp(slot, "amp") == 0) *v = u ? f->A2 : f->A1;
        else if (strcmp(slot, "freq") == 0) *v = f->omega;
        else if (strcmp(slot, "phase") == 0) *v = f->gamma;
        else return -1;
        return 0;
    }
    int p = strcmp(mode, "p") == 0;
    if (!p && strcmp(mode, "v") != 0) return -1;
    const sv_linear *L = after ? &a->lin : &d->lin;
    double amp = after ? (p ? a->A_p : a->A_v) : (p ? d->A_p0 : d->A_v0);
    double slope = after ? 0.0 : (p ? d->dA_p : d->dA_v);
    double freq = p ? L->omega_p + (after ? a->dgamma_p : d->dgamma_p) : L->omega_v + (after ? a->dgamma_v : d->dgamma_v);
    double phase = after ? (p ? a->gamma_p : a->gamma_v) : (p ? d->gamma_p0 : d->gamma_v0);
    /* the mode shape factor: 1 for the own coordinate, alpha_v / alpha_p across */
    double coef = p ? (u ? L->alpha_v : 1.0) : (u ? 1.0 : L->alpha_p);
    if (strcmp(slot, "coef") == 0) *v = coef;
    else if (strcmp(slot, "slope") == 0) *v = slope;
    else if (strcmp(slot, "amp") == 0) *v = amp;
    else if (strcmp(slot, "product") == 0) *v = coef * amp;
    else if (strcmp(slot, "freq") == 0) *v = freq;
    else if (strcmp(slot, "phase") == 0) *v = phase;
    else return -1;
    return 0;
}

static double q(const sv_solution *s, const char *name)
{
    double v = 0;
    sv_quantity(s, name, &v);
    return v;
}

/* a term A sin(w theta + g) of mode md ("f4".."f9", "t1".."t<nt>"): its
   numbers by name (ph.ex.md.amp, .freq, .phase); 1 unless its amplitude
   rounds to zero at dec decimals */
static int sine_term(const sv_solution *s, const char *ph, const char *ex, const char *md, int dec, sv_term *t)
{
    memset(t, 0, sizeof *t);
    snprintf(t->mode, sizeof t->mode, "%s", md);
    char base[24];
    snprintf(base, sizeof base, "%s.%s.%s", ph, ex, md);
    snprintf(t->ncoef, sizeof t->ncoef, "%s.amp", base);
    snprintf(t->nfreq, sizeof t->nfreq, "%s.freq", base);
    snprintf(t->nphase, sizeof t->nphase, "%s.phase", base);
    t->has_coef = t->has_sin = 1;
    t->coef = q(s, t->ncoef);
    t->freq = q(s, t->nfreq);
    t->phase = q(s, t->nphase);
    return !rounds_to_zero(t->coef, dec);
}

int sv_terms(const sv_solution *s, int after, int is_u, int dec, sv_term out[SV_MAXTERMS])
{
    const char *ph = after ? "after" : "during", *ex = is_u ? "u" : "psi";
    int n = 0;
    sv_term t;
    /* constant */
    memset(&t, 0, sizeof t);
    strcpy(t.mode, "const");
    snprintf(t.ncoef, sizeof t.ncoef, "%s.%s.const", ph, ex);
    t.has_coef = 1;
    t.coef = q(s, t.ncoef);
    if (!rounds_to_zero(t.coef, dec))
        out[n++] = t;
    /* the two free modes */
    for (int m = 0; m < 2; m++) {
        const char *md = m ? "v" : "p";
        memset(&t, 0, sizeof t);
        strcpy(t.mode, md);
        char base[24];
        snprintf(base, sizeof base, "%s.%s.%s", ph, ex, md);
        snprintf(t.nfreq, sizeof t.nfreq, "%s.freq", base);
        snprintf(t.nphase, sizeof t.nphase, "%s.phase", base);
        t.has_sin = 1;
        t.freq = q(s, t.nfreq);
        t.phase = q(s, t.nphase);
        int own = (m == 0) == (is_u == 0);
        char tmp[40];
        snprintf(tmp, sizeof tmp, "%s.slope", base);
        double slope = q(s, tmp);
        snprintf(tmp, sizeof tmp, "%s.coef", base);
        double coef = q(s, tmp);
        snprintf(tmp, sizeof tmp, "%s.amp", base);
        double amp = q(s, tmp);
        if (!after && !rounds_to_zero(slope, dec)) {
            t.has_group = 1;
            t.slope = slope;
            t.amp = amp;
            snprintf(t.nslope, sizeof t.nslope, "%s.slope", base);
            snprintf(t.namp, sizeof t.namp, "%s.amp", base);
            if (!own) {
                t.has_coef = 1;
                t.coef = coef;
                snprintf(t.ncoef, sizeof t.ncoef, "%s.coef", base);
                if (rounds_to_zero(coef, dec))
                    continue;
            }
        } else {
            t.has_coef = 1;
            t.coef = own ? amp : coef * amp;
            snprintf(t.ncoef, sizeof t.ncoef, "%s.%s", base, own ? "amp" : "product");
            if (rounds_to_zero(t.coef, dec))
                continue;
        }
        out[n++] = t;
    }
    /* (52)'s forced torus terms t1..t<nt> (the consistent improved form) */
    for (int k = 0; after && k < s->a.nt && n < SV_MAXTERMS; k++) {
        char md[16]; /* room for any int: -Wformat-truncation at -O1 */
        snprintf(md, sizeof md, "t%d", (k + 1) % 100);
        if (sine_term(s, ph, ex, md, dec, &t))
            out[n++] = t;
    }
    /* forced components i = 4..9 (i = 3 is in the constant) */
    for (int i = 4; !after && i <= 9; i++) {
        char md[16]; /* room for any int: -Wformat-truncation at -O1 */
        snprintf(md, sizeof md, "f%d", i);
        if (sine_term(s, ph, ex, md, dec, &t))
            out[n++] = t;
    }
    return n;
}
