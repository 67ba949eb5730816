/* sym_est.c: plateau of h(n) = H(n+1) - H(n) and slope of H(n) over a window (sym_est.h). */
#include "analysis/sym_est.h"

#include <math.h>

int sym_complete_len(const struct sym_block *b, int nb, int L)
{
    int nc = 0;
    double full = 1;
    for (int n = 1; n <= nb; n++) {
        full *= L;
        if ((double)b[n - 1].distinct != full) break;
        nc = n;
    }
    return nc;
}

struct sym_window sym_window_default(const struct sym_block *b, int nb, int L, int rare_sensitive,
                                     int sat_from)
{
    struct sym_window w = sym_window_auto(b, nb, rare_sensitive, sat_from);
    int lo = sym_complete_len(b, w.hi, L) + 1;
    if (lo > w.hi - 2) lo = w.hi - 2;
    w.lo = lo < 1 ? 1 : lo;
    return w;
}

static double diff(const struct sym_block *b, int k, int n)
{
    return sym_block_h(&b[n], k) - sym_block_h(&b[n - 1], k);
}

struct sym_window sym_find_plateau(const struct sym_block *b, int nb, int k, struct sym_window w,
                                   int *found)
{
    *found = 0;
    if (w.lo < 1 || w.hi > nb || w.hi < w.lo + 2) return w;
    struct sym_window best = w;
    for (int a = w.lo; a < w.hi; a++) {
        double lo = INFINITY, hi = -INFINITY, sum = 0;
        if (*found && w.hi - a <= best.hi - best.lo) break; /* cannot be longer */
        for (int e = a; e < w.hi; e++) { /* differences h(a..e): lengths a..e+1 */
            double h = diff(b, k, e);
            lo = fmin(lo, h), hi = fmax(hi, h), sum += h;
            double mean = sum / (e - a + 1);
            if ((hi - lo) / 2 > fmax(SYM_PLATEAU_TOL * fabs(mean), SYM_PLATEAU_ABS)) break;
            if (e == a) continue;
            if (!*found || e - a + 1 > best.hi - best.lo) {
                best.lo = a, best.hi = e + 1;
                *found = 1;
            }
        }
    }
    return best;
}

int sym_estimate(const struct sym_block *b, int nb, int k, struct sym_window w, int est,
                 struct sym_est *out)
{
    out->ok = 0;
    if (w.lo < 1 || w.hi > nb || w.hi < w.lo + 1) return -1;
    if (sym_fit_window(b, nb, k, w, &out->slope) != 0) return -1;
    double hl = sym_block_h(&b[w.lo - 1], k), hh = sym_block_h(&b[w.hi - 1], k);
    out->plateau = (hh - hl) / (w.hi - w.lo);
    out->spread = w.hi - w.lo >= 2 ? 0 : NAN;
    for (int n = w.lo; n < w.hi; n++) {
        double d = fabs(diff(b, k, n) - out->plateau);
        if (d > out->spread) out->spread = d;
    }
    out->value = est == SYM_EST_SLOPE ? out->slope.slope : out->plateau;
    double acc = 0;
    for (int n = w.lo; n <= w.hi; n++)
        acc += sym_block_h(&b[n - 1], k) - out->value * n;
    out->intercept = acc / (w.hi - w.lo + 1);
    out->ok = 1;
    return 0;
}

void sym_window_spread(const struct sym_block *b, int nb, int k, struct sym_window w, int est,
                       struct sym_spread *out)
{
    out->windows = 0;
    out->min = out->max = NAN;
    out->at_min = out->at_max = w;
    if (w.lo < 1 || w.hi > nb) return;
    for (int a = w.lo; a + 2 <= w.hi; a++)
        for (int c = a + 2; c <= w.hi; c++) {
            struct sym_window s = {a, c, w.user};
            struct sym_est e;
            if (sym_estimate(b, nb, k, s, est, &e) != 0) continue;
            if (!out->windows || e.value < out->min) out->min = e.value, out->at_min = s;
            if (!out->windows || e.value > out->max) out->max = e.value, out->at_max = s;
            out->windows++;
        }
}
