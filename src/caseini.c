/* caseini.c -- strict INI reader for case files (see caseini.h). */
#include "caseini.h"
#include "textfile.h"
#include <errno.h>
#include <gsl/gsl_math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum { U_NONE, U_ANGLE } unit_kind;

typedef struct {
    const char *section, *key;
    unit_kind unit;
    int line;      /* where it was set; 0 = not set */
    double value;  /* in the file's unit */
    int is_deg;
} field;

enum { F_EPS, F_EPSL, F_RV, F_J01, F_J02, F_J03, F_A0, F_DA, F_DT,
       F_PSI, F_DPSI, F_U, F_DU, F_N };

static void fields_init(field f[F_N])
{
    static const field init[F_N] = {
        {"spacecraft", "epsilon", U_NONE, 0, 0, 0},
        {"spacecraft", "length_ratio", U_NONE, 0, 0, 0},
        {"spacecraft", "r_v", U_NONE, 0, 0, 0},
        {"spacecraft", "J01", U_NONE, 0, 0, 0},
        {"spacecraft", "J02", U_NONE, 0, 0, 0},
        {"spacecraft", "J03", U_NONE, 0, 0, 0},
        {"slew", "alpha0", U_ANGLE, 0, 0, 0},
        {"slew", "delta_alpha", U_ANGLE, 0, 0, 0},
        {"slew", "delta_theta", U_ANGLE, 0, 0, 0},
        {"initial", "psi", U_ANGLE, 0, 0, 0},
        {"initial", "dpsi", U_NONE, 0, 0, 0},
        {"initial", "u", U_NONE, 0, 0, 0},
        {"initial", "du", U_NONE, 0, 0, 0},
    };
    memcpy(f, init, sizeof init);
}

static const char *sections[] = {"case", "spacecraft", "slew", "initial"};

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
    return s;
}

/* Parse "NUMBER [UNIT]".  Returns 0 or -1 with err. */
static int parse_value(const char *name, int line, field *f, const char *v, sv_error *err)
{
    const char *p = v;
    if (!(*p == '+' || *p == '-' || *p == '.' || (*p >= '0' && *p <= '9')))
        return sv_fail(err, name, line, f->key, "'%s' is not a number", v);
    if ((p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) ||
        ((p[0] == '+' || p[0] == '-') && p[1] == '0' && (p[2] == 'x' || p[2] == 'X')))
        return sv_fail(err, name, line, f->key, "'%s': hexadecimal numbers are not accepted", v);
    char *end;
    errno = 0;
    double x = strtod(p, &end);
    if (end == p)
        return sv_fail(err, name, line, f->key, "'%s' is not a number", v);
    if (errno == ERANGE || !gsl_finite(x))
        return sv_fail(err, name, line, f->key, "'%s' is not a finite number in range", v);
    while (*end == ' ' || *end == '\t')
        end++;
    if (f->unit == U_ANGLE) {
        if (*end == '\0')
            return sv_fail(err, name, line, f->key, "missing unit: write '%s deg' or '%s rad'", v, v);
        if (strcmp(end, "deg") == 0)
            f->is_deg = 1;
        else if (strcmp(end, "rad") == 0)
            f->is_deg = 0;
        else
            return sv_fail(err, name, line, f->key, "unknown unit '%s' (expected deg or rad)", end);
    } else if (*end != '\0') {
        return sv_fail(err, name, line, f->key, "unexpected text '%s' after the number", end);
    }
    f->value = x;
    return 0;
}

