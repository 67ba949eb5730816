/* g17.h: printf's "%.17g" of a double, byte for byte, without printf. The loss rows of both
 * engines print every window this way (a double reads back exactly from 17 digits); glibc's
 * printf takes ~3,000 instructions per number (multi-precision arithmetic), this ~150. */
#ifndef TC_G17_H
#define TC_G17_H

#include <stddef.h>

/* The characters snprintf(buf, len, "%.17g", v) writes, written into buf (at least 32 bytes
 * when len is), and their count; what this does not do itself (very large or tiny magnitudes,
 * infinities, NaN) goes to snprintf. */
size_t g17_format(char *buf, size_t len, double v);

#endif
