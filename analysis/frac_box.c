/* frac_box.c: box counting with an open-addressing hash of integer cell coordinates, one pass
 * over the points per scale (150,000 points x 12 scales in a few tens of ms). */
#include "analysis/frac.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double frac_extent(const double *pts, size_t n, int dim)
{
    double ext = 0;
    for (int d = 0; d < dim; d++) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n; i++) {
            double v = pts[i * (size_t)dim + (size_t)d];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        if (n && hi - lo > ext) ext = hi - lo;
    }
    return ext;
}

void frac_eps_ladder(double extent, int neps, double *eps)
{
    for (int k = 0; k < neps; k++)
        eps[k] = ldexp(extent, -(k + 1));
}

static uint64_t mix(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/* Cells are keyed by the first point that fell in them, so the table costs 16 bytes a slot
 * whatever the dimension; the point's cell is recomputed to compare. */
struct grid {
    const double *pts;
    int dim;
    const double *lo;
    double inv;
};

static void cell_of(const struct grid *g, size_t i, int64_t *c)
{
    const double *p = g->pts + i * (size_t)g->dim;
    for (int d = 0; d < g->dim; d++)
        c[d] = (int64_t)floor((p[d] - g->lo[d]) * g->inv);
}

struct table {
    size_t cap, used;
    size_t *rep; /* first point of the cell */
    uint64_t *count;
};

/* Adds point i, whose cell is c; returns the cell's new count (its slot in *slot if given). */
static uint64_t table_add(struct table *t, const struct grid *g, size_t i, const int64_t *c,
                          size_t *slot)
{
    uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int d = 0; d < g->dim; d++)
        h = mix(h ^ (uint64_t)c[d]);
    int64_t k[FRAC_MAX_DIM];
    for (size_t s = h & (t->cap - 1);; s = (s + 1) & (t->cap - 1)) {
        if (slot) *slot = s;
        if (t->count[s] == 0) {
            t->rep[s] = i;
            t->used++;
            return ++t->count[s];
        }
        cell_of(g, t->rep[s], k);
        if (!memcmp(k, c, (size_t)g->dim * sizeof *c)) return ++t->count[s];
    }
}

/* Offset of grid g, as a fraction of eps in each coordinate: 0 for g = 0 (the grid anchored at
 * the set's lower corner), then a Kronecker sequence frac(g * alpha_d) with alpha_d = frac(sqrt
 * p_d) for the d-th prime: low discrepancy, so a few grids sample the offsets evenly. */
static double grid_offset(int g, int d)
{
    static const double primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
    double a = sqrt(primes[d % 16] + 100.0 * (d / 16)), x = g * (a - floor(a));
    return x - floor(x);
}

static void lower_corner(const double *pts, size_t n, int dim, double *lo)
{
    for (int d = 0; d < dim; d++) {
        lo[d] = INFINITY;
        for (size_t i = 0; i < n; i++)
            lo[d] = fmin(lo[d], pts[i * (size_t)dim + (size_t)d]);
    }
}

static int table_init(struct table *t, size_t n)
{
    memset(t, 0, sizeof *t);
    t->cap = 16;
    while (t->cap < 2 * n)
        t->cap <<= 1;
    t->rep = malloc(t->cap * sizeof *t->rep);
    t->count = calloc(t->cap, sizeof *t->count);
    if (t->rep && t->count) return 0;
    free(t->rep);
    free(t->count);
    return -1;
}

size_t frac_box_ids(const double *pts, size_t n, int dim, double eps, int grid, uint32_t *ids)
{
    if (dim < 1 || dim > FRAC_MAX_DIM || n > UINT32_MAX / 2) return 0;
    double lo[FRAC_MAX_DIM];
    lower_corner(pts, n, dim, lo);
    for (int d = 0; d < dim; d++)
        lo[d] -= grid_offset(grid, d) * eps;
    struct table t;
    if (table_init(&t, n) != 0) return 0;
    struct grid gr = {pts, dim, lo, 1 / eps};
    for (size_t i = 0; i < n; i++) {
        int64_t c[FRAC_MAX_DIM];
        size_t slot;
        cell_of(&gr, i, c);
        table_add(&t, &gr, i, c, &slot);
        ids[i] = (uint32_t)slot;
    }
    size_t cap = t.cap;
    free(t.rep);
    free(t.count);
    return cap;
}

