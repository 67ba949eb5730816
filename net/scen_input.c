/* scen_input.c: bounded read and one-pass check of a scenario file (see scen_input.h). */
#include "net/scen_input.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct scan {
    const char *name;
    char *err;
    int errlen;
    long line;
};

static int fail(struct scan *s, const char *fmt, ...)
{
    char what[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(s->err, (size_t)s->errlen, "%s:%ld: %s (docs/formats.md, input limits)", s->name,
             s->line, what);
    return -1;
}

static int bare(unsigned char c)
{
    return c > ' ' && !strchr("\"#/{}()[]=:;,@", c);
}

int sci_check(const char *name, const char *t, size_t n, char *err, int errlen)
{
    struct scan s = {name, err, errlen, 1};
    struct level {
        char open;
        long count;
    } stack[SCI_MAX_DEPTH + 1] = {{0, 0}};
    int depth = 0;
    size_t line_start = 0, strrun = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)t[i];
        if (c == '\n') {
            s.line++;
            line_start = i + 1;
            continue;
        }
        if (i - line_start >= (size_t)SCI_MAX_LINE)
            return fail(&s, "line longer than %ld bytes", SCI_MAX_LINE);
        if (c == '\0') return fail(&s, "NUL byte: not a text file");
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') continue;
        if (c == '#' || (c == '/' && i + 1 < n && t[i + 1] == '/')) {
            while (i + 1 < n && t[i + 1] != '\n') {
                i++;
                if (t[i] == '\0') return fail(&s, "NUL byte: not a text file");
                if (i - line_start >= (size_t)SCI_MAX_LINE)
                    return fail(&s, "line longer than %ld bytes", SCI_MAX_LINE);
            }
            continue;
        }
        if (c == '/' && i + 1 < n && t[i + 1] == '*') {
            for (i += 2; i < n && !(t[i] == '*' && i + 1 < n && t[i + 1] == '/'); i++) {
                if (t[i] == '\0') return fail(&s, "NUL byte: not a text file");
                if (t[i] == '\n')
                    s.line++, line_start = i + 1;
                else if (i - line_start >= (size_t)SCI_MAX_LINE)
                    return fail(&s, "line longer than %ld bytes", SCI_MAX_LINE);
            }
            i++; /* on the closing '/' (or past the end: libconfig reports the open comment) */
            continue;
        }
        if (c == '"') {
            /* libconfig joins adjacent strings into one (quadratically): count them as one */
            for (i++; i < n && t[i] != '"'; i++) {
                if (t[i] == '\\' && i + 1 < n) i++, strrun++;
                if (t[i] == '\0') return fail(&s, "NUL byte: not a text file");
                if (t[i] == '\n')
                    s.line++, line_start = i + 1;
                else if (i - line_start >= (size_t)SCI_MAX_LINE)
                    return fail(&s, "line longer than %ld bytes", SCI_MAX_LINE);
                if (++strrun > (size_t)SCI_MAX_TOKEN)
                    return fail(&s, "string longer than %ld bytes", SCI_MAX_TOKEN);
            }
            continue;
        }
        strrun = 0;
        if (c == '@') return fail(&s, "@ directives (@include) are not accepted");
        if (bare(c)) {
            size_t b = i;
            while (i + 1 < n && bare((unsigned char)t[i + 1]))
                i++;
            if (i + 1 - b > (size_t)SCI_MAX_TOKEN)
                return fail(&s, "word longer than %ld bytes", SCI_MAX_TOKEN);
            if (i - line_start >= (size_t)SCI_MAX_LINE)
                return fail(&s, "line longer than %ld bytes", SCI_MAX_LINE);
            continue;
        }
        struct level *cur = &stack[depth];
        switch (c) {
        case '{':
        case '(':
        case '[':
            if (depth == SCI_MAX_DEPTH)
                return fail(&s, "nested deeper than %d groups or lists", SCI_MAX_DEPTH);
            stack[++depth] = (struct level){(char)c, 0};
            break;
        case '}':
        case ')':
        case ']':
            if (depth > 0) depth--; /* a mismatch is libconfig's syntax error to report */
            break;
        case '=':
        case ':':
            if ((cur->open == 0 || cur->open == '{') && ++cur->count > SCI_MAX_MEMBERS)
                return fail(&s, "more than %d settings in one group", SCI_MAX_MEMBERS);
            break;
        case ',':
            if ((cur->open == '(' || cur->open == '[') && ++cur->count >= SCI_MAX_ELEMS)
                return fail(&s, "more than %d entries in one list", SCI_MAX_ELEMS);
            break;
        default:
            break;
        }
    }
    return 0;
}

int sci_read(const char *file, char **buf, size_t *len, char *err, int errlen)
{
    *buf = NULL;
    FILE *fp = fopen(file, "rb");
    if (!fp) {
        snprintf(err, (size_t)errlen, "%s: cannot read: %s", file, strerror(errno));
        return -1;
    }
    /* read at most one byte past the limit: a huge file (or /dev/zero) costs no more */
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    while (b) {
        size_t got = fread(b + n, 1, cap - n, fp);
        n += got;
        if (n > (size_t)SCI_MAX_BYTES || got == 0) break;
        if (n == cap) {
            char *nb = realloc(b, 2 * cap + 1);
            if (!nb) {
                free(b);
                b = NULL;
                break;
            }
            b = nb;
            cap *= 2;
        }
    }
    int rd = ferror(fp) ? errno : 0;
    fclose(fp);
    if (!b || rd) {
        snprintf(err, (size_t)errlen, "%s: cannot read: %s", file,
                 b ? strerror(rd ? rd : EIO) : "out of memory");
        free(b);
        return -1;
    }
    if (n > (size_t)SCI_MAX_BYTES) {
        snprintf(
            err, (size_t)errlen,
            "%s: larger than %ld bytes, the limit of a scenario or sweep spec (docs/formats.md, "
            "input limits)",
            file, SCI_MAX_BYTES);
        free(b);
        return -1;
    }
    b[n] = '\0';
    if (sci_check(file, b, n, err, errlen)) {
        free(b);
        return -1;
    }
    *buf = b;
    *len = n;
    return 0;
}
