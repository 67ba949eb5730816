/* errmsg.c: "FILE:LINE: field: what" (errmsg.h). */
#include "core/errmsg.h"

#include <stdio.h>

int tc_verr_at(char *err, size_t len, const char *file, int line, const char *field,
               const char *fmt, va_list ap)
{
    char msg[512];
    vsnprintf(msg, sizeof msg, fmt, ap);
    if (line > 0)
        snprintf(err, len, "%s:%d: %s: %s", file, line, field, msg);
    else
        snprintf(err, len, "%s: %s: %s", file, field, msg);
    return -1;
}

int tc_err_at(char *err, size_t len, const char *file, int line, const char *field, const char *fmt,
              ...)
{
    va_list ap;
    va_start(ap, fmt);
    tc_verr_at(err, len, file, line, field, fmt, ap);
    va_end(ap);
    return -1;
}
