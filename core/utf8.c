/* utf8.c: UTF-8 at byte limits (utf8.h). */
#include "core/utf8.h"

#include <string.h>

size_t tc_utf8_len(const unsigned char *s)
{
    unsigned c = s[0];
    size_t n = c < 0x80             ? 1
               : (c & 0xe0) == 0xc0 ? 2
               : (c & 0xf0) == 0xe0 ? 3
               : (c & 0xf8) == 0xf0 ? 4
                                    : 0;
    if (n <= 1 || (n == 2 && c < 0xc2) || (n == 4 && c > 0xf4)) return n == 1;
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xc0) != 0x80) return 0;
    if (n == 3 && ((c == 0xe0 && s[1] < 0xa0) || (c == 0xed && s[1] >= 0xa0))) return 0;
    if (n == 4 && ((c == 0xf0 && s[1] < 0x90) || (c == 0xf4 && s[1] >= 0x90))) return 0;
    return n;
}

size_t tc_utf8_prefix(const char *s, size_t max)
{
    size_t n = strlen(s);
    if (n <= max) return n;
    /* s[max] is the first byte dropped: while it continues a character, that character
     * started before the cut and goes too (at most 3 steps back for valid UTF-8) */
    size_t k = max;
    while (k > 0 && max - k < 4 && ((unsigned char)s[k] & 0xc0) == 0x80)
        k--;
    return max - k < 4 ? k : max; /* not UTF-8 there: a plain byte cut */
}

void tc_utf8_copy(char *dst, size_t size, const char *s)
{
    if (!size) return;
    size_t n = tc_utf8_prefix(s, size - 1);
    memcpy(dst, s, n);
    dst[n] = '\0';
}
