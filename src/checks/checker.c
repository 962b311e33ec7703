/* SPDX-License-Identifier: GPL-3.0-or-later */
#define _POSIX_C_SOURCE 200809L
/* checker.c -- printed versus computed (see checker.h). */
#include "checker.h"
#include "model/casekeys.h"
#include "closed/terms.h"
#include "base/textfile.h"
#include <errno.h>
#include <fnmatch.h>
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void sv_ledger_beside(const char *printed, const char *ledger_opt, char *ledger, size_t nledger, char *tag,
                      size_t ntag)
{
    const char *slash = strrchr(printed, '/');
    if (ledger_opt)
        snprintf(ledger, nledger, "%s", ledger_opt);
    else if (slash)
        snprintf(ledger, nledger, "%.*s/errata.tsv", (int)(slash - printed), printed);
    else
        snprintf(ledger, nledger, "errata.tsv");
    const char *base = slash ? slash + 1 : printed;
    snprintf(tag, ntag, "%.*s", (int)strcspn(base, "."), base);
}

int sv_ledger_read(const char *path, sv_ledger *L, sv_error *err)
{
    memset(L, 0, sizeof *L);
    struct stat st;
    if (stat(path, &st) != 0)
        return sv_fail(err, path, 0, NULL, "cannot open the errata ledger: %s", strerror(errno));
    char *text;
    size_t len;
    if (sv_read_text(path, SV_LEDGER_MAX_BYTES, "an errata ledger", &text, &len, err))
        return -1;
    int ln = 0, rc = 0;
    for (size_t pos = 0; pos < len && rc == 0;) {
        size_t e = pos;
        while (e < len && text[e] != '\n')
            e++;
        char line[4096];
        size_t n = e - pos < sizeof line - 1 ? e - pos : sizeof line - 1;
        memcpy(line, text + pos, n);
        line[n] = '\0';
        pos = e + 1;
        ln++;
        if (line[0] == '#' || line[0] == '\0' || strncmp(line, "id\t", 3) == 0)
            continue;
        char *fields[10] = {0};
        int nf = 0;
        char *p = line;
        while (nf < 10) {
            fields[nf++] = p;
            char *t = strchr(p, '\t');
            if (!t)
                break;
            *t = '\0';
            p = t + 1;
        }
        if (nf != 8 && nf != 10) {
            rc = sv_fail(err, path, ln, NULL, "expected 8 tab-separated columns (or 10, with source and source_reason), found %d", nf);
            break;
        }
        if (L->n >= SV_LEDGER_MAX) {
            rc = sv_fail(err, path, ln, NULL, "more than %d rows", SV_LEDGER_MAX);
            break;
        }
        sv_ledger_row *r = &L->r[L->n++];
        snprintf(r->id, sizeof r->id, "%s", fields[0]);
        snprintf(r->kind, sizeof r->kind, "%s", fields[1]);
        snprintf(r->covers, sizeof r->covers, "%s", fields[3]);
        snprintf(r->source, sizeof r->source, "%s", nf == 10 ? fields[8] : "");
        snprintf(r->reason, sizeof r->reason, "%s", nf == 10 ? fields[9] : "");
        r->line = ln;
    }
    free(text);
    return rc;
}

