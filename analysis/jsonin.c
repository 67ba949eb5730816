/* jsonin.c: jansson fed through a counting reader that stops at JSONIN_MAX_BYTES. */
#include "analysis/jsonin.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

struct src {
    FILE *fp;
    size_t n, max;
    int over;
};

static size_t feed(void *buf, size_t len, void *data)
{
    struct src *s = data;
    size_t room = s->max - s->n;        /* s->n <= the limit: see below */
    if (len > room + 1) len = room + 1; /* one byte past the limit tells */
    size_t got = fread(buf, 1, len, s->fp);
    s->n += got;
    if (s->n > s->max) {
        s->over = 1;
        return (size_t)-1; /* jansson: a read error */
    }
    return got == 0 && ferror(s->fp) ? (size_t)-1 : got;
}

json_t *jsonin_load(const char *path, int *missing, char *err, size_t errlen)
{
    return jsonin_load_max(path, (size_t)JSONIN_MAX_BYTES, missing, err, errlen);
}

json_t *jsonin_load_max(const char *path, size_t max, int *missing, char *err, size_t errlen)
{
    *missing = 0;
    struct src s = {fopen(path, "rb"), 0, max, 0};
    if (!s.fp) {
        *missing = errno == ENOENT;
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return NULL;
    }
    /* a regular file beyond the bound is refused before parsing (jansson reads a 64 MiB string
     * in 2 s); the counting reader stays for pipes and files that grow while read */
    struct stat st;
    if (fstat(fileno(s.fp), &st) == 0 && S_ISREG(st.st_mode) && (uintmax_t)st.st_size > max) {
        fclose(s.fp);
        snprintf(err, errlen, "%s: larger than %zu bytes, the limit of this file", path, max);
        return NULL;
    }
    json_error_t je;
    json_t *j = json_load_callback(feed, &s, 0, &je);
    int rderr = ferror(s.fp);
    fclose(s.fp);
    if (s.over) {
        json_decref(j);
        snprintf(err, errlen, "%s: larger than %zu bytes, the limit of this file", path, max);
        return NULL;
    }
    if (!j) {
        if (rderr)
            snprintf(err, errlen, "%s: cannot read", path);
        else
            snprintf(err, errlen, "%s:%d: %s", path, je.line, je.text);
    }
    return j;
}
