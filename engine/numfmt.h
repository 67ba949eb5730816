/* numfmt.h: printf's "%.Pg" and "%.Pf" of a double, byte for byte, without printf. Loss rows
 * print every window %.17g (a double reads back exactly from 17 digits), the analysis's CSVs
 * print %.10g and %.9f; glibc's printf takes ~3,000 instructions per number (multi-precision
 * arithmetic), these ~150. */
#ifndef TC_NUMFMT_H
#define TC_NUMFMT_H

#include <stddef.h>

/* The characters snprintf(buf, len, "%.*g", P, v) writes, written into buf, and their count
 * (len > 0; cut short as snprintf cuts them).
 * What this does not do itself (len < 32, P outside 1..17, magnitudes beyond 10^P or below
 * 10^(P-32), infinities, NaN, subnormals) is snprintf's. */
size_t numfmt_g(char *buf, size_t len, double v, int P);
/* The same for "%.*f", P from 0 to 17, len at least 48 (else snprintf). */
size_t numfmt_f(char *buf, size_t len, double v, int P);

#endif
