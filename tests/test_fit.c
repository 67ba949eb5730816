/* test_fit.c: the fit and fit-window code on synthetic data with a known slope: exact lines,
 * noisy lines (the standard error matches theory), windows on made-up block counts and box
 * counts, and linear-growth detection. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "analysis/fit.h"
#include "analysis/frac.h"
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
    return ((double)(splitmix(s) >> 11) + 0.5) * 0x1.0p-53;
}

static double gauss(uint64_t *s) /* Box-Muller */
{
    return sqrt(-2 * log(unif(s))) * cos(2 * M_PI * unif(s));
}

static void test_exact_line(void **st)
{
    (void)st;
    double x[10], y[10];
    for (int i = 0; i < 10; i++) {
        x[i] = i + 1;
        y[i] = 0.885 * x[i] + 0.078;
    }
    struct fit_line f;
    assert_int_equal(fit_linear(x, y, 10, &f), 0);
    assert_true(fabs(f.slope - 0.885) < 1e-12);
    assert_true(fabs(f.intercept - 0.078) < 1e-12);
    assert_true(f.se_slope < 1e-12 && f.rms < 1e-12);
    assert_int_equal(f.npts, 10);
    /* a sub-range of strided data */
    double xy[20];
    for (int i = 0; i < 10; i++) {
        xy[2 * i] = x[i];
        xy[2 * i + 1] = y[i];
    }
    assert_int_equal(fit_linear_range(xy, xy + 1, 2, 3, 6, &f), 0);
    assert_int_equal(f.npts, 4);
    assert_true(fabs(f.slope - 0.885) < 1e-12);
}

static void test_degenerate(void **st)
{
    (void)st;
    double x[3] = {1, 2, 2}, y[3] = {1, 3, 3};
    struct fit_line f;
    assert_int_equal(fit_linear(x, y, 1, &f), -1);
    assert_int_equal(fit_linear(x, y, 2, &f), 0); /* two points: no error */
    assert_true(isnan(f.se_slope));
    double c[3] = {2, 2, 2};
    assert_int_equal(fit_linear(c, y, 3, &f), -1); /* constant x */
}

/* y = a + b x + N(0, sigma): the reported se matches sigma / sqrt(Sxx) and the slope is
 * within a few se of b, over many independent data sets. */
static void test_noisy_line_errors(void **st)
{
    (void)st;
    uint64_t seed = 17;
    const double b = -1.69, a = 4.2, sigma = 0.05;
    int n = 12, within = 0, trials = 400;
    double sxx = 0, xm = 0, se_sum = 0;
    for (int i = 0; i < n; i++)
        xm += i * 0.3 / n;
    for (int i = 0; i < n; i++)
        sxx += (i * 0.3 - xm) * (i * 0.3 - xm);
    for (int t = 0; t < trials; t++) {
        double x[12], y[12];
        for (int i = 0; i < n; i++) {
            x[i] = i * 0.3;
            y[i] = a + b * x[i] + sigma * gauss(&seed);
        }
        struct fit_line f;
        assert_int_equal(fit_linear(x, y, (size_t)n, &f), 0);
        within += fabs(f.slope - b) <= f.se_slope;
        se_sum += f.se_slope;
    }
    double expect = sigma / sqrt(sxx);
    assert_true(fabs(se_sum / trials - expect) < 0.1 * expect);
    /* about 68 % of slopes within one se (t distribution, 10 dof: 66 %) */
    assert_in_range(within, (int)(0.58 * trials), (int)(0.75 * trials));
}

