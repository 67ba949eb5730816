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

/* Adds point i, whose cell is c; returns the cell's new count. */
static uint64_t table_add(struct table *t, const struct grid *g, size_t i, const int64_t *c)
{
    uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int d = 0; d < g->dim; d++)
        h = mix(h ^ (uint64_t)c[d]);
    int64_t k[FRAC_MAX_DIM];
    for (size_t s = h & (t->cap - 1);; s = (s + 1) & (t->cap - 1)) {
        if (t->count[s] == 0) {
            t->rep[s] = i;
            t->used++;
            return ++t->count[s];
        }
        cell_of(g, t->rep[s], k);
        if (!memcmp(k, c, (size_t)g->dim * sizeof *c)) return ++t->count[s];
    }
}

int frac_count(const double *pts, size_t n, int dim, const double *eps, int neps,
               struct frac_scale *out)
{
    if (dim < 1 || dim > FRAC_MAX_DIM) return -1;
    double lo[FRAC_MAX_DIM];
    for (int d = 0; d < dim; d++) {
        lo[d] = INFINITY;
        for (size_t i = 0; i < n; i++)
            lo[d] = fmin(lo[d], pts[i * (size_t)dim + (size_t)d]);
    }
    struct table t = {0};
    t.cap = 16;
    while (t.cap < 2 * n)
        t.cap <<= 1;
    t.rep = malloc(t.cap * sizeof *t.rep);
    t.count = malloc(t.cap * sizeof *t.count);
    if (!t.rep || !t.count) {
        free(t.rep);
        free(t.count);
        return -1;
    }
    for (int k = 0; k < neps; k++) {
        memset(t.count, 0, t.cap * sizeof *t.count);
        t.used = 0;
        struct grid g = {pts, dim, lo, 1 / eps[k]};
        double pairs = 0;
        for (size_t i = 0; i < n; i++) {
            int64_t c[FRAC_MAX_DIM];
            cell_of(&g, i, c);
            /* the c-th point in a box adds c - 1 unordered pairs: sum c(c-1) counts ordered */
            pairs += 2.0 * (double)(table_add(&t, &g, i, c) - 1);
        }
        out[k].eps = eps[k];
        out[k].boxes = t.used;
        out[k].s2 = n > 1 ? pairs / ((double)n * (double)(n - 1)) : 0;
    }
    free(t.rep);
    free(t.count);
    return 0;
}

void frac_window_auto(const struct frac_scale *s, int ns, size_t npts, int *lo, int *hi)
{
    *lo = FRAC_COARSE;
    *hi = *lo - 1;
    for (int k = *lo; k < ns; k++) {
        if ((double)s[k].boxes * FRAC_MIN_OCC > (double)npts || s[k].s2 <= 0) break;
        *hi = k;
    }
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
    if (q == 0) /* N ~ eps^-D0 */
        out->slope = -out->slope;
    return 0;
}
