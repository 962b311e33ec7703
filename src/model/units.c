/* SPDX-License-Identifier: GPL-3.0-or-later */
/* units.c -- the units of [physical] case files (see units.h). */
#include "units.h"
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    sv_unit stored;   /* the key's unit */
    const char *word; /* as written in the file */
    double num, den;  /* stored value = x * num / den */
} unit_row;

/* each stored unit's own word first (the one "missing unit" suggests) */
static const unit_row rows[] = {
    {SV_UNIT_KG, "kg", 1, 1},       {SV_UNIT_KG, "t", 1000, 1},
    {SV_UNIT_M, "m", 1, 1},         {SV_UNIT_M, "km", 1000, 1},     {SV_UNIT_M, "mm", 1, 1000},
    {SV_UNIT_KM, "km", 1, 1},       {SV_UNIT_KM, "m", 1, 1000},     {SV_UNIT_KM, "mm", 1, 1000000},
    {SV_UNIT_KGM2, "kg m^2", 1, 1}, {SV_UNIT_NM2, "N m^2", 1, 1},   {SV_UNIT_HZ, "Hz", 1, 1},
};
#define NROWS (sizeof rows / sizeof rows[0])

int sv_unit_convert(sv_unit stored, const char *word, double x, double *out)
{
    for (size_t i = 0; i < NROWS; i++)
        if (rows[i].stored == stored && strcmp(rows[i].word, word) == 0) {
            *out = x * rows[i].num / rows[i].den;
            return 0;
        }
    return -1;
}

void sv_unit_words(sv_unit stored, char *buf, size_t n)
{
    size_t k = 0, count = 0;
    for (size_t i = 0; i < NROWS; i++)
        count += rows[i].stored == stored;
    buf[0] = '\0';
    for (size_t i = 0, j = 0; i < NROWS; i++) {
        if (rows[i].stored != stored)
            continue;
        j++;
        const char *sep = j == 1 ? "" : j == count ? " or " : ", ";
        int w = snprintf(buf + k, k < n ? n - k : 0, "%s%s", sep, rows[i].word);
        k += w > 0 ? (size_t)w : 0;
    }
}

int sv_duration_unit(const char *word, double x, double *seconds)
{
    static const struct { const char *w; double f; } d[] = {{"s", 1}, {"min", 60}, {"h", 3600}};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        if (strcmp(d[i].w, word) == 0) {
            *seconds = x * d[i].f;
            return 0;
        }
    return -1;
}

int sv_rate_unit(const char *word, double x, double *rad_per_s)
{
    if (strcmp(word, "rad/s") == 0)
        *rad_per_s = x;
    else if (strcmp(word, "deg/s") == 0)
        *rad_per_s = x * M_PI / 180;
    else
        return -1;
    return 0;
}

/* units out: value = x Omega^omega l^length mul / div, or for a period
   mul / (x Omega^omega) (units.h) */
typedef struct {
    sv_out_unit unit;
    const char *suffix, *word;
    int omega, length; /* powers of Omega and l: -1, 0 or 1 */
    double mul, div;
    int reciprocal;
} out_row;

static const out_row out_rows[] = {
    {SV_OUT_S, "_s", "s", -1, 0, 1, 1, 0},
    {SV_OUT_PERIOD_S, "_s", "s", 1, 0, 2 * M_PI, 1, 1},
    {SV_OUT_RAD_S, "_rad_s", "rad/s", 1, 0, 1, 1, 0},
    {SV_OUT_HZ, "_hz", "Hz", 1, 0, 1, 2 * M_PI, 0},
    {SV_OUT_DEG, "_deg", "deg", 0, 0, 180, M_PI, 0},
    {SV_OUT_DEG_S, "_deg_s", "deg/s", 1, 0, 180, M_PI, 0},
    {SV_OUT_M, "_m", "m", 0, 1, 1, 1, 0},
    {SV_OUT_M_S, "_m_s", "m/s", 1, 1, 1, 1, 0},
};

static const out_row *out_row_of(sv_out_unit unit)
{
    for (size_t i = 0; i < sizeof out_rows / sizeof out_rows[0]; i++)
        if (out_rows[i].unit == unit)
            return &out_rows[i];
    return &out_rows[0];
}

double sv_out(const sv_out_scale *k, sv_out_unit unit, double x)
{
    const out_row *r = out_row_of(unit);
    double v = x;
    if (r->length)
        v *= k->l;
    if (r->omega > 0)
        v *= k->Omega;
    else if (r->omega < 0)
        v /= k->Omega;
    return r->reciprocal ? r->mul / v / r->div : v * r->mul / r->div;
}

const char *sv_out_suffix(sv_out_unit unit) { return out_row_of(unit)->suffix; }
const char *sv_out_word(sv_out_unit unit) { return out_row_of(unit)->word; }