int frac_count_grids(const double *pts, size_t n, int dim, const double *eps, int neps, int grids,
                     struct frac_scale *out)
{
    if (dim < 1 || dim > FRAC_MAX_DIM || grids < 1) return -1;
    double lo[FRAC_MAX_DIM], org[FRAC_MAX_DIM];
    lower_corner(pts, n, dim, lo);
    struct table t;
    if (table_init(&t, n) != 0) return -1;
    for (int k = 0; k < neps; k++) {
        struct frac_scale *o = &out[k];
        o->eps = eps[k];
        o->boxes_mean = o->s2 = 0;
        o->boxes = INFINITY;
        for (int g = 0; g < grids; g++) {
            memset(t.count, 0, t.cap * sizeof *t.count);
            t.used = 0;
            for (int d = 0; d < dim; d++) /* the grid moved down by a fraction of a box */
                org[d] = lo[d] - grid_offset(g, d) * eps[k];
            struct grid gr = {pts, dim, org, 1 / eps[k]};
            double pairs = 0;
            for (size_t i = 0; i < n; i++) {
                int64_t c[FRAC_MAX_DIM];
                cell_of(&gr, i, c);
                /* the c-th point in a box adds c - 1 unordered pairs: sum c(c-1) counts ordered */
                pairs += 2.0 * (double)(table_add(&t, &gr, i, c, NULL) - 1);
            }
            double nb = (double)t.used;
            if (g == 0) o->boxes_anchored = t.used;
            o->boxes_mean += nb / grids;
            o->boxes = fmin(o->boxes, nb);
            o->s2 = fmax(o->s2, n > 1 ? pairs / ((double)n * (double)(n - 1)) : 0);
        }
    }
    free(t.rep);
    free(t.count);
    return 0;
}

int frac_count(const double *pts, size_t n, int dim, const double *eps, int neps,
               struct frac_scale *out)
{
    return frac_count_grids(pts, n, dim, eps, neps, FRAC_GRIDS, out);
}

/* Local slope between scales k-1 and k: -d log N / d log eps (q = 0) or d log S2 / d log eps. */
double frac_local_slope(const struct frac_scale *s, int k, int q)
{
    double a = q == 0 ? s[k - 1].boxes : s[k - 1].s2, b = q == 0 ? s[k].boxes : s[k].s2;
    if (a <= 0 || b <= 0) return NAN;
    double d = (log(b) - log(a)) / (log(s[k].eps) - log(s[k - 1].eps));
    return q == 0 ? -d : d;
}

int frac_window_auto(const struct frac_scale *s, int ns, size_t npts, int q, int *lo, int *hi)
{
    *lo = FRAC_COARSE;
    *hi = *lo - 1;
    for (int k = *lo; k < ns; k++) {
        if (s[k].boxes * FRAC_MIN_OCC > (double)npts || s[k].s2 <= 0) break;
        *hi = k;
    }
    /* The longest run of at least FRAC_PLATEAU local slopes (slope k: scales k-1, k) all within
     * FRAC_TOL of their mean; of equal runs the finest. None: the whole sampled range. */
    int best_a = 0, best_b = -1;
    for (int a = *lo + 1; a <= *hi; a++) {
        double sum = 0, mn = INFINITY, mx = -INFINITY;
        for (int b = a; b <= *hi; b++) {
            double v = frac_local_slope(s, b, q);
            if (isnan(v)) break;
            sum += v, mn = fmin(mn, v), mx = fmax(mx, v);
            double mean = sum / (b - a + 1), tol = FRAC_TOL * fabs(mean);
            if (mx - mean > tol || mean - mn > tol) break;
            if (b - a + 1 >= FRAC_PLATEAU && b - a >= best_b - best_a) best_a = a, best_b = b;
        }
    }
    if (best_b < 0) return 0;
    *lo = best_a - 1;
    *hi = best_b;
    return 1;
}

void frac_window_eps(const struct frac_scale *s, int ns, double a, double b, int *lo, int *hi)
{
    *lo = ns;
    *hi = -1;
    for (int k = 0; k < ns; k++) {
        if (s[k].eps >= a * (1 - 1e-12) && s[k].eps <= b * (1 + 1e-12)) {
            *lo = k < *lo ? k : *lo;
            *hi = k > *hi ? k : *hi;
        }
    }
}

int frac_fit(const struct frac_scale *s, int lo, int hi, int q, struct fit_line *out)
{
    double x[64], y[64];
    size_t np = 0;
    for (int k = lo; k <= hi && np < 64; k++) {
        double v = q == 0 ? (double)s[k].boxes : s[k].s2;
        if (v <= 0) return -1;
        x[np] = log10(s[k].eps);
        y[np] = log10(v);
        np++;
    }
    if (fit_linear(x, y, np, out) != 0) return -1;
    if (q == 0) /* N ~ eps^-D0 (+ 0.0: no "-0" for a finite set) */
        out->slope = -out->slope + 0.0;
    return 0;
}
