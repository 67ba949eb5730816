/* sym_boot.h: moving-block bootstrap of the block entropies (Kunsch 1989), which respects the
 * correlation of overlapping words and of the symbols themselves. The series resampled is the
 * embedded one: the word of length len starting at each position 0..M-len. A replicate draws
 * ceil(T/block) blocks of `block` consecutive positions with uniform random starts (splitmix64
 * from a seed: reproducible bit for bit) and weights each position by how often it was drawn;
 * the count of a word of any length n <= len is then the sum of the weights of the positions
 * where it starts, so no word is made up at the junctions between blocks. */
#ifndef TC_SYM_BOOT_H
#define TC_SYM_BOOT_H

#include <stddef.h>
#include <stdint.h>

#include "analysis/sym.h"

struct sym_boot;
/* NULL: out of memory, or fewer than 2 positions. len <= sym_max_len(L). */
struct sym_boot *sym_boot_new(const uint32_t *s, size_t m, int L, int len, const double *q, int nq);
void sym_boot_free(struct sym_boot *bt);
size_t sym_boot_positions(const struct sym_boot *bt); /* T = M - len + 1 */
/* One replicate: out[n-1] for n = 1..len (words = total weight, distinct, singles, doubles,
 * renyi[k] for the q given to sym_boot_new). rng is advanced. */
void sym_boot_replicate(struct sym_boot *bt, size_t block, uint64_t *rng, struct sym_block *out);

/* The default block length: M^(1/3) (the order that minimises the error of the variance
 * estimate) but at least 4 len, so that a block holds several whole words. */
size_t sym_boot_block_auto(size_t m, int len);
uint64_t sym_boot_rand(uint64_t *state); /* splitmix64 */

#endif
