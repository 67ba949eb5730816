/* scen_input.h: a scenario file read into memory within bounds, before libconfig sees it.
 *
 * libconfig 1.5 is quadratic in a token's length (a 1.6 MB string: 3 s), in adjacent strings
 * it concatenates, and in the members of one group (20,000: 10 s); it follows @include to any
 * file. A scanner of the libconfig grammar refuses, in one linear pass, anything beyond the
 * limits below, naming file:line and the limit. The limits leave several times the room of the
 * largest legitimate scenario (3,000 flows and their links written out in full: ~1.5 MB, lists of
 * ~6,000 entries, lines under 1 KB); docs/formats.md lists them. */
#ifndef TC_SCEN_INPUT_H
#define TC_SCEN_INPUT_H

#include <stddef.h>

#define SCI_MAX_BYTES (16L << 20) /* file size */
#define SCI_MAX_LINE (256L << 10) /* bytes in one line */
#define SCI_MAX_TOKEN 4096L       /* a string (adjacent strings joined) or a bare word */
#define SCI_MAX_DEPTH 32          /* nested groups, lists, arrays */
#define SCI_MAX_MEMBERS 1024      /* settings in one group (or at the top level) */
#define SCI_MAX_ELEMS 20000       /* entries of one list or array */
#define SCI_MAX_OVERRIDE 1000     /* bytes of one --set KEY=VALUE */

/* Reads FILE whole (NUL-terminated) into *buf, *len, and checks it. 0, or -1 with
 * "FILE[:LINE]: what" in err (*buf is then NULL). */
int sci_read(const char *file, char **buf, size_t *len, char *err, int errlen);

/* Checks a text already in memory (NAME for the messages): 0 or -1 with err. */
int sci_check(const char *name, const char *text, size_t len, char *err, int errlen);

#endif
