/* test_frac.c: box-counting and correlation dimensions of sets with known dimension, and the
 * projection onto the sum w = const plane. Points come from a fixed-seed splitmix64. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include "analysis/frac.h"
#include "analysis/psec.h"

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

enum { NPTS = 150000, NEPS = 12 };

struct dims {
    double d0, d2, se0;
    int lo, hi, lo2, hi2;
};

/* D0 and D2 as analyze measures them: FRAC_GRIDS shifted grids (minimum cover for N), each
 * dimension over its own window chosen from the local slopes. */
static struct dims measure_n(const double *pts, size_t n, int dim, int neps)
{
    double eps[40];
    struct frac_scale s[40];
    frac_eps_ladder(frac_extent(pts, n, dim), neps, eps);
    assert_int_equal(frac_count(pts, n, dim, eps, neps, s), 0);
    struct dims d;
    assert_int_equal(frac_window_auto(s, neps, n, 0, &d.lo, &d.hi), 1);
    assert_int_equal(frac_window_auto(s, neps, n, 2, &d.lo2, &d.hi2), 1);
    assert_true(d.hi >= d.lo + 2 && d.hi2 >= d.lo2 + 2);
    struct fit_line f0, f2;
    assert_int_equal(frac_fit(s, d.lo, d.hi, 0, &f0), 0);
    assert_int_equal(frac_fit(s, d.lo2, d.hi2, 2, &f2), 0);
    d.d0 = f0.slope;
    d.se0 = f0.se_slope;
    d.d2 = f2.slope;
    print_message("D0 = %.4f +- %.4f (scales %d..%d), D2 = %.4f (%d..%d)\n", d.d0, d.se0, d.lo,
                  d.hi, d.d2, d.lo2, d.hi2);
    return d;
}

static struct dims measure(const double *pts, size_t n, int dim)
{
    return measure_n(pts, n, dim, NEPS);
}

/* Chaos game on an equilateral triangle: not aligned with the dyadic grid. */
static void test_sierpinski(void **st)
{
    (void)st;
    double *p = malloc(2 * NPTS * sizeof *p);
    const double vx[3] = {0, 1, 0.5}, vy[3] = {0, 0, sqrt(3) / 2};
    double x = 0.3, y = 0.2;
    uint64_t seed = 42;
    for (size_t i = 0; i < NPTS + 100; i++) {
        int v = (int)(splitmix(&seed) % 3);
        x = (x + vx[v]) / 2;
        y = (y + vy[v]) / 2;
        if (i >= 100) {
            p[2 * (i - 100)] = x;
            p[2 * (i - 100) + 1] = y;
        }
    }
    struct dims d = measure(p, NPTS, 2);
    /* one grid anchored at the corner gave 1.604; the best of 8 shifted grids 1.590 */
    assert_true(fabs(d.d0 - log(3) / log(2)) < 0.02);
    assert_true(fabs(d.d2 - log(3) / log(2)) < 0.02);
    free(p);
}

static void test_square(void **st)
{
    (void)st;
    double *p = malloc(2 * NPTS * sizeof *p);
    uint64_t seed = 1;
    for (size_t i = 0; i < 2 * NPTS; i++)
        p[i] = 3 + 2 * unif(&seed);
    struct dims d = measure(p, NPTS, 2);
    assert_true(fabs(d.d0 - 2) < 0.03);
    assert_true(fabs(d.d2 - 2) < 0.03);
    free(p);
}

static void test_segment(void **st)
{
    (void)st;
    double *p = malloc(2 * NPTS * sizeof *p);
    uint64_t seed = 2;
    for (size_t i = 0; i < NPTS; i++) {
        double t = unif(&seed);
        p[2 * i] = 10 * t;
        p[2 * i + 1] = 1 - 3.7 * t; /* slanted: crosses cells at odd places */
    }
    struct dims d = measure(p, NPTS, 2);
    assert_true(fabs(d.d0 - 1) < 0.03);
    assert_true(fabs(d.d2 - 1) < 0.03);
    free(p);
}

