/* chaos_ana.h: the entropies of a loss record, measured by the analysis toolkit exactly as
 * `tcpchaos analyze` does (automatic fit windows), written into an analysis/ directory. */
#ifndef TC_CHAOS_ANA_H
#define TC_CHAOS_ANA_H

#include <stddef.h>

#include "chaos/chaos.h"

struct chaos_entropies {
    int ok[3];          /* K0, K1, K2 fitted */
    double K[3], se[3]; /* value and standard error of the slope */
    int lo[3], hi[3];   /* word-length windows */
    /* K0 refitted over K2's window (the toolkit's K0 window also demands few unseen words,
     * which can leave only n = 1..3 where every word occurs and K0 = ln L exactly) */
    int ok0w;
    double K0w, K0w_se;
    size_t symbols;
    char notice[256]; /* gnuplot notice, if any */
};

/* Losses [from, to) of r, analysed into dir (created by the caller). 0, or -1 with err. */
int chaos_entropies(const struct chaos_rec *r, size_t from, size_t to, const char *scenario,
                    const char *dir, int render, struct chaos_entropies *e, char *err,
                    size_t errlen);

#endif
