/* textfile.c -- read a small input file whole (see textfile.h). */
#include "textfile.h"
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int sv_read_text(const char *path, size_t max, const char *what, char **data, size_t *len, sv_error *err)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return sv_fail(err, path, 0, NULL, "cannot open: %s", strerror(errno));
    if (S_ISDIR(st.st_mode))
        return sv_fail(err, path, 0, NULL, "is a directory, not %s", what);
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return sv_fail(err, path, 0, NULL, "cannot open: %s", strerror(errno));
    char *buf = malloc(max + 1);
    if (!buf) {
        fclose(fp);
        return sv_fail(err, path, 0, NULL, "out of memory");
    }
    size_t n = fread(buf, 1, max + 1, fp);
    int rerr = ferror(fp);
    fclose(fp);
    if (rerr || n > max) {
        free(buf);
        if (rerr)
            return sv_fail(err, path, 0, NULL, "read error");
        return sv_fail(err, path, 0, NULL, "file too large (over %zu bytes) for %s", max, what);
    }
    *data = buf;
    *len = n;
    return 0;
}
