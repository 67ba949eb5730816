/* test_sym.c: known answers for word counts, entropies, saturation and periods. Sequences come
 * from a fixed-seed splitmix64 so every run sees the same symbols. */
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

static double unif(uint64_t *s)
{
    return (double)(splitmix(s) >> 11) * 0x1.0p-53;
}

static const double Q[] = {0, 0.5, 1, 2, 3};
enum { NQ = 5, K1 = 2, K2 = 3 };

struct measured {
    struct sym_block b[20];
    int nb;
    struct fit_line k0, k1, k2;
    struct sym_window w0, w1;
    struct sym_est e0, e1, e2; /* the default estimator: plateau of h(n) */
    struct sym_saturation sat;
};

static void measure(const uint32_t *s, size_t m, int L, int nmax, struct measured *r)
{
    struct sym_index *ix = sym_index_new(s, m, L, nmax);
    assert_non_null(ix);
    r->nb = sym_index_len(ix);
    assert_int_equal(sym_blocks(ix, r->nb, Q, NQ, r->b), 0);
    sym_index_free(ix);
    r->sat = sym_detect_saturation(r->b, r->nb);
    int cap = r->sat.detected ? r->sat.from_n : 0;
    r->w0 = sym_window_auto(r->b, r->nb, 1, cap);
    r->w1 = sym_window_auto(r->b, r->nb, 0, cap);
    assert_int_equal(sym_fit_window(r->b, r->nb, -1, r->w0, &r->k0), 0);
    assert_int_equal(sym_fit_window(r->b, r->nb, K1, r->w1, &r->k1), 0);
    assert_int_equal(sym_fit_window(r->b, r->nb, K2, r->w1, &r->k2), 0);
    struct sym_window d0 = sym_window_default(r->b, r->nb, L, 1, cap);
    struct sym_window d1 = sym_window_default(r->b, r->nb, L, 0, cap);
    int found;
    d0 = sym_find_plateau(r->b, r->nb, -1, d0, &found);
    assert_int_equal(sym_estimate(r->b, r->nb, -1, d0, SYM_EST_PLATEAU, &r->e0), 0);
    struct sym_window p1 = sym_find_plateau(r->b, r->nb, K1, d1, &found);
    assert_true(found);
    assert_int_equal(sym_estimate(r->b, r->nb, K1, p1, SYM_EST_PLATEAU, &r->e1), 0);
    p1 = sym_find_plateau(r->b, r->nb, K2, d1, &found);
    assert_true(found);
    assert_int_equal(sym_estimate(r->b, r->nb, K2, p1, SYM_EST_PLATEAU, &r->e2), 0);
    print_message("K0 %.4f +- %.4f (n %d..%d), K1 %.4f +- %.4f, K2 %.4f\n", r->e0.value,
                  r->e0.spread, d0.lo, d0.hi, r->e1.value, r->e1.spread, r->e2.value);
}

static void test_iid_uniform(void **st)
{
    (void)st;
    size_t m = 1000000;
    uint32_t *s = malloc(m * sizeof *s);
    uint64_t seed = 1;
    for (size_t i = 0; i < m; i++)
        s[i] = (uint32_t)(splitmix(&seed) % 3);
    struct measured r;
    measure(s, m, 3, 20, &r);
    assert_true(fabs(r.k0.slope - log(3)) < 0.01);
    assert_true(fabs(r.k1.slope - log(3)) < 0.01);
    /* every length up to the sampling limit is complete: the plateau is at ln 3 exactly */
    assert_true(fabs(r.e0.value - log(3)) < 1e-12);
    assert_true(fabs(r.e1.value - log(3)) < 0.005);
    assert_false(r.sat.detected);
    assert_true(r.w1.hi >= 6);
    struct sym_period p;
    assert_int_equal(sym_find_period(s, m, 64, &p), 0);
    assert_false(p.found);
    free(s);
}

/* Golden-mean shift: binary sequences without "11" (the paper's "22"): 1 is always followed
 * by 0; after 0, 0 or 1 with equal odds (not the max-entropy measure: rare words exist). */
static uint32_t *golden_mean(size_t m)
{
    uint32_t *s = malloc(m * sizeof *s);
    assert_non_null(s);
    uint64_t seed = 7;
    s[0] = 0;
    for (size_t i = 1; i < m; i++)
        s[i] = s[i - 1] == 1 ? 0 : (uint32_t)(splitmix(&seed) & 1);
    return s;
}

