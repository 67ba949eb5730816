/* bench_analysis.c: the toolkit's speed targets (issue 4): 10^6 symbols, N(n), K1(n), K2(n)
 * for n <= 20 in under 1 s; box counting of 150,000 points over 12 scales in under 1 s.
 * Prints CPU times (best of 3); exits 1 if a target is missed. */
#include "analysis/frac.h"
#include "analysis/sym.h"
#include "analysis/sym_boot.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); /* CPU time: the machine may be shared */
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double bench_words(const uint32_t *s, size_t m)
{
    const double q[] = {0, 1, 2};
    struct sym_block b[20];
    double t0 = now();
    struct sym_index *ix = sym_index_new(s, m, 3, 20);
    if (!ix || sym_blocks(ix, 20, q, 3, b) != 0) exit(2);
    sym_index_free(ix);
    return now() - t0;
}

static double bench_boxes(const double *p, size_t n)
{
    double eps[12];
    struct frac_scale sc[12];
    double t0 = now();
    frac_eps_ladder(frac_extent(p, n, 2), 12, eps);
    if (frac_count(p, n, 2, eps, 12, sc) != 0) exit(2);
    return now() - t0;
}

/* The paper's sample, 150,000 symbols: 100 moving-block replicates of the counts of every word
 * of length <= 12 (what analyze does for the entropies' errors). */
static double bench_boot(const uint32_t *s, size_t m)
{
    const double q[] = {0, 0.5, 1, 2, 3};
    struct sym_block b[12];
    double t0 = now();
    struct sym_boot *bt = sym_boot_new(s, m, 3, 12, q, 5);
    if (!bt) exit(2);
    uint64_t rng = 1;
    for (int r = 0; r < 100; r++)
        sym_boot_replicate(bt, sym_boot_block_auto(m, 12), &rng, b);
    sym_boot_free(bt);
    return now() - t0;
}

int main(void)
{
    size_t m = 1000000, np = 150000;
    uint32_t *s = malloc(m * sizeof *s);
    double *p = malloc(2 * np * sizeof *p);
    if (!s || !p) return 2;
    uint64_t seed = 1;
    for (size_t i = 0; i < m; i++)
        s[i] = (uint32_t)(splitmix(&seed) % 3);
    double x = 0.3, y = 0.2; /* Sierpinski chaos game */
    for (size_t i = 0; i < np; i++) {
        int v = (int)(splitmix(&seed) % 3);
        x = (x + (v == 1) + 0.5 * (v == 2)) / 2;
        y = (y + 0.8660254037844386 * (v == 2)) / 2;
        p[2 * i] = x;
        p[2 * i + 1] = y;
    }
    double tw = 1e9, tb = 1e9, tr = 1e9;
    for (int r = 0; r < 3; r++) {
        double a = bench_words(s, m), b = bench_boxes(p, np), c = bench_boot(s, 150000);
        tw = a < tw ? a : tw;
        tb = b < tb ? b : tb;
        tr = c < tr ? c : tr;
    }
    printf("words: 10^6 symbols, L=3, N(n) K0(n) K1(n) K2(n) for n=1..20: %.3f s (target < 1 s)\n",
           tw);
    printf(
        "boxes: 150000 points, 2-D, 12 scales x %d grids (N and sum p^2): %.3f s (target < 1 s)\n",
        FRAC_GRIDS, tb);
    printf("bootstrap: 150000 symbols, 100 replicates, words <= 12, 5 q: %.3f s (target < 1 s)\n",
           tr);
    free(s);
    free(p);
    return tw < 1 && tb < 1 && tr < 1 ? 0 : 1;
}
