/* utf8.h: UTF-8 at byte limits. Names live in fixed-size arrays; a name cut inside a character
 * is no longer UTF-8 (JSON refuses it, tc_jstr would show U+FFFD), so cuts go back to the
 * start of the character. */
#ifndef TC_UTF8_H
#define TC_UTF8_H

#include <stddef.h>

/* Length of the valid UTF-8 sequence at s (RFC 3629: no overlongs, no surrogates, at most
 * U+10FFFF), or 0 when s does not start one. */
size_t tc_utf8_len(const unsigned char *s);
/* Bytes of s to keep so that at most max bytes remain and no character is cut: strlen(s) when
 * it fits, else the last character boundary at or before max. */
size_t tc_utf8_prefix(const char *s, size_t max);
/* Copy s into dst[size], cut at a character boundary (tc_utf8_prefix(s, size - 1)). */
void tc_utf8_copy(char *dst, size_t size, const char *s);

#endif