static void test_golden_mean(void **st)
{
    (void)st;
    size_t m = 1000000;
    uint32_t *s = golden_mean(m);
    struct measured r;
    measure(s, m, 2, 20, &r);
    double lnphi = log((1 + sqrt(5)) / 2);
    assert_true(fabs(r.k0.slope - lnphi) < 0.01);
    /* N(n) is a Fibonacci number while all words are seen */
    uint64_t f1 = 2, f2 = 3;
    assert_int_equal(r.b[0].distinct, f1);
    assert_int_equal(r.b[1].distinct, f2);
    for (int n = 3; n <= 12; n++) {
        uint64_t f = f1 + f2;
        f1 = f2;
        f2 = f;
        assert_int_equal(r.b[n - 1].distinct, f);
    }
    /* its measure entropy: 2/3 ln 2 */
    assert_true(fabs(r.k1.slope - 2.0 / 3 * log(2)) < 0.01);
    /* default estimator: N(2) = 3 < 4, so the window starts at n = 2; a Markov chain's h1(n) is
     * its entropy rate for every n >= 1 (up to sampling), ln N(n+1)/N(n) -> ln phi fast */
    assert_true(fabs(r.e0.value - lnphi) < 0.003);
    assert_true(fabs(r.e1.value - 2.0 / 3 * log(2)) < 0.003);
    assert_true(r.e1.spread < 0.003);
    free(s);
}

static void fill_periodic(uint32_t *s, size_t m, const uint32_t *pat, size_t p)
{
    for (size_t i = 0; i < m; i++)
        s[i] = pat[i % p];
}

static void make_pattern17(uint32_t *pat)
{
    /* fixed, primitive (not a power of a shorter word since 17 is prime and not constant) */
    uint64_t seed = 99;
    for (int i = 0; i < 17; i++)
        pat[i] = (uint32_t)(splitmix(&seed) % 3);
    pat[0] = 0;
    pat[1] = 1;
}

static void test_period17(void **st)
{
    (void)st;
    uint32_t pat[17];
    make_pattern17(pat);
    size_t m = 100000;
    uint32_t *s = malloc(m * sizeof *s);
    fill_periodic(s, m, pat, 17);
    struct sym_index *ix = sym_index_new(s, m, 3, 20);
    struct sym_block b[20];
    assert_int_equal(sym_blocks(ix, 20, Q, NQ, b), 0);
    sym_index_free(ix);
    for (int n = 17; n <= 20; n++)
        assert_int_equal(b[n - 1].distinct, 17);
    struct sym_saturation sat = sym_detect_saturation(b, 20);
    assert_true(sat.detected);
    assert_true(fabs(sat.lin.slope) < 1e-9);
    struct sym_period p;
    assert_int_equal(sym_find_period(s, m, 64, &p), 0);
    assert_true(p.found);
    assert_int_equal(p.period, 17);
    assert_int_equal(p.transient, 0);
    free(s);
}

static void test_period_with_transient(void **st)
{
    (void)st;
    uint32_t pat[17];
    make_pattern17(pat);
    size_t t = 1000, m = t + 5000;
    uint32_t *s = malloc(m * sizeof *s);
    uint64_t seed = 5;
    for (size_t i = 0; i < t; i++)
        s[i] = (uint32_t)(splitmix(&seed) % 3);
    /* the periodic part starts with pat[0]; make s[t-1] differ from pat[16] */
    s[t - 1] = (uint32_t)((pat[16] + 1) % 3);
    fill_periodic(s + t, m - t, pat, 17);
    struct sym_period p;
    assert_int_equal(sym_find_period(s, m, 64, &p), 0);
    assert_true(p.found);
    assert_int_equal(p.period, 17);
    assert_int_equal(p.transient, t);
    assert_int_equal(p.tail, m - t);
    free(s);
}

