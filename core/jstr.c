/* jstr.c: JSON strings from C strings that may not be UTF-8 (jstr.h). */
#include "core/jstr.h"

#include <stdlib.h>
#include <string.h>

/* Length of the valid UTF-8 sequence at s (RFC 3629: no overlongs, no surrogates, at most
 * U+10FFFF), or 0. */
static size_t utf8_len(const unsigned char *s)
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

json_t *tc_jstr(const char *s)
{
    json_t *j = json_string(s);
    if (j) return j;
    /* not UTF-8 (a name cut at SC_NAME_MAX inside a character, or Latin-1 bytes): each bad
     * byte becomes U+FFFD, so the JSON stays valid and says where the name was damaged */
    size_t n = strlen(s);
    char *b = malloc(3 * n + 1), *o = b;
    if (!b) return NULL;
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        size_t k = utf8_len(p);
        if (k) {
            memcpy(o, p, k), o += k, p += k;
        } else {
            memcpy(o, "\xef\xbf\xbd", 3), o += 3, p++;
        }
    }
    *o = 0;
    j = json_string(b);
    free(b);
    return j;
}
