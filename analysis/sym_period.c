/* sym_period.c: exact period of the tail in O(M). The KMP failure function of the reversed
 * sequence gives, for every suffix of length k, its smallest period k - pi[k-1]. */
#include "analysis/sym.h"

#include <math.h>
#include <stdlib.h>

int sym_find_period(const uint32_t *s, size_t m, size_t min_match, struct sym_period *out)
{
    out->found = 0;
    out->period = out->tail = 0;
    out->transient = m;
    if (m < 2) return 0;
    size_t *pi = malloc(m * sizeof *pi);
    if (!pi) return -1;
    /* r[j] = s[m-1-j]: prefixes of r are the suffixes of s */
    pi[0] = 0;
    for (size_t j = 1; j < m; j++) {
        size_t k = pi[j - 1];
        while (k > 0 && s[m - 1 - j] != s[m - 1 - k])
            k = pi[k - 1];
        if (s[m - 1 - j] == s[m - 1 - k]) k++;
        pi[j] = k;
    }
    for (size_t k = 1; k <= m; k++) {
        size_t p = k - pi[k - 1];
        if (k >= 2 * p && k - p >= min_match) {
            out->found = 1;
            out->period = p;
            out->tail = k;
            out->transient = m - k;
        }
    }
    free(pi);
    return 0;
}

double sym_goy_log10_cells(double l, double K0, double K2)
{
    if (!(K2 > 0) || !(l > 0)) return NAN;
    return K0 / K2 * log10(8 / M_PI * l * l);
}
