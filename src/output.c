#define _POSIX_C_SOURCE 200809L
#include "output.h"
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void sv_buf_init(sv_buf *b) { b->data = NULL; b->len = b->cap = 0; b->oom = 0; }
void sv_buf_free(sv_buf *b) { free(b->data); sv_buf_init(b); }

/* Room for need more bytes and a NUL; 0, or -1 (buffer marked failed). */
static int grow(sv_buf *b, size_t need)
{
    if (b->oom)
        return -1;
    if (b->len + need + 1 <= b->cap)
        return 0;
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + need + 1)
        cap *= 2;
    char *p = realloc(b->data, cap);
    if (!p) {
        b->oom = 1;
        return -1;
    }
    b->data = p;
    b->cap = cap;
    return 0;
}

void sv_buf_printf(sv_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if (grow(b, (size_t)n))
        return;
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void sv_buf_puts(sv_buf *b, const char *s)
{
    size_t n = strlen(s);
    if (grow(b, n))
        return;
    memcpy(b->data + b->len, s, n + 1);
    b->len += n;
}

int sv_buf_commit(const sv_buf *b, const char *path, sv_error *err)
{
    if (b->oom)
        return sv_fail(err, path && strcmp(path, "-") ? path : "-", 0, NULL, "out of memory building the output");
    if (!path || strcmp(path, "-") == 0) {
        if (b->len && fwrite(b->data, 1, b->len, stdout) != b->len)
            return sv_fail(err, "-", 0, NULL, "write error on standard output");
        if (fflush(stdout) != 0)
            return sv_fail(err, "-", 0, NULL, "write error on standard output");
        return 0;
    }
    size_t pl = strlen(path);
    char *tmp = malloc(pl + 16);
    if (!tmp)
        return sv_fail(err, path, 0, NULL, "out of memory");
    snprintf(tmp, pl + 16, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        return sv_fail(err, path, 0, NULL, "cannot create a temporary file beside it: %s", strerror(e));
    }
    size_t off = 0;
    while (off < b->len) {
        ssize_t w = write(fd, b->data + off, b->len - off);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            int e = errno;
            close(fd);
            unlink(tmp);
            free(tmp);
            return sv_fail(err, path, 0, NULL, "write error: %s", strerror(e));
        }
        off += (size_t)w;
    }
    if (fchmod(fd, 0644) != 0 || close(fd) != 0 || rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        free(tmp);
        return sv_fail(err, path, 0, NULL, "cannot write: %s", strerror(e));
    }
    free(tmp);
    return 0;
}

void sv_buf_state_table(sv_buf *b, const double *theta, double (*y)[4], size_t n)
{
    sv_buf_puts(b, "# theta psi dpsi u du\n");
    for (size_t j = 0; j < n; j++)
        sv_buf_printf(b, "%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n", theta[j], y[j][0], y[j][1], y[j][2], y[j][3]);
}

void sv_buf_modes_table(sv_buf *b, const double *theta, const double *y, size_t n, int modes)
{
    if (modes <= 1) {
        sv_buf_state_table(b, theta, (double (*)[4])(void *)y, n);
        return;
    }
    sv_buf_puts(b, "# theta psi dpsi");
    for (int j = 1; j <= modes; j++)
        sv_buf_printf(b, " u%d du%d", j, j);
    sv_buf_puts(b, "\n");
    size_t d = 2 + 2 * (size_t)modes;
    for (size_t r = 0; r < n; r++) {
        sv_buf_printf(b, "%.17g", theta[r]);
        for (size_t i = 0; i < d; i++)
            sv_buf_printf(b, "\t%.17g", y[r * d + i]);
        sv_buf_puts(b, "\n");
    }
}
