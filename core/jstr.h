/* jstr.h: a JSON string from any C string. json_string() refuses bytes that are not UTF-8
 * (a scenario name cut at its size limit inside a character, Latin-1 file names), and a NULL
 * value silently drops the key or the whole json_pack object; here each bad byte becomes
 * U+FFFD instead, so every name reaches the JSON and the JSON stays valid. */
#ifndef TC_JSTR_H
#define TC_JSTR_H

#include <jansson.h>

json_t *tc_jstr(const char *s); /* NULL only when out of memory */

#endif
