/* cmp_report.c: the comparison of two run directories and its text report (cmp_report.h);
 * the JSON form is cmp_json.c. */
#include "analysis/cmp_report.h"

#include <math.h>
#include <stdlib.h>

double cmp_rel(double a, double b)
{
    return a != 0 ? (b - a) / fabs(a) : (b == a ? 0 : NAN);
}

static int winner(const struct rundir *r)
{
    int w = 0;
    for (int k = 1; k <= r->nflows; k++)
        if (r->flow[k - 1].share.have && (!w || r->flow[k - 1].share.v > r->flow[w - 1].share.v))
            w = k;
    return w;
}

static long drops(const struct rundir *r, int k)
{
    long n = 0;
    for (long i = 0; i < r->nloss; i++)
        n += r->loss[i].flow == k;
    return n;
}

void cmp_compute(struct cmp_result *c, const struct rundir *a, const struct rundir *b)
{
    c->a = a;
    c->b = b;
    c->nflows = a->nflows > b->nflows ? a->nflows : b->nflows;
    c->first = cmp_first_diff(a, b);
    c->winner_a = winner(a);
    c->winner_b = winner(b);
    c->energy = cmp_energy_distance(a, b);
    c->jsd[0] = NAN;
    for (int n = 1; n <= CMP_MAX_WORD; n++)
        c->jsd[n] = cmp_word_jsd(a, b, n);
}

void cmp_flow_rows(const struct cmp_result *c, int k, struct cmp_row rows[CMP_FLOW_ROWS])
{
    const struct rundir *a = c->a, *b = c->b;
    const struct rundir_flow *fa = &a->flow[k - 1], *fb = &b->flow[k - 1];
    int ia = k <= a->nflows, ib = k <= b->nflows;
    rows[0] = (struct cmp_row){"throughput_share", fa->share.v, fb->share.v, ia && fa->share.have,
                               ib && fb->share.have};
    rows[1] = (struct cmp_row){"drops", (double)drops(a, k), (double)drops(b, k), ia, ib};
    rows[2] = (struct cmp_row){"loss_rate", fa->loss_rate.v, fb->loss_rate.v,
                               ia && fa->loss_rate.have, ib && fb->loss_rate.have};
    rows[3] = (struct cmp_row){"timeouts", fa->timeouts.v, fb->timeouts.v, ia && fa->timeouts.have,
                               ib && fb->timeouts.have};
    double ma = cmp_mean_w_at_loss(a, k), mb = cmp_mean_w_at_loss(b, k);
    rows[4] = (struct cmp_row){"mean_cwnd_at_loss", ma, mb, ia && isfinite(ma), ib && isfinite(mb)};
}

static void row_text(FILE *fp, const struct cmp_row *r, const char *unit_pp)
{
    char a[32] = "n/a", b[32] = "n/a", d[32] = "";
    if (r->have_a) snprintf(a, sizeof a, "%.6g", r->a);
    if (r->have_b) snprintf(b, sizeof b, "%.6g", r->b);
    if (r->have_a && r->have_b) {
        if (unit_pp)
            snprintf(d, sizeof d, "%+.3f pp", 100 * (r->b - r->a));
        else if (isfinite(cmp_rel(r->a, r->b)))
            snprintf(d, sizeof d, "%+.2f%%", 100 * cmp_rel(r->a, r->b));
    }
    fprintf(fp, "  %-26s %14s %14s %12s\n", r->name, a, b, d);
}

static void first_text(FILE *fp, const struct rundir *a, const struct rundir *b, long i)
{
    if (i < 0) {
        fprintf(fp, "first differing loss event: none (all %ld identical)\n", a->nloss);
        return;
    }
    fprintf(fp, "first differing loss event: #%ld (1-based)\n", i + 1);
    for (int s = 0; s < 2; s++) {
        const struct rundir *r = s ? b : a;
        if (i < r->nloss)
            fprintf(fp, "  %s: t=%.9f flow %d seqno %ld\n", s ? "B" : "A", r->loss[i].time,
                    r->loss[i].flow, r->loss[i].seqno);
        else
            fprintf(fp, "  %s: (no event: run has %ld)\n", s ? "B" : "A", r->nloss);
    }
}

int cmp_write_text(FILE *fp, const struct cmp_result *c)
{
    const struct rundir *a = c->a, *b = c->b;
    struct cmp_row rows[CMP_FLOW_ROWS];
    fprintf(fp, "compare  A: %s (%s, %ld losses)\n         B: %s (%s, %ld losses)\n\n", a->path,
            a->engine, a->nloss, b->path, b->engine, b->nloss);
    fprintf(fp, "  %-26s %14s %14s %12s\n", "", "A", "B", "B-A");
    for (int k = 1; k <= c->nflows; k++) {
        fprintf(fp, "flow %d\n", k);
        cmp_flow_rows(c, k, rows);
        for (int i = 0; i < CMP_FLOW_ROWS; i++)
            row_text(fp, &rows[i], i == 0 ? "pp" : NULL);
    }
    fprintf(fp, "winner: A flow %d, B flow %d (%s)\n", c->winner_a, c->winner_b,
            c->winner_a == c->winner_b ? "same" : "DIFFERENT");
    first_text(fp, a, b, c->first);
    fprintf(fp, "invariants (analysis/analysis.json):\n");
    for (int i = 0; i < RD_NANA; i++) {
        struct cmp_row r = {rundir_ana_names[i], a->ana[i].v, b->ana[i].v, a->ana[i].have,
                            b->ana[i].have};
        if (!r.have_a && !r.have_b)
            fprintf(fp, "  %-26s n/a (run tcpchaos analyze)\n", r.name);
        else
            row_text(fp, &r, NULL);
        if (a->ana_err[i].have || b->ana_err[i].have)
            fprintf(fp, "  %-26s %14.3g %14.3g\n", "  +-", a->ana_err[i].v, b->ana_err[i].v);
    }
    fprintf(fp, "loss-word Jensen-Shannon divergence (bits):");
    for (int n = 1; n <= CMP_MAX_WORD; n++)
        fprintf(fp, " n=%d %.6g", n, c->jsd[n]);
    fprintf(fp, "\npoincare energy distance (windows at loss, packets): %.6g\n", c->energy);
    return ferror(fp) ? -1 : 0;
}

int cmp_dirs(const char *dir_a, const char *dir_b, int as_json, FILE *fp, char *err, size_t len)
{
    struct rundir *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    int rc = -2;
    if (!a || !b) {
        snprintf(err, len, "out of memory");
    } else if ((rc = rundir_load(a, dir_a, err, (int)len)) == 0) {
        if ((rc = rundir_load(b, dir_b, err, (int)len)) == 0) {
            struct cmp_result c;
            cmp_compute(&c, a, b);
            if ((as_json ? cmp_write_json : cmp_write_text)(fp, &c) != 0) {
                snprintf(err, len, "writing the comparison failed");
                rc = -2;
            }
            rundir_free(b);
        }
        rundir_free(a);
    }
    free(a);
    free(b);
    return rc;
}