/* The paper's 2-flow numbers: l = 1744, K0 = 0.54, K2 = 0.39 give N ~ 3e9 cells. */
static void test_goy(void **st)
{
    (void)st;
    double lg = sym_goy_log10_cells(1744, 0.54, 0.39);
    assert_true(fabs(lg - 0.54 / 0.39 * log10(8 / M_PI * 1744.0 * 1744.0)) < 1e-12);
    assert_true(lg > 9.3 && lg < 9.7); /* 3e9 as the paper says, to its rounding */
    assert_true(isnan(sym_goy_log10_cells(1744, 0.54, 0)));
}

static void test_bernoulli(void **st)
{
    (void)st;
    const double p[3] = {0.6, 0.3, 0.1};
    size_t m = 1000000;
    uint32_t *s = malloc(m * sizeof *s);
    uint64_t seed = 3;
    for (size_t i = 0; i < m; i++) {
        double u = unif(&seed);
        s[i] = u < p[0] ? 0 : u < p[0] + p[1] ? 1 : 2;
    }
    struct measured r;
    measure(s, m, 3, 20, &r);
    double h = 0, s2 = 0;
    for (int i = 0; i < 3; i++) {
        h -= p[i] * log(p[i]);
        s2 += p[i] * p[i];
    }
    assert_true(fabs(r.k1.slope - h) < 0.01);
    assert_true(fabs(r.k2.slope + log(s2)) < 0.01);
    /* every length up to n = 5 is complete, so the plateau lies at n = 6..9, where the plug-in
     * bias of h1(n), about -(N(n+1) - N(n))/(2T), is -0.003..-0.007 (the slope over 1..9 is
     * dominated by short words and has less): the plateau is low by that much */
    assert_true(r.e1.value < h && fabs(r.e1.value - h) < 0.01);
    assert_true(fabs(r.e2.value + log(s2)) < 0.005);
    /* errors are reported and small, but not zero: the source is random */
    assert_true(r.k1.se_slope > 0 && r.k1.se_slope < 0.01);
    free(s);
}

/* The prefix trick (one sort for all lengths, tail words merged) against brute force: 2 to 5
 * letters, then 65 to 2^30 - 1 (few of them used, spread over the alphabet, so that words repeat
 * and the top bits of every symbol's field are set). */
static void test_counts_brute_force(void **st)
{
    (void)st;
    const int big[] = {65, 100, 300, 3000, 70000, SYM_MAX_L};
    uint64_t seed = 11;
    for (int trial = 0; trial < 44; trial++) {
        int L = trial < 20 ? 2 + trial % 4 : big[trial % 6];
        size_t m = 30 + (size_t)(trial % 20) * 7;
        uint32_t s[200], alpha[4] = {0, 1, 2, 3};
        if (trial >= 20)
            for (int a = 0; a < 4; a++)
                alpha[a] = a == 3 ? (uint32_t)(L - 1) : (uint32_t)(splitmix(&seed) % (uint64_t)L);
        for (size_t i = 0; i < m; i++)
            s[i] = trial < 20 ? (uint32_t)(splitmix(&seed) % (uint64_t)(trial % 3 ? L : 2))
                              : alpha[splitmix(&seed) % (trial % 2 ? 4u : 2u)];
        int len = sym_max_len(L) < 9 ? sym_max_len(L) : 9;
        struct sym_index *ix = sym_index_new(s, m, L, 9);
        assert_int_equal(sym_index_len(ix), len);
        struct sym_block b[9];
        assert_int_equal(sym_blocks(ix, len, Q, NQ, b), 0);
        sym_index_free(ix);
        for (int n = 1; n <= len; n++) {
            size_t distinct = 0, singles = 0;
            double ent = 0;
            size_t T = m - (size_t)n + 1;
            for (size_t i = 0; i < T; i++) {
                size_t first = i, c = 0;
                for (size_t j = 0; j < T; j++)
                    if (!memcmp(s + i, s + j, (size_t)n * sizeof *s)) {
                        if (j < first) first = j;
                        c++;
                    }
                if (first == i) {
                    distinct++;
                    singles += c == 1;
                    ent -= (double)c / (double)T * log((double)c / (double)T);
                }
            }
            assert_int_equal(b[n - 1].words, T);
            assert_int_equal(b[n - 1].distinct, distinct);
            assert_int_equal(b[n - 1].singles, singles);
            assert_true(fabs(b[n - 1].renyi[K1] - ent) < 1e-9);
            assert_true(fabs(b[n - 1].renyi[0] - log((double)distinct)) < 1e-12);
        }
    }
}

