/* sym.h: symbolic dynamics of the loss-event stream. A symbol is the 0-based index of the flow
 * that lost a packet (the paper's S - 1), a uint32_t: any number of letters (flows) up to
 * SYM_MAX_L. A word of length n is packed into a uint64 with sym_bits(L) bits per symbol, first
 * symbol most significant, so numeric order of codes is lexicographic order of words and also the
 * order of the paper's x = sum (S_i - 1) L^-i; words are therefore at most sym_max_len(L) =
 * 64 / sym_bits(L) letters long (20 or more up to 8 letters, 10 up to 64, 7 up to 512, 5 up to
 * 4,096, 2 above 2^21). Longer words over that many letters could be counted but never sampled:
 * there are then more than 10^12 of them, beyond any loss record (docs/analysis.md). */
#ifndef TC_SYM_H
#define TC_SYM_H

#include <stddef.h>
#include <stdint.h>

#define SYM_MAX_L 0x3fffffff /* letters (flows): a flow index is a positive int (rundir.c) */
#define SYM_MAX_LEN 64       /* longest word: sym_max_len(1 or 2) */
#define SYM_MAX_Q 16         /* Renyi orders per analysis */

int sym_bits(int L);    /* ceil(log2 L), at least 1 */
int sym_max_len(int L); /* longest word that fits in 64 bits */

/* All words of one length `len`, sorted once; every shorter length is counted from the same
 * array because words of length n < len are prefixes (plus the len-1 words near the end). */
struct sym_index;
struct sym_index *sym_index_new(const uint32_t *s, size_t m, int L, int len); /* NULL: ENOMEM */
void sym_index_free(struct sym_index *ix);
int sym_index_len(const struct sym_index *ix);
int sym_index_letters(const struct sym_index *ix);      /* L */
uint64_t sym_index_symbols(const struct sym_index *ix); /* M */

/* Visit every distinct word of length n (1 <= n <= len) with its count, in increasing code. */
typedef void (*sym_visit_fn)(uint64_t code, uint64_t count, void *ctx);
void sym_index_scan(const struct sym_index *ix, int n, sym_visit_fn fn, void *ctx);
double sym_code_x(uint64_t code, int n, int L); /* x in [0,1) of a word */

/* Block statistics of the words of length n. */
struct sym_block {
    int n;
    uint64_t words;            /* T = M - n + 1 word occurrences */
    uint64_t distinct;         /* N(n) */
    uint64_t singles, doubles; /* words seen once / twice: sampling diagnostics */
    double possible;           /* L^n, the words there could be (0: unknown) */
    double renyi[SYM_MAX_Q];   /* Kq(n) = ln(sum P^q)/(1-q); q = 1: -sum P ln P */
};
/* out[n-1] for n = 1..nmax (nmax <= sym_index_len). 0, or -1 on ENOMEM. */
int sym_blocks(const struct sym_index *ix, int nmax, const double *q, int nq,
               struct sym_block *out);

/* Smallest exact period of the tail: the longest suffix s[t..m) with s[i] = s[i+p] that
 * holds at least two periods and min_match symbols beyond the first period (so a chance
 * coincidence at the end of a chaotic sequence is not reported). */
struct sym_period {
    int found;
    size_t period, transient, tail; /* tail = m - transient symbols are periodic */
};
int sym_find_period(const uint32_t *s, size_t m, size_t min_match, struct sym_period *out);
/* Grebogi-Ott-Yorke estimate of the number of attractive cells from a period l:
 * log10 N = (K0/K2) log10(8/pi l^2). NaN unless K2 > 0. */
double sym_goy_log10_cells(double l, double K0, double K2);

#endif
