/* test_boot.c: the moving-block bootstrap of the word counts: one block covering the sample
 * reproduces the counts exactly, replicates are reproducible from the seed, and the bootstrap
 * standard deviation of the Shannon entropy of i.i.d. symbols is the known asymptotic one,
 * sqrt(Var(ln P)/M). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sym.h"
#include "analysis/sym_boot.h"

static const double Q[] = {0, 1, 2};

static void test_one_block_is_the_sample(void **st)
{
    (void)st;
    uint64_t seed = 5;
    size_t m = 3000;
    int len = 6;
    uint32_t *s = malloc(m * sizeof *s);
    for (size_t i = 0; i < m; i++)
        s[i] = (uint32_t)(sym_boot_rand(&seed) % 3);
    struct sym_boot *bt = sym_boot_new(s, m, 3, len, Q, 3);
    assert_non_null(bt);
    size_t T = sym_boot_positions(bt);
    assert_int_equal(T, m - (size_t)len + 1);
    struct sym_block b[6];
    uint64_t rng = 1;
    sym_boot_replicate(bt, T, &rng, b); /* the only block starts at 0: every weight is 1 */
    /* brute force over the words starting at 0..T-1 */
    for (int n = 1; n <= len; n++) {
        uint64_t distinct = 0;
        double ent = 0, s2 = 0;
        for (size_t i = 0; i < T; i++) {
            size_t c = 0, first = i;
            for (size_t j = 0; j < T; j++)
                if (!memcmp(s + i, s + j, (size_t)n * sizeof *s)) {
                    if (j < first) first = j;
                    c++;
                }
            if (first != i) continue;
            distinct++;
            double p = (double)c / (double)T;
            ent -= p * log(p);
            s2 += p * p;
        }
        assert_int_equal(b[n - 1].words, T);
        assert_int_equal(b[n - 1].distinct, distinct);
        assert_true(fabs(b[n - 1].renyi[0] - log((double)distinct)) < 1e-12);
        assert_true(fabs(b[n - 1].renyi[1] - ent) < 1e-9);
        assert_true(fabs(b[n - 1].renyi[2] + log(s2)) < 1e-9);
    }
    sym_boot_free(bt);
    free(s);
}

static void test_reproducible(void **st)
{
    (void)st;
    uint64_t seed = 9;
    size_t m = 20000;
    uint32_t *s = malloc(m * sizeof *s);
    for (size_t i = 0; i < m; i++)
        s[i] = (uint32_t)(sym_boot_rand(&seed) % 2);
    struct sym_boot *bt = sym_boot_new(s, m, 2, 10, Q, 3);
    struct sym_block a[10], b[10], c[10];
    memset(a, 0, sizeof a), memset(b, 0, sizeof b), memset(c, 0, sizeof c);
    uint64_t r1 = 42, r2 = 42, r3 = 43;
    sym_boot_replicate(bt, 40, &r1, a);
    sym_boot_replicate(bt, 40, &r2, b);
    sym_boot_replicate(bt, 40, &r3, c);
    assert_memory_equal(a, b, sizeof a);
    assert_true(memcmp(a, c, sizeof a) != 0);
    assert_true(r1 == r2 && r1 != 42);
    sym_boot_free(bt);
    free(s);
}

static void test_iid_entropy_sd(void **st)
{
    (void)st;
    const double p[3] = {0.6, 0.3, 0.1};
    size_t m = 100000;
    uint32_t *s = malloc(m * sizeof *s);
    uint64_t seed = 3;
    for (size_t i = 0; i < m; i++) {
        double u = (double)(sym_boot_rand(&seed) >> 11) * 0x1.0p-53;
        s[i] = u < p[0] ? 0 : u < p[0] + p[1] ? 1 : 2;
    }
    double h = 0, h2 = 0;
    for (int i = 0; i < 3; i++) {
        h -= p[i] * log(p[i]);
        h2 += p[i] * log(p[i]) * log(p[i]);
    }
    double expect = sqrt((h2 - h * h) / (double)m); /* 0.00178 */
    struct sym_boot *bt = sym_boot_new(s, m, 3, 4, Q, 3);
    enum { R = 400 };
    double v[R], mean = 0, var = 0;
    uint64_t rng = 1;
    struct sym_block b[4];
    for (int r = 0; r < R; r++) {
        sym_boot_replicate(bt, sym_boot_block_auto(m, 4), &rng, b);
        v[r] = b[0].renyi[1];
        mean += v[r] / R;
    }
    for (int r = 0; r < R; r++)
        var += (v[r] - mean) * (v[r] - mean) / (R - 1);
    print_message("bootstrap sd %.5f, asymptotic %.5f\n", sqrt(var), expect);
    /* the sd of an sd from 400 replicates is ~3.5 %: 15 % is a 4-sigma band */
    assert_true(fabs(sqrt(var) / expect - 1) < 0.15);
    assert_true(fabs(mean - h) < 4 * expect);
    sym_boot_free(bt);
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_block_is_the_sample),
        cmocka_unit_test(test_reproducible),
        cmocka_unit_test(test_iid_entropy_sd),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