struct collect {
    uint64_t code[16], count[16];
    int n;
};

static void collect(uint64_t code, uint64_t count, void *ctx)
{
    struct collect *c = ctx;
    c->code[c->n] = code;
    c->count[c->n++] = count;
}

static void test_scan_order_and_x(void **st)
{
    (void)st;
    const uint32_t s[] = {2, 1, 0, 2, 1, 2, 1};
    struct sym_index *ix = sym_index_new(s, sizeof s / sizeof s[0], 3, 4);
    struct collect c = {0};
    sym_index_scan(ix, 2, collect, &c);
    sym_index_free(ix);
    /* words: 21 10 02 21 12 21 -> 02 10 12 21(x3) */
    assert_int_equal(c.n, 4);
    assert_int_equal(c.count[3], 3);
    for (int i = 1; i < c.n; i++)
        assert_true(c.code[i] > c.code[i - 1]);
    assert_true(fabs(sym_code_x(c.code[3], 2, 3) - (2.0 / 3 + 1.0 / 9)) < 1e-15);
    assert_true(fabs(sym_code_x(c.code[0], 2, 3) - 2.0 / 9) < 1e-15);
    assert_int_equal(sym_bits(3), 2);
    assert_int_equal(sym_max_len(3), 32);
    assert_int_equal(sym_bits(64), 6);
    assert_int_equal(sym_bits(1), 1);
}

/* Made-up block entropies: H(n) with h(n) = H(n+1) - H(n) given, N(n) = 3^n up to n = 2. */
static void fake_blocks(struct sym_block *b, int nb, const double *h)
{
    memset(b, 0, (size_t)nb * sizeof *b);
    double H = 1.0;
    for (int n = 1; n <= nb; n++) {
        b[n - 1].n = n;
        b[n - 1].words = 1000000;
        b[n - 1].distinct = n <= 2 ? (uint64_t)pow(3, n) : 10 * (uint64_t)n;
        b[n - 1].renyi[0] = H;
        if (n < nb) H += h[n - 1];
    }
}

static void test_plateau(void **st)
{
    (void)st;
    /* converging, a plateau of 0.8 +- 1 % over h(4..8), then falling (cells, sampling) */
    const double h[11] = {0.95, 0.9, 0.85, 0.805, 0.8, 0.795, 0.8, 0.81, 0.7, 0.6, 0.5};
    struct sym_block b[12];
    fake_blocks(b, 12, h);
    assert_int_equal(sym_complete_len(b, 12, 3), 2);
    struct sym_window w = {1, 12, 0}, p;
    int found;
    p = sym_find_plateau(b, 12, 0, w, &found);
    assert_true(found);
    assert_int_equal(p.lo, 4); /* h(4..8): lengths 4..9 */
    assert_int_equal(p.hi, 9);
    struct sym_est e;
    assert_int_equal(sym_estimate(b, 12, 0, p, SYM_EST_PLATEAU, &e), 0);
    assert_true(fabs(e.plateau - 0.802) < 1e-12); /* (0.805+0.8+0.795+0.8+0.81)/5 */
    assert_true(fabs(e.spread - 0.008) < 1e-12);
    assert_true(fabs(e.value - e.plateau) < 1e-15);
    assert_int_equal(sym_estimate(b, 12, 0, p, SYM_EST_SLOPE, &e), 0);
    assert_true(fabs(e.value - e.slope.slope) < 1e-15 && fabs(e.value - 0.802) < 0.01);
    /* a window that stops inside the plateau finds its part of it */
    w.hi = 7;
    p = sym_find_plateau(b, 12, 0, w, &found);
    assert_true(found && p.lo == 4 && p.hi == 7);
    /* no two consecutive differences within 2 %: no plateau, the whole window is returned */
    const double g[11] = {1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05};
    fake_blocks(b, 12, g);
    w = (struct sym_window){3, 8, 0};
    p = sym_find_plateau(b, 12, 0, w, &found);
    assert_false(found);
    assert_true(p.lo == 3 && p.hi == 8);
    assert_int_equal(sym_estimate(b, 12, 0, p, SYM_EST_PLATEAU, &e), 0);
    assert_true(fabs(e.plateau - 0.6) < 1e-12 && fabs(e.spread - 0.2) < 1e-12);
    /* the default window starts after the complete lengths 1, 2 */
    const double c[11] = {1.0, 0.9, 0.8, 0.8, 0.8, 0.8, 0.8, 0.8, 0.8, 0.8, 0.8};
    fake_blocks(b, 12, c);
    w = sym_window_default(b, 12, 3, 0, 0);
    assert_int_equal(w.lo, 3);
    assert_int_equal(w.hi, 12);
}

