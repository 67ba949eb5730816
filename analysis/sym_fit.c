/* sym_fit.c: fit windows and saturation for the block entropies. */
#include "analysis/sym_fit.h"

#include <math.h>

double sym_unseen(const struct sym_block *b)
{
    double n1 = (double)b->singles, n2 = (double)b->doubles;
    return n2 > 0 ? n1 * n1 / (2 * n2) : n1 * (n1 - 1) / 2;
}

double sym_block_h(const struct sym_block *b, int k)
{
    if (k >= 0) return b->renyi[k];
    double N = (double)b->distinct;
    if (k != SYM_H_CHAO1) return log(N);
    double est = N + sym_unseen(b); /* never more words than there can be */
    return log(b->possible > 0 && est > b->possible ? fmax(N, b->possible) : est);
}

int sym_well_sampled(const struct sym_block *b, int rare_sensitive)
{
    if ((double)b->distinct * SYM_RHO > (double)b->words) return 0;
    return !rare_sensitive || sym_unseen(b) <= SYM_UNSEEN * (double)b->distinct;
}

struct sym_window sym_window_auto(const struct sym_block *b, int nb, int rare_sensitive,
                                  int sat_from)
{
    struct sym_window w = {1, 0, 0};
    for (int n = 1; n <= nb; n++) {
        if (sat_from > 0 && n >= sat_from) break;
        if (!sym_well_sampled(&b[n - 1], rare_sensitive)) break;
        w.hi = n;
    }
    return w;
}

int sym_fit_window(const struct sym_block *b, int nb, int k, struct sym_window w,
                   struct fit_line *out)
{
    if (w.lo < 1 || w.hi > nb || w.hi < w.lo + 1) return -1;
    double x[64], y[64];
    size_t np = 0;
    for (int n = w.lo; n <= w.hi && np < 64; n++) {
        x[np] = n;
        y[np] = sym_block_h(&b[n - 1], k);
        np++;
    }
    return fit_linear(x, y, np, out);
}

/* Relative RMS residual of a linear fit of N(n) and RMS residual of ln N(n) on [lo, hi]. */
static int tail_fits(const struct sym_block *b, int lo, int hi, struct fit_line *lin,
                     double *lin_rel, double *exp_rms)
{
    double x[64], y[64], ly[64];
    size_t np = 0;
    for (int n = lo; n <= hi && np < 64; n++, np++) {
        x[np] = n;
        y[np] = (double)b[n - 1].distinct;
        ly[np] = log(y[np]);
    }
    struct fit_line e;
    if (fit_linear(x, y, np, lin) != 0 || fit_linear(x, ly, np, &e) != 0) return -1;
    double acc = 0;
    for (size_t i = 0; i < np; i++) {
        double r = (y[i] - (lin->intercept + lin->slope * x[i])) / y[i];
        acc += r * r;
    }
    *lin_rel = sqrt(acc / (double)np);
    *exp_rms = e.rms;
    return 0;
}

struct sym_saturation sym_detect_saturation(const struct sym_block *b, int nb)
{
    struct sym_saturation s = {0};
    /* Only lengths not limited by the sample size: there N(n) bends for a trivial reason. */
    int top = 0;
    while (top < nb && (double)b[top].distinct * SYM_RHO_SAT <= (double)b[top].words)
        top++;
    for (int from = 2; from + 3 <= top; from++) {
        struct fit_line lin;
        double lin_rel, exp_rms;
        if (tail_fits(b, from, top, &lin, &lin_rel, &exp_rms) != 0) continue;
        /* linear clearly better than exponential, and a good description by itself */
        if (lin_rel <= 0.02 && lin_rel <= 0.25 * exp_rms + 1e-12 && lin.slope >= 0) {
            s.detected = 1;
            s.from_n = from;
            s.to_n = top;
            s.lin = lin;
            break;
        }
    }
    return s;
}
