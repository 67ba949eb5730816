/* sym_boot.c: moving-block bootstrap of the word counts (sym_boot.h). The embedded words are
 * sorted once; a replicate is then one pass over them: each position adds its weight to the
 * innermost run, and a run closed at length n hands its count to the enclosing run at n - 1, so
 * the cost is T + sum_n N(n), not T * len. */
#include "analysis/sym_boot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { POW_TABLE = 1 << 16 }; /* c^q and c ln c looked up below this count */

struct sym_boot {
    int L, len, nq;
    double q[SYM_MAX_Q];
    size_t T;
    uint32_t *pos; /* positions in increasing code order */
    uint8_t *lcp;  /* lcp[j]: leading symbols shared by sorted words j-1 and j */
    uint32_t *w;   /* weights of a replicate, by position (T + 1: difference array) */
    double *tab;   /* tab[k * POW_TABLE + c] = c^q_k (q = 1: c ln c) */
};

uint64_t sym_boot_rand(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

size_t sym_boot_block_auto(size_t m, int len)
{
    size_t b = (size_t)llround(cbrt((double)m)), min = 4 * (size_t)len;
    return b > min ? b : min;
}

struct kv {
    uint64_t code;
    uint32_t pos;
};

static int cmp_kv(const void *a, const void *b)
{
    const struct kv *x = a, *y = b;
    if (x->code != y->code) return x->code < y->code ? -1 : 1;
    return x->pos < y->pos ? -1 : x->pos > y->pos;
}

static double term(const struct sym_boot *bt, int k, uint64_t c)
{
    if (c < POW_TABLE) return bt->tab[(size_t)k * POW_TABLE + c];
    double x = (double)c;
    return bt->q[k] == 1 ? x * log(x) : pow(x, bt->q[k]);
}

struct sym_boot *sym_boot_new(const uint32_t *s, size_t m, int L, int len, const double *q, int nq)
{
    if (len < 1 || len > sym_max_len(L) || (size_t)len >= m || m - (size_t)len + 1 > UINT32_MAX)
        return NULL;
    struct sym_boot *bt = calloc(1, sizeof *bt);
    if (!bt) return NULL;
    bt->L = L, bt->len = len, bt->nq = nq < SYM_MAX_Q ? nq : SYM_MAX_Q;
    memcpy(bt->q, q, (size_t)bt->nq * sizeof *q);
    bt->T = m - (size_t)len + 1;
    int b = sym_bits(L);
    struct kv *kv = malloc(bt->T * sizeof *kv);
    bt->pos = malloc(bt->T * sizeof *bt->pos);
    bt->lcp = malloc(bt->T);
    bt->w = malloc((bt->T + 1) * sizeof *bt->w);
    bt->tab = malloc((size_t)bt->nq * POW_TABLE * sizeof *bt->tab);
    if (!kv || !bt->pos || !bt->lcp || !bt->w || !bt->tab) {
        free(kv);
        sym_boot_free(bt);
        return NULL;
    }
    uint64_t mask = len * b == 64 ? ~0ULL : (1ULL << (len * b)) - 1, c = 0;
    for (int j = 0; j < len - 1; j++)
        c = (c << b) | s[j];
    for (size_t i = 0; i < bt->T; i++) {
        c = ((c << b) | s[i + (size_t)len - 1]) & mask;
        kv[i].code = c;
        kv[i].pos = (uint32_t)i;
    }
    qsort(kv, bt->T, sizeof *kv, cmp_kv);
    for (size_t j = 0; j < bt->T; j++) {
        bt->pos[j] = kv[j].pos;
        int l = 0;
        if (j > 0)
            while (l < len &&
                   (kv[j].code >> (b * (len - 1 - l))) == (kv[j - 1].code >> (b * (len - 1 - l))))
                l++;
        bt->lcp[j] = (uint8_t)l;
    }
    free(kv);
    for (int k = 0; k < bt->nq; k++)
        for (size_t x = 0; x < POW_TABLE; x++)
            bt->tab[(size_t)k * POW_TABLE + x] = x == 0          ? 0
                                                 : bt->q[k] == 1 ? (double)x * log((double)x)
                                                                 : pow((double)x, bt->q[k]);
    return bt;
}

void sym_boot_free(struct sym_boot *bt)
{
    if (!bt) return;
    free(bt->pos);
    free(bt->lcp);
    free(bt->w);
    free(bt->tab);
    free(bt);
}

size_t sym_boot_positions(const struct sym_boot *bt)
{
    return bt->T;
}

/* Per-length sums of one replicate. */
struct acc {
    uint64_t run[65];
    uint64_t distinct[64], singles[64], doubles[64];
    double sum[64][SYM_MAX_Q];
};

static void close_run(const struct sym_boot *bt, struct acc *a, int n)
{
    uint64_t c = a->run[n];
    if (c) {
        int i = n - 1;
        a->distinct[i]++;
        a->singles[i] += c == 1;
        a->doubles[i] += c == 2;
        for (int k = 0; k < bt->nq; k++)
            a->sum[i][k] += term(bt, k, c);
        a->run[n - 1] += c;
    }
    a->run[n] = 0;
}

void sym_boot_replicate(struct sym_boot *bt, size_t block, uint64_t *rng, struct sym_block *out)
{
    size_t T = bt->T;
    if (block > T) block = T;
    if (block < 1) block = 1;
    size_t nblocks = (T + block - 1) / block, span = T - block + 1;
    memset(bt->w, 0, (T + 1) * sizeof *bt->w);
    for (size_t i = 0; i < nblocks; i++) { /* difference array: +1 at the start, -1 past the end */
        size_t st = (size_t)(sym_boot_rand(rng) % span);
        bt->w[st]++;
        bt->w[st + block]--;
    }
    uint32_t run = 0;
    for (size_t i = 0; i < T; i++) {
        run += bt->w[i];
        bt->w[i] = run;
    }
    struct acc *a = calloc(1, sizeof *a);
    if (!a) return;
    int len = bt->len;
    for (size_t j = 0; j < T; j++) {
        if (j > 0)
            for (int n = len; n > bt->lcp[j]; n--)
                close_run(bt, a, n);
        a->run[len] += bt->w[bt->pos[j]];
    }
    for (int n = len; n >= 1; n--)
        close_run(bt, a, n);
    double W = (double)(nblocks * block);
    for (int n = 1; n <= len; n++) {
        struct sym_block *b = &out[n - 1];
        int i = n - 1;
        b->n = n;
        b->words = nblocks * block;
        b->distinct = a->distinct[i];
        b->singles = a->singles[i];
        b->doubles = a->doubles[i];
        b->possible = pow(bt->L, n);
        for (int k = 0; k < bt->nq; k++) {
            double q = bt->q[k];
            if (q == 0)
                b->renyi[k] = log((double)b->distinct);
            else if (q == 1)
                b->renyi[k] = log(W) - a->sum[i][k] / W;
            else
                b->renyi[k] = (log(a->sum[i][k]) - q * log(W)) / (1 - q);
        }
    }
    free(a);
}