/* What analyze does for one entropy (ana_run.c fit_entropy): the plateau of h(n) inside the
 * default window, and its error: the larger of the plateau's spread and the largest distance
 * of a reasonable window's estimate (sym_window_spread) from it. */
struct auto_est {
    struct sym_window search, win;
    int found;
    struct sym_est e;
    struct sym_spread ws;
    double se;
};

static void auto_estimate(const struct sym_block *b, int nb, int L, int k, struct auto_est *a)
{
    a->search = sym_window_default(b, nb, L, k < 1, 0);
    a->win = sym_find_plateau(b, nb, k, a->search, &a->found);
    assert_int_equal(sym_estimate(b, nb, k, a->win, SYM_EST_PLATEAU, &a->e), 0);
    sym_window_spread(b, nb, k, a->search, SYM_EST_PLATEAU, &a->ws);
    a->se = isnan(a->e.spread) ? 0 : a->e.spread;
    if (a->ws.windows) a->se = fmax(a->se, fmax(a->ws.max - a->e.value, a->e.value - a->ws.min));
}

/* Chao1's count: N + f1^2/(2 f2), f1(f1 - 1)/2 without doubles, never above the L^n words there
 * can be. */
static void test_chao1_count(void **st)
{
    (void)st;
    struct sym_block b = {.n = 4, .words = 2997, .distinct = 79, .singles = 7, .doubles = 9};
    assert_true(fabs(sym_block_h(&b, SYM_H_LNN) - log(79)) < 1e-15);
    assert_true(fabs(sym_block_h(&b, SYM_H_CHAO1) - log(79 + 49.0 / 18)) < 1e-15); /* unknown L */
    b.possible = 81;
    assert_true(fabs(sym_block_h(&b, SYM_H_CHAO1) - log(81)) < 1e-15);
    b.possible = 1e6, b.doubles = 0;
    assert_true(fabs(sym_block_h(&b, SYM_H_CHAO1) - log(79 + 21)) < 1e-15);
    b.singles = 0;
    assert_true(sym_block_h(&b, SYM_H_CHAO1) == sym_block_h(&b, SYM_H_LNN));
}

/* A well-sampled stream: the Chao1 correction is zero wherever every word is seen at least
 * twice, so it changes nothing (no bias), and the window spread is the plateau's. */
static void test_chao1_well_sampled(void **st)
{
    (void)st;
    size_t m = 1000000;
    uint32_t *s = golden_mean(m);
    struct measured r;
    measure(s, m, 2, 20, &r);
    struct auto_est seen, chao;
    auto_estimate(r.b, r.nb, 2, SYM_H_LNN, &seen);
    auto_estimate(r.b, r.nb, 2, SYM_H_CHAO1, &chao);
    int exact = 0;
    for (int n = chao.search.lo; n <= chao.search.hi; n++)
        if (r.b[n - 1].singles == 0) {
            exact++;
            assert_true(sym_block_h(&r.b[n - 1], SYM_H_CHAO1) ==
                        sym_block_h(&r.b[n - 1], SYM_H_LNN));
        }
    print_message("golden mean: seen K0 %.5f +- %.5f (n %d..%d), %d lengths without singles\n",
                  seen.e.value, seen.se, seen.win.lo, seen.win.hi, exact);
    assert_true(exact >= 10);
    assert_true(fabs(chao.e.value - seen.e.value) < 0.001);
    double lnphi = log((1 + sqrt(5)) / 2);
    print_message("golden mean: K0 %.5f +- %.5f (n %d..%d; windows %d: %.5f..%.5f), ln phi %.5f\n",
                  chao.e.value, chao.se, chao.win.lo, chao.win.hi, chao.ws.windows, chao.ws.min,
                  chao.ws.max, lnphi);
    assert_true(fabs(chao.e.value - lnphi) < 0.003);
    assert_true(chao.ws.windows >= 10); /* every length to the sampling limit is well sampled */
    assert_true(fabs(chao.e.value - lnphi) <= chao.se + 1e-12);
    free(s);
}