static const sv_ledger_row *ledger_lookup(const sv_ledger *L, const char *tag, const char *name)
{
    char full[96];
    snprintf(full, sizeof full, "%s.%s", tag, name);
    for (int i = 0; L && i < L->n; i++) {
        char pats[512];
        snprintf(pats, sizeof pats, "%s", L->r[i].covers);
        char *save = NULL;
        for (char *t = strtok_r(pats, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
            while (*t == ' ')
                t++;
            if (*t && fnmatch(t, full, 0) == 0)
                return &L->r[i];
        }
    }
    return NULL;
}

static void add_row(sv_check_result *o, const sv_ledger *L, const char *tag, const char *name,
                    const sv_pnum *pn, double computed, int line)
{
    if (o->oom)
        return;
    if (o->n >= o->cap) {
        int cap = o->cap ? 2 * o->cap : 128;
        sv_check_row *nr = realloc(o->row, (size_t)cap * sizeof *nr);
        if (!nr) {
            o->oom = 1;
            return;
        }
        o->row = nr;
        o->cap = cap;
    }
    sv_check_row *r = &o->row[o->n++];
    memset(r, 0, sizeof *r); /* has_range, lo, hi: set only by --with-printed-rates */
    snprintf(r->name, sizeof r->name, "%s", name);
    r->printed = pn->v;
    r->decimals = pn->decimals;
    r->line = line;
    r->raw = computed;
    if (sv_name_is_phase(name) && pn->present)
        computed = pn->v + remainder(computed - pn->v, 2 * M_PI);
    r->computed = computed;
    double unit = pow(10.0, -pn->decimals);
    r->units = (computed - pn->v) / unit;
    if (!gsl_finite(r->units))
        r->units = NAN; /* beyond any count of units: never a match; printed as '-' */
    if (pn->present && fabs(r->units) <= 0.5 + SV_MATCH_SLACK) {
        strcpy(r->verdict, "match");
        o->nmatch++;
        return;
    }
    const sv_ledger_row *lr = ledger_lookup(L, tag, name);
    if (lr) {
        snprintf(r->verdict, sizeof r->verdict, "%s", lr->id);
        r->why = lr;
        if (sv_check_row_open(r))
            o->nopen++;
        else
            o->nexplained++;
    } else {
        strcpy(r->verdict, "UNEXPLAINED");
        o->nunexplained++;
    }
}

/* Which computed term does a printed term stand for?  The nearest
 * frequency; between components of the same frequency (i = 4 and 6 share
 * Dalpha/Dtheta) the one nearest in amplitude plus phase, so that one
 * misprinted number does not change the identification. */
static void identify(const sv_solution *s, int after, int is_u, const sv_pterm *t, char *mode)
{
    const char *ph = after ? "after" : "during", *ex = is_u ? "u" : "psi";
    if (!t->has_sin) {
        strcpy(mode, "const");
        return;
    }
    const char *cands[] = {"p", "v", "f4", "f5", "f6", "f7", "f8", "f9"};
    int nc = after ? 2 : 8;
    double best = HUGE_VAL, bestd = HUGE_VAL;
    strcpy(mode, "?");
    for (int i = 0; i < nc; i++) {
        char nm[48];
        double f, g, a = 0;
        snprintf(nm, sizeof nm, "%s.%s.%s.freq", ph, ex, cands[i]);
        sv_quantity(s, nm, &f);
        snprintf(nm, sizeof nm, "%s.%s.%s.phase", ph, ex, cands[i]);
        sv_quantity(s, nm, &g);
        if (cands[i][0] == 'f') {
            snprintf(nm, sizeof nm, "%s.%s.%s.amp", ph, ex, cands[i]);
            sv_quantity(s, nm, &a);
        }
        double d = fabs(t->freq.v - f) / GSL_MAX_DBL(fabs(f), 1.0);
        double pv = t->phase.present ? t->phase.v : 0.0;
        double dist = fabs(remainder(pv - g, 2 * M_PI)) + (t->coef.present && cands[i][0] == 'f' ? fabs(t->coef.v - a) : 0);
        if (d < best - SV_MATCH_SLACK || (fabs(d - best) <= SV_MATCH_SLACK && dist < bestd)) {
            best = d;
            bestd = dist;
            strcpy(mode, cands[i]);
        }
    }
    if (best > 0.05)
        strcpy(mode, "?");
}

/* The rows of one printed term t of the [during|after] psi|u expression:
   its mode (the computed term it is; "?" when none), each of its numbers
   against ours.  mode: 8 bytes. */
static void check_term(const sv_solution *s, const sv_ledger *L, const char *tag, sv_check_result *o, int after, int is_u,
                       const sv_pterm *t, char *mode)
{
    const char *ph = after ? "after" : "during", *ex = is_u ? "u" : "psi";
    char base[40], nm[56];
    identify(s, after, is_u, t, mode);
    snprintf(base, sizeof base, "%s.%s.%s", ph, ex, mode);
    double v = NAN;
    if (strcmp(mode, "?") == 0) {
        /* not identified: each number is unexplained unless a ledger row names it */
        snprintf(nm, sizeof nm, "%s.unidentified", base);
        add_row(o, L, tag, nm, t->has_sin ? &t->freq : &t->coef, HUGE_VAL, t->line);
        /* and every other number of the term, so that none goes unlisted */
        const struct { const char *slot; const sv_pnum *n; } rest[] = {
            {"coef", t->has_sin ? &t->coef : NULL}, {"slope", &t->slope}, {"amp", &t->amp}, {"phase", &t->phase}};
        for (size_t r = 0; r < sizeof rest / sizeof rest[0]; r++)
            if (rest[r].n && rest[r].n->present) {
                snprintf(nm, sizeof nm, "%s.unidentified.%s", base, rest[r].slot);
                add_row(o, L, tag, nm, rest[r].n, HUGE_VAL, t->line);
            }
        return;
    }
    if (strcmp(mode, "const") == 0) {
        snprintf(nm, sizeof nm, "%s.%s.const", ph, ex);
        sv_quantity(s, nm, &v);
        add_row(o, L, tag, nm, &t->coef, v, t->line);
        return;
    }
    int forced = mode[0] == 'f' || mode[0] == 't';
    int own = !forced && ((mode[0] == 'p') == (is_u == 0));
    if (t->coef.present) {
        const char *slot = forced ? "amp" : t->has_group ? "coef" : own ? "amp" : "product";
        snprintf(nm, sizeof nm, "%s.%s", base, slot);
        sv_quantity(s, nm, &v);
        add_row(o, L, tag, nm, &t->coef, v, t->line);
    }
    if (t->has_group) {
        snprintf(nm, sizeof nm, "%s.slope", base);
        sv_quantity(s, nm, &v);
        add_row(o, L, tag, nm, &t->slope, v, t->line);
        snprintf(nm, sizeof nm, "%s.amp", base);
        sv_quantity(s, nm, &v);
        add_row(o, L, tag, nm, &t->amp, v, t->line);
    }
    snprintf(nm, sizeof nm, "%s.freq", base);
    sv_quantity(s, nm, &v);
    add_row(o, L, tag, nm, &t->freq, v, t->line);
    if (t->phase.present) {
        snprintf(nm, sizeof nm, "%s.phase", base);
        sv_quantity(s, nm, &v);
        add_row(o, L, tag, nm, &t->phase, v, t->line);
    }
}

int sv_check(const sv_solution *s, const sv_printed *p, const sv_ledger *L, const char *tag,
             sv_check_result *o, sv_error *err)
{
    memset(o, 0, sizeof *o);
    const sv_case *c = &s->c;
    /* the printed case header against the case file */
    for (int i = 0; i < p->nhdr; i++) {
        const sv_phdr *h = &p->hdr[i];
        const char *k = h->key;
        const sv_case_key *ck = sv_case_key_find(k);
        if (!ck) {
            sv_check_result_free(o);
            return sv_fail(err, NULL, h->line, k, "unknown header key");
        }
        double v = ck->unit == SV_UNIT_ANGLE && h->is_deg ? sv_case_key_get_deg(c, ck) : sv_case_key_get(c, ck);
        char nm[48];
        snprintf(nm, sizeof nm, "header.%s", k);
        add_row(o, L, tag, nm, &h->val, v, h->line);
    }
    /* the expressions */
    for (int after = 0; after < 2; after++)
        for (int is_u = 0; is_u < 2; is_u++) {
            const sv_pexpr *e = &p->e[after][is_u];
            if (!e->present)
                continue;
            const char *ph = after ? "after" : "during", *ex = is_u ? "u" : "psi";
            char seen[SV_PR_MAXTERMS][8];
            for (int j = 0; j < e->n; j++) {
                const sv_pterm *t = &e->t[j];
                check_term(s, L, tag, o, after, is_u, t, seen[j]);
            }
            /* computed terms that the paper does not print (at 4 decimals) */
            sv_term ct[SV_MAXTERMS];
            int nct = sv_terms(s, after, is_u, 4, ct);
            for (int k = 0; k < nct; k++) {
                int found = 0;
                for (int j = 0; j < e->n; j++)
                    found = found || strcmp(seen[j], ct[k].mode) == 0;
                if (found)
                    continue;
                char nm[56];
                snprintf(nm, sizeof nm, "%.6s.%.3s.%.5s.omitted", ph, ex, ct[k].mode);
                sv_pnum none = {NAN, 4, 0};
                add_row(o, L, tag, nm, &none, ct[k].coef, e->line);
            }
        }
    if (o->oom) {
        sv_check_result_free(o);
        return sv_fail(err, NULL, 0, NULL, "out of memory for the check table");
    }
    sv_check_recount(o);
    return 0;
}

void sv_check_result_free(sv_check_result *r)
{
    free(r->row);
    memset(r, 0, sizeof *r);
}

int sv_check_row_open(const sv_check_row *r)
{
    if (strcmp(r->verdict, "U1-inherited") == 0)
        return 1;
    return r->why && strcmp(r->why->kind, "open") == 0 && strcmp(r->verdict, r->why->id) == 0;
}

void sv_check_recount(sv_check_result *o)
{
    o->nmatch = o->nexplained = o->nopen = o->nunexplained = 0;
    o->ninputs = o->ninputs_match = o->ncomputed = o->ncomputed_match = 0;
    for (int i = 0; i < o->n; i++) {
        const sv_check_row *r = &o->row[i];
        int m = strcmp(r->verdict, "match") == 0;
        o->nmatch += m;
        int u = strcmp(r->verdict, "UNEXPLAINED") == 0, op = !m && !u && sv_check_row_open(r);
        o->nunexplained += u;
        o->nopen += op;
        o->nexplained += !m && !u && !op;
        if (!gsl_finite(r->printed))
            continue; /* an omitted term: no printed number */
        if (strncmp(r->name, "header.", 7) == 0) {
            o->ninputs++;
            o->ninputs_match += m;
            continue;
        }
        if (!gsl_finite(r->raw)) { /* not identified: a number of its own, no match */
            o->ncomputed++;
            continue;
        }
        /* the first printing of its quantity counts it; all printings decide */
        int first = 1, all = 1;
        for (int j = 0; j < o->n; j++) {
            const sv_check_row *q = &o->row[j];
            if (!gsl_finite(q->printed) || q->raw != r->raw ||
                strncmp(q->name, "header.", 7) == 0)
                continue;
            if (j < i)
                first = 0;
            all = all && strcmp(q->verdict, "match") == 0;
        }
        if (first) {
            o->ncomputed++;
            o->ncomputed_match += all;
        }
    }
}
