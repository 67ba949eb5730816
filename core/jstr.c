/* jstr.c: JSON strings from C strings that may not be UTF-8 (jstr.h). */
#include "core/jstr.h"
#include "core/utf8.h"

#include <stdlib.h>
#include <string.h>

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
        size_t k = tc_utf8_len(p);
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