/* A 3-letter Markov chain with a forbidden transition (1 -> 1) and rare ones (-> 2 with odds
 * 0.05..0.1): every word is allowed but the rare ones are undersampled at every length, as in
 * paper-3tcp. K0 = ln of the adjacency matrix's largest eigenvalue, K1 = the entropy rate. */
static const double MK[3][3] = {{0.6, 0.3, 0.1}, {0.9, 0.0, 0.1}, {0.5, 0.45, 0.05}};

static void markov(uint32_t *s, size_t m, uint64_t seed)
{
    s[0] = 0;
    for (size_t i = 1; i < m; i++) {
        double u = unif(&seed), c = 0;
        int j = 0;
        for (; j < 2; j++) {
            c += MK[s[i - 1]][j];
            if (u < c) break;
        }
        s[i] = (uint32_t)j;
    }
}

static void markov_truth(double *K0, double *K1)
{
    double v[3] = {1, 1, 1}, lam = 0, pi[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    for (int it = 0; it < 500; it++) {
        double w[3] = {0}, p[3] = {0};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                w[i] += (MK[i][j] > 0) * v[j];
                p[j] += pi[i] * MK[i][j];
            }
        lam = fmax(w[0], fmax(w[1], w[2]));
        for (int i = 0; i < 3; i++)
            v[i] = w[i] / lam, pi[i] = p[i];
    }
    *K0 = log(lam);
    *K1 = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (MK[i][j] > 0) *K1 -= pi[i] * MK[i][j] * log(MK[i][j]);
}

static void test_markov_k0_converges(void **st)
{
    (void)st;
    double K0, k1_true;
    markov_truth(&K0, &k1_true);
    assert_true(fabs(K0 - log(2.7320508)) < 1e-6); /* lambda = 1 + sqrt 3 */
    const size_t ms[] = {10000, 30000, 100000, 300000, 1000000};
    uint32_t *s = malloc(1000000 * sizeof *s);
    double err_chao[5], err_seen[5];
    for (int i = 0; i < 5; i++) {
        markov(s, ms[i], 11);
        struct measured r;
        measure(s, ms[i], 3, 16, &r);
        struct auto_est seen, chao, k1;
        auto_estimate(r.b, r.nb, 3, SYM_H_LNN, &seen);
        auto_estimate(r.b, r.nb, 3, SYM_H_CHAO1, &chao);
        auto_estimate(r.b, r.nb, 3, K1, &k1);
        err_chao[i] = chao.e.value - K0, err_seen[i] = seen.e.value - K0;
        print_message("M %7zu: K0 chao1 %.4f +- %.4f (windows %.4f..%.4f), seen %.4f +- %.4f "
                      "(%.4f..%.4f); K1 %.4f +- %.4f; true %.4f, %.4f\n",
                      ms[i], chao.e.value, chao.se, chao.ws.min, chao.ws.max, seen.e.value, seen.se,
                      seen.ws.min, seen.ws.max, k1.e.value, k1.se, K0, k1_true);
        /* the printed error covers the truth (it covers every reasonable window) */
        assert_true(fabs(err_chao[i]) <= chao.se);
        if (i >= 1) assert_true(fabs(k1.e.value - k1_true) <= k1.se);
        assert_true(chao.ws.min >= chao.e.value - chao.se && chao.ws.max <= chao.e.value + chao.se);
    }
    /* converges: within 1.5 % at 10^6 symbols */
    assert_true(fabs(err_chao[4]) < 0.015);
    (void)err_seen;
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scan_order_and_x),
        cmocka_unit_test(test_counts_brute_force),
        cmocka_unit_test(test_iid_uniform),
        cmocka_unit_test(test_golden_mean),
        cmocka_unit_test(test_period17),
        cmocka_unit_test(test_period_with_transient),
        cmocka_unit_test(test_bernoulli),
        cmocka_unit_test(test_goy),
        cmocka_unit_test(test_plateau),
        cmocka_unit_test(test_chao1_well_sampled),
        cmocka_unit_test(test_markov_k0_converges),
        cmocka_unit_test(test_chao1_count),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
