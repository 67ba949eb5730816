/* sym_est.h: per-symbol entropies from block entropies H(n) (H = ln N(n) for K0, Kq(n) for
 * Kq): the plateau of the differences h(n) = H(n+1) - H(n) (the default), or the slope of H(n)
 * over a window of word lengths. The automatic window starts after the lengths where every
 * word exists (N(n) = L^n says nothing about forbidden words) and ends at the sampling limit. */
#ifndef TC_SYM_EST_H
#define TC_SYM_EST_H

#include "analysis/fit.h"
#include "analysis/sym.h"
#include "analysis/sym_fit.h"

enum sym_estimator { SYM_EST_PLATEAU, SYM_EST_SLOPE };
#define SYM_PAPER_N 12 /* the paper fits the slope of H(n) over n = 1..12 */

/* Largest n <= nb with N(n) = L^n (every word of length n seen); 0 if none. */
int sym_complete_len(const struct sym_block *b, int nb, int L);
/* The automatic window: sym_window_auto's end B; start A = (last complete length) + 1, moved
 * down to B - 2 when that leaves fewer than three lengths (e.g. i.i.d. symbols, where every
 * length up to B is complete and h(n) = ln L throughout). */
struct sym_window sym_window_default(const struct sym_block *b, int nb, int L, int rare_sensitive,
                                     int sat_from);

/* A plateau: consecutive h(n) whose range is at most 2 SYM_PLATEAU_TOL of their mean (at least
 * 2 SYM_PLATEAU_ABS nats), over at least two differences (three lengths). */
#define SYM_PLATEAU_TOL 0.02
#define SYM_PLATEAU_ABS 0.002

/* The longest plateau of h(n) inside w; of equal ones the first: at longer words h(n) falls for
 * the finite sample and, in a cellular phase space, for the finite number of cells. Returns the
 * window of lengths lo..hi it spans (h(lo..hi-1)) with found = 1; or w itself with found = 0
 * when no two consecutive differences agree (no plateau: h(n) still converging). */
struct sym_window sym_find_plateau(const struct sym_block *b, int nb, int k, struct sym_window w,
                                   int *found);

struct sym_est {
    int ok;
    double value;     /* the entropy of the chosen estimator */
    double intercept; /* c of H(n) ~ value * n + c: mean of H(n) - value n over the window */
    /* plateau: mean of h(n), n = lo..hi-1 = (H(hi) - H(lo)) / (hi - lo); spread: the largest
     * |h(n) - plateau| over the window (NaN with one difference). Any sub-window's plateau lies
     * within spread of the window's. */
    double plateau, spread;
    struct fit_line slope; /* H(n) vs n over lo..hi, with GSL's standard errors */
};
/* Both estimators over w (needs w.hi >= w.lo + 1); value = the one named by est. 0, or -1. */
int sym_estimate(const struct sym_block *b, int nb, int k, struct sym_window w, int est,
                 struct sym_est *out);

/* The reasonable windows of a search window w (sym_window_default: after the complete lengths,
 * up to the sampling limit): every [a, c] inside w with at least two differences (c >= a + 2),
 * each estimated whole by est. Their range is what the choice of window can move the entropy
 * by; analyze folds the largest distance from the reported value into its error. */
struct sym_spread {
    int windows; /* how many; 0: w spans fewer than two differences (min, max NaN) */
    double min, max;
    struct sym_window at_min, at_max;
};
void sym_window_spread(const struct sym_block *b, int nb, int k, struct sym_window w, int est,
                       struct sym_spread *out);

#endif