/* The physical ranges; on failure sets *key and why, returns -1. */
static int check_ranges(const sv_case *c, const char **key, char *why, size_t whylen)
{
    struct { const char *key; double v; double lo, hi; int lo_open; } r[] = {
        {"epsilon", c->eps, 0.0, 1.0, 1},
        {"length_ratio", c->eps_l, 0.0, 100.0, 1},
        {"r_v", c->r_v, 0.0, 1e4, 1},
        {"J01", c->J01, 0.0, 1e6, 1},
        {"J02", c->J02, 0.0, 1e6, 1},
        {"J03", c->J03, 0.0, 1e6, 1},
        {"alpha0", c->alpha0, -2 * M_PI, 2 * M_PI, 0},
        {"delta_alpha", c->dalpha, -2 * M_PI, 2 * M_PI, 0},
        {"delta_theta", c->dtheta, 0.0, 2 * M_PI, 1},
        {"psi", c->psi_init, -M_PI / 2, M_PI / 2, 0},
        {"dpsi", c->dpsi_init, -100.0, 100.0, 0},
        {"u", c->u_init, -1.0, 1.0, 0},
        {"du", c->du_init, -1000.0, 1000.0, 0},
    };
    for (size_t i = 0; i < sizeof r / sizeof r[0]; i++) {
        int bad = r[i].lo_open ? !(r[i].v > r[i].lo) : !(r[i].v >= r[i].lo);
        bad = bad || !(r[i].v <= r[i].hi);
        if (bad) {
            *key = r[i].key;
            snprintf(why, whylen, "value %.6g out of range %s%.6g, %.6g]%s", r[i].v,
                     r[i].lo_open ? "(" : "[", r[i].lo, r[i].hi,
                     (strcmp(r[i].key, "alpha0") == 0 || strcmp(r[i].key, "delta_alpha") == 0 ||
                      strcmp(r[i].key, "delta_theta") == 0 || strcmp(r[i].key, "psi") == 0)
                         ? " rad" : "");
            return -1;
        }
    }
    return 0;
}

int sv_case_validate(const char *name, const sv_case *c, sv_error *err)
{
    const char *key;
    char why[200];
    if (check_ranges(c, &key, why, sizeof why))
        return sv_fail(err, name, 0, key, "%s", why);
    return 0;
}

