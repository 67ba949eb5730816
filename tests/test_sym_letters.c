/* test_sym_letters.c: known answers for the symbolic analysis over more than 64 letters (flows):
 * word lengths, an i.i.d. uniform source (K1 = ln L), a deterministic shift (K0 = K1 = 0) and a
 * Markov chain with a known entropy rate, over 100, 300 and 3,000 letters (word counts against
 * brute force over 65 to 2^30 - 1 letters: tests/test_sym.c). Sequences come from a fixed-seed
 * splitmix64. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sym.h"
#include "analysis/sym_est.h"
#include "analysis/sym_fit.h"

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static const double Q[] = {0, 0.5, 1, 2, 3};
enum { NQ = 5, K1 = 2, MAXN = 20 };

static int blocks(const uint32_t *s, size_t m, int L, int len, struct sym_block *b)
{
    struct sym_index *ix = sym_index_new(s, m, L, len);
    assert_non_null(ix);
    int nb = sym_index_len(ix);
    assert_int_equal(sym_blocks(ix, nb, Q, NQ, b), 0);
    sym_index_free(ix);
    return nb;
}

/* The analysis's own estimate (the plateau of h(n) in the default window) and an error that
 * covers every reasonable window, as `tcpchaos analyze` reports it. */
static double estimate(const struct sym_block *b, int nb, int L, int k, double *se, double *hi)
{
    struct sym_window w = sym_window_default(b, nb, L, k < 1, 0);
    int found;
    struct sym_window p = sym_find_plateau(b, nb, k, w, &found);
    struct sym_est e;
    *hi = p.hi;
    if (sym_estimate(b, nb, k, p, SYM_EST_PLATEAU, &e) != 0) {
        print_message("L %d, k %d: no estimate (window n %d..%d)\n", L, k, w.lo, w.hi);
        return *se = NAN;
    }
    struct sym_spread ws;
    sym_window_spread(b, nb, k, w, SYM_EST_PLATEAU, &ws);
    *se = isnan(e.spread) ? 0 : e.spread;
    if (ws.windows) *se = fmax(*se, fmax(ws.max - e.value, e.value - ws.min));
    print_message("L %d, k %d: %.4f +- %.4f (n %d..%d of %d..%d)\n", L, k, e.value, *se, p.lo, p.hi,
                  w.lo, w.hi);
    return e.value;
}

/* Word lengths are 64 / ceil(log2 L) letters: the packing holds for every alphabet. */
static void test_lengths(void **st)
{
    (void)st;
    assert_int_equal(sym_bits(65), 7);
    assert_int_equal(sym_max_len(100), 9);
    assert_int_equal(sym_max_len(300), 7);
    assert_int_equal(sym_max_len(3000), 5);
    assert_int_equal(sym_bits(SYM_MAX_L), 30);
    assert_int_equal(sym_max_len(SYM_MAX_L), 2);
}

/* i.i.d. uniform over L letters: H(1) = ln L less the Miller-Madow bias (L-1)/2M (to 2e-3),
 * N(1) = L, and the reported K1 is ln L less the Miller-Madow bias of the longest words in its
 * window, (L^hi - 1)/2M (0.005 at L = 100, 0.023 at 300), to 2e-3: the plateau estimate does not
 * correct that bias and its error does not include it. A length is used only if its words occur
 * 20 times each on average (SYM_RHO), so K1 needs M >= 20 L^2: with 10^6 symbols over 300
 * letters there is no window and no estimate, with 2 10^6 there is. */
static void test_iid_uniform(void **st)
{
    (void)st;
    const int Ls[] = {100, 300, 300};
    const size_t ms[] = {1000000, 1000000, 2000000};
    uint32_t *s = malloc(2000000 * sizeof *s);
    assert_non_null(s);
    for (int t = 0; t < 3; t++) {
        int L = Ls[t];
        size_t m = ms[t];
        uint64_t seed = 17 + (uint64_t)t;
        for (size_t i = 0; i < m; i++)
            s[i] = (uint32_t)(splitmix(&seed) % (uint64_t)L);
        struct sym_block b[MAXN];
        int nb = blocks(s, m, L, MAXN, b);
        assert_int_equal(b[0].distinct, (uint64_t)L);
        double mm = (L - 1) / (2.0 * (double)m);
        assert_true(fabs(b[0].renyi[K1] - (log(L) - mm)) < 2e-3);
        double se, hi, k1 = estimate(b, nb, L, K1, &se, &hi);
        if (m < 20 * (size_t)L * (size_t)L) {
            assert_true(isnan(k1));
            continue;
        }
        double bias = (pow(L, hi) - 1) / (2.0 * (double)m);
        assert_true(fabs(k1 - (log(L) - bias)) < 2e-3 && se < 0.01);
    }
    free(s);
}

/* s(i+1) = s(i) + 1 mod L: L words of every length, K0 = K1 = 0 exactly. */
static void test_shift(void **st)
{
    (void)st;
    const int Ls[] = {100, 300, 3000};
    size_t m = 200000;
    uint32_t *s = malloc(m * sizeof *s);
    assert_non_null(s);
    for (int t = 0; t < 3; t++) {
        int L = Ls[t];
        for (size_t i = 0; i < m; i++)
            s[i] = (uint32_t)((i + 7) % (size_t)L);
        struct sym_block b[MAXN];
        int nb = blocks(s, m, L, MAXN, b);
        for (int n = 1; n <= nb; n++)
            assert_int_equal(b[n - 1].distinct, (uint64_t)L);
        double se, hi, k1 = estimate(b, nb, L, K1, &se, &hi);
        assert_true(fabs(k1) < 1e-6);
        double k0 = estimate(b, nb, L, SYM_H_LNN, &se, &hi);
        assert_true(fabs(k0) < 1e-12);
    }
    free(s);
}

/* s(i+1) = s(i) + 1 + X mod L, X uniform on 0..3: every letter has 4 successors, all equally
 * likely, so N(n) = L 4^(n-1) and K0 = K1 = ln 4 (h(n) = ln 4 for every n >= 1). K1 to 0.01
 * nats up to 300 letters, 0.02 at 3,000 (the same undersampling bias: L 4^n words of length
 * n + 1 in 10^6 symbols); K0 (Chao1) within its error or 10^-3. */
static void test_markov(void **st)
{
    (void)st;
    const int Ls[] = {100, 300, 3000};
    size_t m = 1000000;
    uint32_t *s = malloc(m * sizeof *s);
    assert_non_null(s);
    for (int t = 0; t < 3; t++) {
        int L = Ls[t];
        uint64_t seed = 23 + (uint64_t)t;
        s[0] = 0;
        for (size_t i = 1; i < m; i++)
            s[i] = (uint32_t)((s[i - 1] + 1 + splitmix(&seed) % 4) % (uint64_t)L);
        struct sym_block b[MAXN];
        int nb = blocks(s, m, L, MAXN, b);
        assert_int_equal(b[0].distinct, (uint64_t)L);
        assert_int_equal(b[1].distinct, 4 * (uint64_t)L);
        double se, hi, k1 = estimate(b, nb, L, K1, &se, &hi);
        double tol = L > 300 ? 0.02 : 0.01;
        assert_true(fabs(k1 - log(4)) < tol && se < tol);
        double k0 = estimate(b, nb, L, SYM_H_CHAO1, &se, &hi);
        assert_true(fabs(k0 - log(4)) <= fmax(se, 1e-3));
    }
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lengths),
        cmocka_unit_test(test_iid_uniform),
        cmocka_unit_test(test_shift),
        cmocka_unit_test(test_markov),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
