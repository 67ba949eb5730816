/* errmsg.h: the one shape of an input error, "FILE:LINE: field: what" ("FILE: field: what" when
 * the line is unknown), for every reader of a configuration file (net/scenario.c's shape; the
 * sweep spec reader uses this). */
#ifndef TC_ERRMSG_H
#define TC_ERRMSG_H

#include <stdarg.h>
#include <stddef.h>

/* Format into err[len]; line <= 0: unknown. Returns -1, the readers' failure value. */
int tc_err_at(char *err, size_t len, const char *file, int line, const char *field, const char *fmt,
              ...) __attribute__((format(printf, 6, 7)));
int tc_verr_at(char *err, size_t len, const char *file, int line, const char *field,
               const char *fmt, va_list ap) __attribute__((format(printf, 6, 0)));

#endif