int sv_case_parse(const char *name, const char *text, size_t len, sv_radians_mode mode,
                  sv_case *c, sv_error *err)
{
    field f[F_N];
    fields_init(f);
    memset(c, 0, sizeof *c);
    int sec = -1, sec_line[4] = {0, 0, 0, 0}, title_line = 0;
    int lineno = 0;
    size_t pos = 0;
    char buf[1024];
    const char *nul = memchr(text, '\0', len);
    if (nul) {
        int ln = 1;
        for (const char *q = text; q < nul; q++)
            ln += *q == '\n';
        return sv_fail(err, name, ln, NULL, "binary file (a NUL byte)");
    }
    while (pos < len) {
        size_t e = pos;
        while (e < len && text[e] != '\n')
            e++;
        lineno++;
        size_t n = e - pos;
        if (n >= sizeof buf)
            return sv_fail(err, name, lineno, NULL, "line longer than %zu characters", sizeof buf - 1);
        memcpy(buf, text + pos, n);
        buf[n] = '\0';
        pos = e + 1;
        if (n > 0 && buf[n - 1] == '\r')
            buf[n - 1] = '\0';
        for (char *q = buf; *q; q++) {
            unsigned char ch = (unsigned char)*q;
            if (ch == ';' || ch == '#') { *q = '\0'; break; }
            if (ch < 32 && ch != '\t')
                return sv_fail(err, name, lineno, NULL, "control character 0x%02x", ch);
        }
        char *s = trim(buf);
        if (*s == '\0')
            continue;
        if (*s == '[') {
            size_t m = strlen(s);
            if (s[m - 1] != ']')
                return sv_fail(err, name, lineno, NULL, "syntax error: section header '%s' lacks ']'", s);
            s[m - 1] = '\0';
            char *nm = trim(s + 1);
            sec = -1;
            for (int i = 0; i < 4; i++)
                if (strcmp(nm, sections[i]) == 0)
                    sec = i;
            if (sec < 0)
                return sv_fail(err, name, lineno, nm, "unknown section (expected case, spacecraft, slew or initial)");
            if (sec_line[sec])
                return sv_fail(err, name, lineno, nm, "duplicate section (first at line %d)", sec_line[sec]);
            sec_line[sec] = lineno;
            continue;
        }
        char *eq = strchr(s, '=');
        if (!eq)
            return sv_fail(err, name, lineno, NULL, "syntax error: expected 'key = value' or '[section]', got '%s'", s);
        *eq = '\0';
        char *key = trim(s), *val = trim(eq + 1);
        if (*key == '\0')
            return sv_fail(err, name, lineno, NULL, "syntax error: empty key");
        if (sec < 0)
            return sv_fail(err, name, lineno, key, "key outside any section");
        if (*val == '\0')
            return sv_fail(err, name, lineno, key, "empty value");
        if (sec == 0) {
            if (strcmp(key, "title") != 0)
                return sv_fail(err, name, lineno, key, "unknown key in [case] (expected title)");
            if (title_line)
                return sv_fail(err, name, lineno, key, "duplicate key (first at line %d)", title_line);
            title_line = lineno;
            snprintf(c->title, sizeof c->title, "%s", val);
            continue;
        }
        int idx = -1;
        for (int i = 0; i < F_N; i++)
            if (strcmp(f[i].section, sections[sec]) == 0 && strcmp(f[i].key, key) == 0)
                idx = i;
        if (idx < 0)
            return sv_fail(err, name, lineno, key, "unknown key in [%s]", sections[sec]);
        if (f[idx].line)
            return sv_fail(err, name, lineno, key, "duplicate key (first at line %d)", f[idx].line);
        f[idx].line = lineno;
        if (parse_value(name, lineno, &f[idx], val, err))
            return -1;
    }
    for (int i = 0; i < F_N; i++) {
        if (!f[i].line) {
            int sl = 0;
            for (int s2 = 0; s2 < 4; s2++)
                if (strcmp(sections[s2], f[i].section) == 0)
                    sl = sec_line[s2];
            return sv_fail(err, name, sl ? sl : (lineno ? lineno : 1), f[i].key, "missing required key in [%s]", f[i].section);
        }
    }
    double v[F_N];
    for (int i = 0; i < F_N; i++)
        v[i] = (f[i].unit == U_ANGLE && f[i].is_deg) ? sv_deg_to_rad(f[i].value, mode) : f[i].value;
    c->eps = v[F_EPS]; c->eps_l = v[F_EPSL]; c->r_v = v[F_RV];
    c->J01 = v[F_J01]; c->J02 = v[F_J02]; c->J03 = v[F_J03];
    c->alpha0 = v[F_A0]; c->dalpha = v[F_DA]; c->dtheta = v[F_DT];
    c->psi_init = v[F_PSI]; c->dpsi_init = v[F_DPSI]; c->u_init = v[F_U]; c->du_init = v[F_DU];
    c->alpha0_deg = f[F_A0].is_deg ? f[F_A0].value : f[F_A0].value * 180.0 / M_PI;
    c->dalpha_deg = f[F_DA].is_deg ? f[F_DA].value : f[F_DA].value * 180.0 / M_PI;
    c->dtheta_deg = f[F_DT].is_deg ? f[F_DT].value : f[F_DT].value * 180.0 / M_PI;
    /* range checks, with the line of the offending key */
    const char *bad;
    char why[200];
    if (check_ranges(c, &bad, why, sizeof why)) {
        int bl = 0;
        for (int i = 0; i < F_N; i++)
            if (strcmp(f[i].key, bad) == 0)
                bl = f[i].line;
        return sv_fail(err, name, bl, bad, "%s", why);
    }
    return 0;
}

int sv_case_read(const char *path, sv_radians_mode mode, sv_case *c, sv_error *err)
{
    char *buf;
    size_t n;
    if (sv_read_text(path, SV_CASE_MAX_BYTES, "a case file", &buf, &n, err))
        return -1;
    int rc = sv_case_parse(path, buf, n, mode, c, err);
    free(buf);
    return rc;
}
