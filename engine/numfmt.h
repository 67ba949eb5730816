/* numfmt.h: the number formats of the event streams (engine/trace.c), without printf on the
 * common path: printf's float formatting was the costliest part of a loss row at 3,000 flows.
 * Each writes exactly what the printf format in its comment writes (tests/test_numfmt.c
 * checks them against snprintf), into buf, and returns the length; no terminating NUL. */
#ifndef TC_NUMFMT_H
#define TC_NUMFMT_H

#include <stddef.h>
#include <stdint.h>

#include "core/time.h"

enum { FMT_G17_MAX = 32 }; /* room fmt_g17 needs */

size_t fmt_i64(char *buf, int64_t v);  /* "%" PRId64; room for 20 characters */
size_t fmt_time(char *buf, tc_time t); /* ns as seconds: "%" PRId64 ".%09" PRId64; room 32 */
size_t fmt_g17(char *buf, double v);   /* "%.17g" (reads back exactly); room FMT_G17_MAX */

/* The characters snprintf(buf, len, "%.*g", P, v) writes, written into buf, and their count
 * (len > 0; cut short as snprintf cuts them): any precision, for the analysis's CSVs (%.10g).
 * What this does not do itself (len < 32, P outside 1..17, magnitudes beyond 10^P or below
 * 10^(P-32), infinities, NaN, subnormals) is snprintf's. */
size_t numfmt_g(char *buf, size_t len, double v, int P);
/* The same for "%.*f", P from 0 to 17, len at least 48 (else snprintf). */
size_t numfmt_f(char *buf, size_t len, double v, int P);

#endif
