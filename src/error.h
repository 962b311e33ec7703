/* error.h -- one error, one line: "FILE:LINE: KEY: reason".
 *
 * Contract: library functions never print and never exit; on failure they
 * fill an sv_error and return non-zero.  The CLI prints
 * "slewvop: <msg>" once and exits 1.  line = 0 means "no line";
 * key = "" means "no key". */
#ifndef SV_ERROR_H
#define SV_ERROR_H

#include <stddef.h>

typedef struct {
    char msg[1200];
} sv_error;

/* Format "FILE:LINE: KEY: reason" (parts omitted when file is NULL,
   line is 0 or key is NULL).  Always returns -1, for "return sv_fail(...)". */
int sv_fail(sv_error *err, const char *file, int line, const char *key,
            const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

#endif