/* A square embedded in 6 dimensions (any dimension works; the cells are hashed). */
static void test_plane_in_6d(void **st)
{
    (void)st;
    double *p = malloc(6 * NPTS * sizeof *p);
    uint64_t seed = 4;
    for (size_t i = 0; i < NPTS; i++) {
        double a = unif(&seed), b = unif(&seed);
        const double v[6] = {a, b, a + b, a - b, 0.5 * a, 2 * b};
        for (int k = 0; k < 6; k++)
            p[6 * i + (size_t)k] = v[k];
    }
    struct dims d = measure(p, NPTS, 6);
    assert_true(fabs(d.d0 - 2) < 0.05);
    free(p);
}

/* Middle-thirds Cantor set (ln 2 / ln 3 = 0.631): random ternary digits 0 or 2. */
static void test_cantor(void **st)
{
    (void)st;
    double *p = malloc(NPTS * sizeof *p);
    uint64_t seed = 3;
    for (size_t i = 0; i < NPTS; i++) {
        double x = 0, w = 1.0 / 3;
        for (int k = 0; k < 30; k++, w /= 3)
            x += (splitmix(&seed) & 1) ? 2 * w : 0;
        p[i] = x;
    }
    struct dims d = measure_n(p, NPTS, 1, 14);
    assert_true(fabs(d.d0 - log(2) / log(3)) < 0.02);
    assert_true(fabs(d.d2 - log(2) / log(3)) < 0.02);
    free(p);
}

/* The Henon attractor, a = 1.4, b = 0.3: D0 = 1.26 (Russell, Hanson, Ott 1980), D2 = 1.21-1.22
 * (Grassberger, Procaccia 1983), 150,000 points like the others. */
static void test_henon(void **st)
{
    (void)st;
    size_t n = NPTS;
    double *p = malloc(2 * n * sizeof *p), x = 0, y = 0;
    for (size_t i = 0; i < n + 1000; i++) {
        double xn = 1 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = xn;
        if (i >= 1000) {
            p[2 * (i - 1000)] = x;
            p[2 * (i - 1000) + 1] = y;
        }
    }
    struct dims d = measure_n(p, n, 2, 14);
    assert_true(fabs(d.d0 - 1.26) < 0.02);
    assert_true(fabs(d.d2 - 1.215) < 0.02);
    free(p);
}

/* A point on sum w = Q keeps its distances in the projection (orthonormal basis). */
static void test_projection(void **st)
{
    (void)st;
    const double w[6] = {1, 2, 3, 2, 3, 1}; /* two points, same sum */
    double u[4];
    psec_project(w, 2, 3, u);
    double d3 = 0, d2 = 0;
    for (int k = 0; k < 3; k++)
        d3 += (w[k] - w[3 + k]) * (w[k] - w[3 + k]);
    for (int k = 0; k < 2; k++)
        d2 += (u[k] - u[2 + k]) * (u[k] - u[2 + k]);
    assert_true(fabs(d3 - d2) < 1e-12);
    /* and ignores moves along (1,1,1) */
    const double v[6] = {1, 2, 3, 6, 7, 8};
    psec_project(v, 2, 3, u);
    assert_true(fabs(u[0] - u[2]) < 1e-12 && fabs(u[1] - u[3]) < 1e-12);
    struct psec_stats s;
    psec_sum_stats(w, 2, 3, &s);
    assert_true(s.sum_mean == 6 && s.sum_sd == 0);
}

static void test_counts_exact(void **st)
{
    (void)st;
    /* four points in the corners of a unit square: 4 boxes at eps 1/2, 1 pair-free */
    const double p[8] = {0, 0, 1, 0, 0, 1, 1, 1};
    double eps[2] = {2, 0.5};
    struct frac_scale s[2];
    assert_int_equal(frac_count(p, 4, 2, eps, 2, s), 0);
    assert_int_equal(s[0].boxes, 1);
    assert_true(fabs(s[0].s2 - 1) < 1e-15);
    assert_int_equal(s[1].boxes, 4);
    assert_true(s[1].s2 == 0);
    int lo, hi;
    frac_window_eps(s, 2, 0.4, 1, &lo, &hi);
    assert_int_equal(lo, 1);
    assert_int_equal(hi, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counts_exact), cmocka_unit_test(test_projection),
        cmocka_unit_test(test_sierpinski),   cmocka_unit_test(test_square),
        cmocka_unit_test(test_segment),      cmocka_unit_test(test_cantor),
        cmocka_unit_test(test_plane_in_6d),  cmocka_unit_test(test_henon),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
