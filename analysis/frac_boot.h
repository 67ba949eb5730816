/* frac_boot.h: moving-block bootstrap of the box counts. The points (loss events in time order)
 * are resampled in blocks of consecutive points, as the symbols are (sym_boot.h): every point
 * gets the number of times it was drawn as its weight. For each scale and grid the box of every
 * point is found once (frac_box_ids), so a replicate only adds weights: N(eps) = the fewest
 * boxes with positive weight over the grids, S2 = the largest over the grids of
 * (sum_b C_b^2 - sum_i w_i^2) / (W^2 - sum_i w_i^2) (C_b: a box's weight, W: the total), the
 * pair count without a point's pairs with its own copies. */
#ifndef TC_FRAC_BOOT_H
#define TC_FRAC_BOOT_H

#include <stddef.h>
#include <stdint.h>

#include "analysis/frac.h"

struct frac_boot;
/* Scales s[lo..hi] (their eps), `grids` grids. NULL: out of memory or bad arguments. */
struct frac_boot *frac_boot_new(const double *pts, size_t n, int dim, const struct frac_scale *s,
                                int lo, int hi, int grids);
void frac_boot_free(struct frac_boot *fb);
/* One replicate into out[lo..hi] (eps, boxes, s2; the others zero); rng is advanced. */
void frac_boot_replicate(struct frac_boot *fb, size_t block, uint64_t *rng, struct frac_scale *out);

#endif