/* Block counts made up so that lengths 1..7 are well sampled and 8.. are not. */
static void test_sym_window(void **st)
{
    (void)st;
    struct sym_block b[12];
    memset(b, 0, sizeof b);
    for (int n = 1; n <= 12; n++) {
        b[n - 1].n = n;
        b[n - 1].words = 100000;
        b[n - 1].distinct = (uint64_t)pow(3, n) < 100000 ? (uint64_t)pow(3, n) : 99000;
        b[n - 1].renyi[0] = n * 0.7 + 0.1;
    }
    /* 3^7 = 2187 * 20 <= 1e5 but 3^8 * 20 > 1e5 */
    struct sym_window w = sym_window_auto(b, 12, 0, 0);
    assert_int_equal(w.lo, 1);
    assert_int_equal(w.hi, 7);
    w = sym_window_auto(b, 12, 0, 5); /* linear growth from n = 5 */
    assert_int_equal(w.hi, 4);
    /* rare words: n = 4 has many singletons -> Chao1 unseen > 1 % of N */
    b[3].singles = 20;
    b[3].doubles = 5; /* 400 / 10 = 40 unseen of 81 */
    w = sym_window_auto(b, 12, 1, 0);
    assert_int_equal(w.hi, 3);
    assert_int_equal(sym_window_auto(b, 12, 0, 0).hi, 7); /* q >= 1 does not care */
    struct fit_line f;
    w.lo = 2, w.hi = 6;
    assert_int_equal(sym_fit_window(b, 12, 0, w, &f), 0);
    assert_true(fabs(f.slope - 0.7) < 1e-12 && fabs(f.intercept - 0.1) < 1e-12);
    assert_int_equal(f.npts, 5);
    assert_int_equal(sym_fit_window(b, 12, -1, w, &f), 0); /* ln N(n) */
    assert_true(fabs(f.slope - log(3)) < 1e-12);
    w.lo = 3, w.hi = 3;
    assert_int_equal(sym_fit_window(b, 12, 0, w, &f), -1);
}

/* N(n) = 1.387 * 1.718^n up to n = 14, then the paper's 606.3 n - 8034 (values continued). */
static void test_saturation(void **st)
{
    (void)st;
    struct sym_block b[24];
    memset(b, 0, sizeof b);
    for (int n = 1; n <= 24; n++) {
        b[n - 1].words = 10000000;
        double N = n <= 14 ? 1.387 * pow(1.718, n) : 606.3 * n - 8034;
        b[n - 1].distinct = (uint64_t)llround(N);
    }
    struct sym_saturation s = sym_detect_saturation(b, 24);
    assert_true(s.detected);
    assert_in_range(s.from_n, 14, 16);
    assert_int_equal(s.to_n, 24);
    assert_true(fabs(s.lin.slope - 606.3) < 0.5);
    assert_true(fabs(s.lin.intercept + 8034) < 10);
    /* purely exponential: nothing detected */
    for (int n = 1; n <= 24; n++)
        b[n - 1].distinct = (uint64_t)llround(1.387 * pow(1.718, n));
    for (int n = 1; n <= 24; n++)
        b[n - 1].words = 1ULL << 40;
    assert_false(sym_detect_saturation(b, 24).detected);
}

/* Box counts N = 7000 eps^-1.7 and S2 = 0.3 eps^1.5 with the occupancy limit biting at k = 8. */
static void test_frac_window_and_fit(void **st)
{
    (void)st;
    struct frac_scale s[12];
    double eps[12];
    frac_eps_ladder(64, 12, eps);
    assert_true(eps[0] == 32 && eps[11] == 64.0 / 4096);
    for (int k = 0; k < 12; k++) {
        s[k].eps = eps[k];
        s[k].boxes = (uint64_t)llround(7000 * pow(eps[k], -1.7));
        s[k].s2 = 0.3 * pow(eps[k], 1.5);
    }
    size_t npts = 10 * (size_t)s[8].boxes; /* exactly 10 per box at k = 8 */
    int lo, hi;
    frac_window_auto(s, 12, npts, 0, &lo, &hi);
    assert_int_equal(lo, FRAC_COARSE);
    assert_int_equal(hi, 8);
    struct fit_line f;
    assert_int_equal(frac_fit(s, lo, hi, 0, &f), 0);
    assert_true(fabs(f.slope - 1.7) < 1e-3);
    assert_int_equal(frac_fit(s, lo, hi, 2, &f), 0);
    assert_true(fabs(f.slope - 1.5) < 1e-9);
    assert_true(fabs(f.intercept - log10(0.3)) < 1e-9);
    frac_window_eps(s, 12, eps[9], eps[4], &lo, &hi);
    assert_int_equal(lo, 4);
    assert_int_equal(hi, 9);
    s[5].s2 = 0;
    assert_int_equal(frac_fit(s, 4, 9, 2, &f), -1); /* log of 0 refused */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_line),        cmocka_unit_test(test_degenerate),
        cmocka_unit_test(test_noisy_line_errors), cmocka_unit_test(test_sym_window),
        cmocka_unit_test(test_saturation),        cmocka_unit_test(test_frac_window_and_fit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
