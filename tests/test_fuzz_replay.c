/* test_fuzz_replay -- replays the fuzz corpora (seeds and every crash found,
 * kept as regression files) through both targets; built and run under
 * ASan/UBSan by `make test`.  One PASS line per file: the target returned
 * (a crash or sanitizer report fails the program). */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "fuzz/targets.c"
#include <dirent.h>
#include <stdio.h>

static void replay(const char *dir, int (*fn)(const uint8_t *, size_t), const char *tag)
{
    DIR *d = opendir(dir);
    if (!d) {
        char m[256];
        snprintf(m, sizeof m, "cannot open %s", dir);
        check_true(tag, 0, "fuzz corpus", m);
        return;
    }
    /* sorted, for a stable order */
    char *names[4096];
    int n = 0;
    struct dirent *ent;
    while ((ent = readdir(d)) && n < 4096)
        if (ent->d_name[0] != '.')
            names[n++] = strdup(ent->d_name);
    closedir(d);
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            if (strcmp(names[j], names[i]) < 0) {
                char *t = names[i]; names[i] = names[j]; names[j] = t;
            }
    for (int i = 0; i < n; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        FILE *f = fopen(path, "rb");
        static uint8_t buf[1 << 20];
        size_t len = f ? fread(buf, 1, sizeof buf, f) : 0;
        if (f)
            fclose(f);
        fn(buf, len);
        char label[1200];
        snprintf(label, sizeof label, "%s replays %s", tag, path);
        check_true(label, 1, "fuzz corpus replay", "no crash, no sanitizer report");
        free(names[i]);
    }
}

int main(void)
{
    replay("tests/fuzz/case", sv_fuzz_case, "case reader");
    replay("tests/fuzz/crashes", sv_fuzz_case, "case reader");
    replay("tests/fuzz/printed", sv_fuzz_printed, "printed parser");
    replay("tests/fuzz/crashes", sv_fuzz_printed, "printed parser");
    return check_done("test_fuzz_replay");
}
