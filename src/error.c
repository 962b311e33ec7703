#include "error.h"
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int sv_fail(sv_error *err, const char *file, int line, const char *key,
            const char *fmt, ...)
{
    if (!err)
        return -1;
    char head[600] = "";
    size_t n = 0;
    if (file) {
        if (line > 0)
            n += (size_t)snprintf(head + n, sizeof head - n, "%s:%d: ", file, line);
        else
            n += (size_t)snprintf(head + n, sizeof head - n, "%s: ", file);
    }
    if (key && key[0] && n < sizeof head)
        snprintf(head + n, sizeof head - n, "%s: ", key);
    char body[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    snprintf(err->msg, sizeof err->msg, "%s%s", head, body);
    return -1;
}
