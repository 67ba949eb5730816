/* analyze_print.c: what `tcpchaos analyze` prints on stdout: the headline numbers. */
#include <math.h>
#include <stdio.h>

#include "cli/analyze.h"

/* "%.4f", or "n/a" for a number that was not measured. */
static const char *f4(char *buf, double x)
{
    if (isnan(x))
        snprintf(buf, 16, "n/a");
    else
        snprintf(buf, 16, "%.4f", x);
    return buf;
}

/* K = value +- error (estimator, window); its parts; the other estimator and the paper's window
 * (with its bootstrap error). */
static void entropy(const char *name, const struct ana_fit *f)
{
    if (!f->ok) {
        printf("  %-4s   not measured (n %d..%d: too short)\n", name, f->lo, f->hi);
        return;
    }
    const struct sym_est *e = &f->e;
    int plateau = f->est == SYM_EST_PLATEAU;
    char b[4][16];
    printf("  %-4s = %.4f +- %s   (%s, n %d..%d, %s%s)\n", name, f->f.slope,
           f4(b[0], f->f.se_slope), plateau ? "plateau of h(n)" : "slope of H(n)", f->lo, f->hi,
           f->user            ? "user"
           : f->plateau_found ? "auto"
                              : "auto, no plateau",
           f->k == SYM_H_CHAO1 ? ", Chao1 count" : "");
    /* the estimator's own error, then every reasonable window (folded into the error when the
     * window is automatic) */
    printf("         error: %s %s", plateau ? "spread" : "fit",
           f4(b[1], plateau ? e->spread : e->slope.se_slope));
    if (f->ws.windows)
        printf(", windows n %d..%d %.4f..%.4f", f->search_lo, f->search_hi, f->ws.min, f->ws.max);
    printf(", bootstrap %s;  %s %.4f;  paper (slope n 1..%d) ", f4(b[2], f->se_boot),
           plateau ? "slope" : "plateau", plateau ? e->slope.slope : e->plateau, f->paper_hi);
    if (f->paper_ok)
        printf("%.4f +- %s\n", f->paper.slope, f4(b[3], f->paper_se_boot));
    else
        printf("n/a\n");
}

static void dimension(const char *name, const struct ana_fit *f, const struct ana_result *r)
{
    char range[64] = "no scales", b[3][16];
    if (f->lo >= 0 && f->hi < r->nscales && f->lo <= f->hi)
        snprintf(range, sizeof range, "eps %.4g..%.4g", r->scales[f->hi].eps, r->scales[f->lo].eps);
    if (!f->ok) {
        printf("  %-4s   not measured (%s: too short)\n", name, range);
        return;
    }
    printf("  %-4s = %.4f +- %s   (%s, %s)\n", name, f->f.slope, f4(b[0], f->f.se_slope), range,
           f->user            ? "user"
           : f->plateau_found ? "auto"
                              : "auto, no plateau of the local slopes");
    printf("         error: window %s, bootstrap %s\n", f4(b[1], f->se_window),
           f4(b[2], f->se_boot));
}

void analyze_print(const struct ana_opts *o, const struct ana_result *r, const char *out)
{
    printf("%zu symbols over %d flows (%zu events skipped)\n", r->m, r->L, r->skipped);
    if (r->boot.replicates)
        printf("  errors: window (+) moving-block bootstrap, %d replicates of blocks of %zu\n",
               r->boot.replicates, r->boot.block);
    entropy("K0", &r->k0);
    for (int k = 0; k < o->nq; k++) {
        char name[16];
        snprintf(name, sizeof name, "K%g", o->q[k]);
        if (o->q[k] != 0) entropy(name, &r->kq[k]);
    }
    if (r->sat.detected)
        printf("  N(n) grows linearly from n = %d: %.1f n %+.1f\n", r->sat.from_n, r->sat.lin.slope,
               r->sat.lin.intercept);
    if (r->period.found)
        printf("  period %zu after a transient of %zu symbols\n", r->period.period,
               r->period.transient);
    if (r->nscales) {
        dimension("D0", &r->d0, r);
        dimension("D2", &r->d2, r);
    }
    printf("written %s/\n", out);
}
