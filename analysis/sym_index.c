/* sym_index.c: one radix sort of the longest words; shorter words are counted as prefixes.
 * This replaces a sort per length: 10^6 symbols, every n <= 20, in one sort plus 20 scans. */
#include "analysis/sym.h"

#include <stdlib.h>
#include <string.h>

struct sym_index {
    int L, b, len;
    size_t m;
    uint64_t *code; /* words of length len at positions 0..m-len, sorted */
    size_t ncode;
    uint64_t tail[SYM_MAX_LEN];  /* words at m-len+1..m-1, zero padded to len, sorted */
    int tail_avail[SYM_MAX_LEN]; /* symbols actually present in each tail word */
    int ntail;
};

int sym_bits(int L)
{
    int b = 1;
    while ((1ULL << b) < (unsigned long long)L)
        b++;
    return b;
}

int sym_max_len(int L)
{
    return 64 / sym_bits(L);
}

/* LSD radix sort, 11-bit digits; a digit whose value is the same in every key is skipped. */
static int radix_sort(uint64_t *a, size_t n, int bits)
{
    enum { D = 11, R = 1 << D };
    int passes = (bits + D - 1) / D;
    if (n < 2 || passes == 0) return 0;
    size_t(*hist)[R] = calloc((size_t)passes, sizeof *hist);
    uint64_t *tmp = malloc(n * sizeof *tmp);
    if (!hist || !tmp) {
        free(hist);
        free(tmp);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        for (int p = 0; p < passes; p++)
            hist[p][(a[i] >> (p * D)) & (R - 1)]++;
    uint64_t *src = a, *dst = tmp;
    for (int p = 0; p < passes; p++) {
        size_t *h = hist[p];
        if (h[(src[0] >> (p * D)) & (R - 1)] == n) continue;
        size_t sum = 0;
        for (int d = 0; d < R; d++) {
            size_t c = h[d];
            h[d] = sum;
            sum += c;
        }
        for (size_t i = 0; i < n; i++)
            dst[h[(src[i] >> (p * D)) & (R - 1)]++] = src[i];
        uint64_t *t = src;
        src = dst;
        dst = t;
    }
    if (src != a) memcpy(a, src, n * sizeof *a);
    free(hist);
    free(tmp);
    return 0;
}

struct sym_index *sym_index_new(const uint32_t *s, size_t m, int L, int len)
{
    struct sym_index *ix = calloc(1, sizeof *ix);
    if (!ix) return NULL;
    ix->L = L;
    ix->b = sym_bits(L);
    if (len > sym_max_len(L)) len = sym_max_len(L);
    if ((size_t)len > m) len = (int)m;
    ix->len = len;
    ix->m = m;
    if (len <= 0) return ix;
    int b = ix->b;
    uint64_t mask = len * b == 64 ? ~0ULL : (1ULL << (len * b)) - 1;
    ix->ncode = m - (size_t)len + 1;
    ix->code = malloc(ix->ncode * sizeof *ix->code);
    if (!ix->code) {
        free(ix);
        return NULL;
    }
    uint64_t c = 0;
    for (int j = 0; j < len; j++)
        c = (c << b) | s[j];
    ix->code[0] = c;
    for (size_t i = 1; i < ix->ncode; i++) {
        c = ((c << b) | s[i + (size_t)len - 1]) & mask;
        ix->code[i] = c;
    }
    if (radix_sort(ix->code, ix->ncode, len * b) != 0) {
        sym_index_free(ix);
        return NULL;
    }
    /* The last len-1 positions start words shorter than len: keep them aside, zero padded. */
    for (size_t i = ix->ncode; i < m; i++) {
        uint64_t t = 0;
        int avail = (int)(m - i);
        for (int j = 0; j < len; j++)
            t = (t << b) | (j < avail ? s[i + (size_t)j] : 0);
        int k = ix->ntail++;
        while (k > 0 && ix->tail[k - 1] > t) {
            ix->tail[k] = ix->tail[k - 1];
            ix->tail_avail[k] = ix->tail_avail[k - 1];
            k--;
        }
        ix->tail[k] = t;
        ix->tail_avail[k] = avail;
    }
    return ix;
}

void sym_index_free(struct sym_index *ix)
{
    if (!ix) return;
    free(ix->code);
    free(ix);
}

int sym_index_len(const struct sym_index *ix)
{
    return ix->len;
}

int sym_index_letters(const struct sym_index *ix)
{
    return ix->L;
}

uint64_t sym_index_symbols(const struct sym_index *ix)
{
    return ix->m;
}

void sym_index_scan(const struct sym_index *ix, int n, sym_visit_fn fn, void *ctx)
{
    if (n < 1 || n > ix->len) return;
    int shift = ix->b * (ix->len - n);
    size_t i = 0;
    int t = 0;
    /* Merge the sorted runs of prefixes with the (sorted) tail words long enough for n. */
    for (;;) {
        while (t < ix->ntail && ix->tail_avail[t] < n)
            t++;
        int have_main = i < ix->ncode, have_tail = t < ix->ntail;
        if (!have_main && !have_tail) break;
        uint64_t pm = have_main ? ix->code[i] >> shift : 0;
        uint64_t pt = have_tail ? ix->tail[t] >> shift : 0;
        uint64_t p = !have_tail || (have_main && pm <= pt) ? pm : pt;
        uint64_t count = 0;
        while (i < ix->ncode && ix->code[i] >> shift == p) {
            count++;
            i++;
        }
        for (; t < ix->ntail; t++) {
            if (ix->tail_avail[t] < n) continue;
            if (ix->tail[t] >> shift != p) break;
            count++;
        }
        fn(p, count, ctx);
    }
}

double sym_code_x(uint64_t code, int n, int L)
{
    int b = sym_bits(L);
    uint64_t mask = (1ULL << b) - 1; /* b <= 31 */
    double x = 0, scale = 1.0 / L;
    for (int i = n - 1; i >= 0; i--) {
        x += (double)((code >> (b * i)) & mask) * scale;
        scale /= L;
    }
    return x;
}
