/* sym_blocks.c: N(n), Shannon and Renyi block entropies from the word counts. The counts are
 * first reduced to a histogram (how many words occur c times): it has at most ~sqrt(2T)
 * entries, so the logs and powers cost nothing next to the scan. */
#include "analysis/sym.h"

#include <math.h>
#include <stdlib.h>

struct hist {
    uint64_t *mult;    /* mult[c]: number of distinct words seen c times, c <= T */
    uint64_t *touched; /* the c values with mult[c] > 0, in first-seen order */
    size_t ntouched;
    uint64_t distinct;
};

static void hist_add(uint64_t code, uint64_t count, void *ctx)
{
    (void)code;
    struct hist *h = ctx;
    if (h->mult[count]++ == 0) h->touched[h->ntouched++] = count;
    h->distinct++;
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Kq(n) from the histogram; sums run in increasing c so the result does not depend on the
 * order words were met. */
static double renyi(const struct hist *h, double T, double q)
{
    double acc = 0;
    if (q == 1) {
        for (size_t k = 0; k < h->ntouched; k++) {
            double c = (double)h->touched[k];
            acc += (double)h->mult[h->touched[k]] * c * log(c);
        }
        return log(T) - acc / T;
    }
    if (q == 0) return log((double)h->distinct);
    for (size_t k = 0; k < h->ntouched; k++) {
        double c = (double)h->touched[k];
        acc += (double)h->mult[h->touched[k]] * pow(c / T, q);
    }
    return log(acc) / (1 - q);
}

int sym_blocks(const struct sym_index *ix, int nmax, const double *q, int nq, struct sym_block *out)
{
    uint64_t m = sym_index_symbols(ix);
    if (nmax > sym_index_len(ix)) nmax = sym_index_len(ix);
    if (nmax < 1) return 0;
    struct hist h = {0};
    h.mult = calloc(m + 1, sizeof *h.mult);
    /* distinct count values c satisfy sum c <= m, so there are fewer than sqrt(2m) + 1 */
    size_t cap = (size_t)sqrt(2.0 * (double)m) + 2;
    h.touched = malloc(cap * sizeof *h.touched);
    if (!h.mult || !h.touched) {
        free(h.mult);
        free(h.touched);
        return -1;
    }
    for (int n = 1; n <= nmax; n++) {
        h.ntouched = 0;
        h.distinct = 0;
        sym_index_scan(ix, n, hist_add, &h);
        qsort(h.touched, h.ntouched, sizeof *h.touched, cmp_u64);
        struct sym_block *b = &out[n - 1];
        b->n = n;
        b->words = m - (uint64_t)n + 1;
        b->distinct = h.distinct;
        b->singles = h.mult[1];
        b->doubles = m >= 2 ? h.mult[2] : 0;
        b->possible = pow(sym_index_letters(ix), n);
        for (int k = 0; k < nq && k < SYM_MAX_Q; k++)
            b->renyi[k] = renyi(&h, (double)b->words, q[k]);
        for (size_t k = 0; k < h.ntouched; k++)
            h.mult[h.touched[k]] = 0;
    }
    free(h.mult);
    free(h.touched);
    return 0;
}
