/* sym_fit.h: per-symbol entropies as slopes of block quantities over a window of word lengths
 * chosen where the counts are trustworthy, and detection of linear (periodic) growth of N(n). */
#ifndef TC_SYM_FIT_H
#define TC_SYM_FIT_H

#include "analysis/fit.h"
#include "analysis/sym.h"

/* A word length is well sampled when there are at least SYM_RHO occurrences per distinct word
 * (bounds the plug-in bias of K1(n), about N/(2T), to 0.025) and, for measures that weigh
 * rare words (q < 1, N(n) itself), when the Chao1 estimate of unseen words, n1^2/(2 n2), is
 * at most SYM_UNSEEN of N(n). ln N(n) is then low by less than 0.1, and a slope only by how
 * much that fraction changes across the window; chaotic sequences have rare words at every n,
 * so a much stricter bound would keep only the lengths where all L^n words occur. */
#define SYM_RHO 20.0
#define SYM_UNSEEN 0.10
/* Linear growth is looked for where N(n) <= T/SYM_RHO_SAT: beyond, N(n) bends toward T only
 * because the sample is finite. */
#define SYM_RHO_SAT 5.0

struct sym_window {
    int lo, hi; /* word lengths, inclusive; hi < lo + 1: no fit possible */
    int user;   /* 1 if given by --fit-n */
};

double sym_unseen(const struct sym_block *b); /* Chao1: n1^2/(2 n2), n1(n1-1)/2 if n2 = 0 */
int sym_well_sampled(const struct sym_block *b, int rare_sensitive);
/* The longest run n = 1..hi of well-sampled lengths, capped below `sat_from` (0: none). */
struct sym_window sym_window_auto(const struct sym_block *b, int nb, int rare_sensitive,
                                  int sat_from);

/* N(n) growing linearly (a periodic orbit, or one still being traced out) over the tail. */
struct sym_saturation {
    int detected;
    int from_n, to_n;    /* tail where N(n) = slope*n + intercept */
    struct fit_line lin; /* N(n) vs n over the tail */
};
struct sym_saturation sym_detect_saturation(const struct sym_block *b, int nb);

/* Which block entropy H(n) an estimate is made of: k >= 0 Kq(n) = b->renyi[k]; SYM_H_LNN
 * ln N(n), the words seen; SYM_H_CHAO1 ln(N(n) + sym_unseen), the words seen plus Chao1's
 * estimate of the words that exist but were not seen, at most b->possible = L^n (the K0
 * default: docs/analysis.md). */
#define SYM_H_LNN (-1)
#define SYM_H_CHAO1 (-2)
double sym_block_h(const struct sym_block *b, int k);

/* Slope of H(n) (sym_block_h) vs n over w. */
int sym_fit_window(const struct sym_block *b, int nb, int k, struct sym_window w,
                   struct fit_line *out);

#endif
