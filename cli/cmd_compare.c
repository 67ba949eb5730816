/* cmd_compare.c: `tcpchaos compare DIR_A DIR_B [--json]`: two runs side by side (per-flow share,
 * drops, loss rate, timeouts, mean cwnd at loss, winner, first differing loss event, invariants,
 * loss-word divergences, Poincare-cloud distance). Same input -> byte-identical output. */
#include "core/jstr.h"
#include "cli/cli.h"
#include "cli/cmp_metrics.h"
#include "cli/rundir.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *fp)
{
    fprintf(fp, "usage: tcpchaos compare DIR_A DIR_B [--json]\n"
                "  DIR_A, DIR_B: run directories (tcpchaos run, tcpchaos import-ns2, ...).\n");
}

static double rel(double a, double b)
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

static json_t *jnum(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}
static json_t *jval(struct rundir_val v)
{
    return v.have ? json_real(v.v) : json_null();
}

struct row {
    const char *name;
    double a, b;
    int have_a, have_b;
};

static json_t *row_json(const struct row *r)
{
    json_t *o = json_object();
    json_object_set_new(o, "a", r->have_a ? jnum(r->a) : json_null());
    json_object_set_new(o, "b", r->have_b ? jnum(r->b) : json_null());
    json_object_set_new(o, "diff", r->have_a && r->have_b ? jnum(r->b - r->a) : json_null());
    json_object_set_new(o, "rel_diff",
                        r->have_a && r->have_b ? jnum(rel(r->a, r->b)) : json_null());
    return o;
}

static void row_text(const struct row *r, const char *unit_pp)
{
    char a[32] = "n/a", b[32] = "n/a", d[32] = "";
    if (r->have_a) snprintf(a, sizeof a, "%.6g", r->a);
    if (r->have_b) snprintf(b, sizeof b, "%.6g", r->b);
    if (r->have_a && r->have_b) {
        if (unit_pp)
            snprintf(d, sizeof d, "%+.3f pp", 100 * (r->b - r->a));
        else if (isfinite(rel(r->a, r->b)))
            snprintf(d, sizeof d, "%+.2f%%", 100 * rel(r->a, r->b));
    }
    printf("  %-26s %14s %14s %12s\n", r->name, a, b, d);
}

static void flow_rows(const struct rundir *a, const struct rundir *b, int k, struct row *rows)
{
    const struct rundir_flow *fa = &a->flow[k - 1], *fb = &b->flow[k - 1];
    int ia = k <= a->nflows, ib = k <= b->nflows;
    rows[0] = (struct row){"throughput_share", fa->share.v, fb->share.v, ia && fa->share.have,
                           ib && fb->share.have};
    rows[1] = (struct row){"drops", (double)drops(a, k), (double)drops(b, k), ia, ib};
    rows[2] = (struct row){"loss_rate", fa->loss_rate.v, fb->loss_rate.v, ia && fa->loss_rate.have,
                           ib && fb->loss_rate.have};
    rows[3] = (struct row){"timeouts", fa->timeouts.v, fb->timeouts.v, ia && fa->timeouts.have,
                           ib && fb->timeouts.have};
    double ma = cmp_mean_w_at_loss(a, k), mb = cmp_mean_w_at_loss(b, k);
    rows[4] = (struct row){"mean_cwnd_at_loss", ma, mb, ia && isfinite(ma), ib && isfinite(mb)};
}

static json_t *first_json(const struct rundir *a, const struct rundir *b, long i)
{
    json_t *o = json_object();
    json_object_set_new(o, "index", i < 0 ? json_null() : json_integer(i + 1));
    for (int s = 0; s < 2; s++) {
        const struct rundir *r = s ? b : a;
        json_t *e = json_null();
        if (i >= 0 && i < r->nloss) {
            e = json_object();
            json_object_set_new(e, "time", json_real(r->loss[i].time));
            json_object_set_new(e, "flow", json_integer(r->loss[i].flow));
            json_object_set_new(e, "seqno", json_integer(r->loss[i].seqno));
        }
        json_object_set_new(o, s ? "b" : "a", e);
    }
    return o;
}

static void first_text(const struct rundir *a, const struct rundir *b, long i)
{
    if (i < 0) {
        printf("first differing loss event: none (all %ld identical)\n", a->nloss);
        return;
    }
    printf("first differing loss event: #%ld (1-based)\n", i + 1);
    for (int s = 0; s < 2; s++) {
        const struct rundir *r = s ? b : a;
        if (i < r->nloss)
            printf("  %s: t=%.9f flow %d seqno %ld\n", s ? "B" : "A", r->loss[i].time,
                   r->loss[i].flow, r->loss[i].seqno);
        else
            printf("  %s: (no event: run has %ld)\n", s ? "B" : "A", r->nloss);
    }
}

static int report(const struct rundir *a, const struct rundir *b, int as_json)
{
    int nf = a->nflows > b->nflows ? a->nflows : b->nflows;
    long first = cmp_first_diff(a, b);
    int wa = winner(a), wb = winner(b);
    double jsd[CMP_MAX_WORD + 1], ed = cmp_energy_distance(a, b);
    for (int n = 1; n <= CMP_MAX_WORD; n++)
        jsd[n] = cmp_word_jsd(a, b, n);
    struct row rows[5];
    if (!as_json) {
        printf("compare  A: %s (%s, %ld losses)\n         B: %s (%s, %ld losses)\n\n", a->path,
               a->engine, a->nloss, b->path, b->engine, b->nloss);
        printf("  %-26s %14s %14s %12s\n", "", "A", "B", "B-A");
        for (int k = 1; k <= nf; k++) {
            printf("flow %d\n", k);
            flow_rows(a, b, k, rows);
            for (int i = 0; i < 5; i++)
                row_text(&rows[i], i == 0 ? "pp" : NULL);
        }
        printf("winner: A flow %d, B flow %d (%s)\n", wa, wb, wa == wb ? "same" : "DIFFERENT");
        first_text(a, b, first);
        printf("invariants (analysis/analysis.json):\n");
        for (int i = 0; i < RD_NANA; i++) {
            struct row r = {rundir_ana_names[i], a->ana[i].v, b->ana[i].v, a->ana[i].have,
                            b->ana[i].have};
            if (!r.have_a && !r.have_b)
                printf("  %-26s n/a (run tcpchaos analyze)\n", r.name);
            else
                row_text(&r, NULL);
            if (a->ana_err[i].have || b->ana_err[i].have)
                printf("  %-26s %14.3g %14.3g\n", "  +-", a->ana_err[i].v, b->ana_err[i].v);
        }
        printf("loss-word Jensen-Shannon divergence (bits):");
        for (int n = 1; n <= CMP_MAX_WORD; n++)
            printf(" n=%d %.6g", n, jsd[n]);
        printf("\npoincare energy distance (windows at loss, packets): %.6g\n", ed);
        return EXIT_OK;
    }
    json_t *o = json_object(), *fl = json_array(), *w = json_object(), *an = json_object(),
           *jw = json_array();
    json_object_set_new(o, "a", tc_jstr(a->path));
    json_object_set_new(o, "b", tc_jstr(b->path));
    json_object_set_new(o, "losses_a", json_integer(a->nloss));
    json_object_set_new(o, "losses_b", json_integer(b->nloss));
    for (int k = 1; k <= nf; k++) {
        json_t *f = json_object();
        json_object_set_new(f, "flow", json_integer(k));
        flow_rows(a, b, k, rows);
        for (int i = 0; i < 5; i++)
            json_object_set_new(f, rows[i].name, row_json(&rows[i]));
        json_array_append_new(fl, f);
    }
    json_object_set_new(o, "flows", fl);
    json_object_set_new(w, "a", wa ? json_integer(wa) : json_null());
    json_object_set_new(w, "b", wb ? json_integer(wb) : json_null());
    json_object_set_new(w, "same", json_boolean(wa == wb && wa));
    json_object_set_new(o, "winner", w);
    json_object_set_new(o, "first_difference", first_json(a, b, first));
    for (int i = 0; i < RD_NANA; i++) {
        json_t *x = json_object();
        json_object_set_new(x, "a", jval(a->ana[i]));
        json_object_set_new(x, "a_err", jval(a->ana_err[i]));
        json_object_set_new(x, "b", jval(b->ana[i]));
        json_object_set_new(x, "b_err", jval(b->ana_err[i]));
        json_object_set_new(x, "rel_diff",
                            a->ana[i].have && b->ana[i].have ? jnum(rel(a->ana[i].v, b->ana[i].v))
                                                             : json_null());
        json_object_set_new(an, rundir_ana_names[i], x);
    }
    json_object_set_new(o, "invariants", an);
    for (int n = 1; n <= CMP_MAX_WORD; n++) {
        json_t *x = json_object();
        json_object_set_new(x, "n", json_integer(n));
        json_object_set_new(x, "jsd_bits", jnum(jsd[n]));
        json_array_append_new(jw, x);
    }
    json_object_set_new(o, "word_jsd", jw);
    json_object_set_new(o, "poincare_energy_distance", jnum(ed));
    json_dumpf(o, stdout, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    printf("\n");
    json_decref(o);
    return EXIT_OK;
}

int cmd_compare(int argc, char **argv)
{
    const char *da = NULL, *db = NULL;
    int as_json = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            as_json = 1;
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return EXIT_OK;
        } else if (argv[i][0] != '-' && !da)
            da = argv[i];
        else if (argv[i][0] != '-' && !db)
            db = argv[i];
        else {
            fprintf(stderr, "tcpchaos compare: unexpected argument '%s'\n", argv[i]);
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (!da || !db) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    struct rundir *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    char err[4400];
    int rc = EXIT_BADINPUT;
    if (a && b && rundir_load(a, da, err, sizeof err) == 0) {
        if (rundir_load(b, db, err, sizeof err) == 0) {
            rc = report(a, b, as_json);
            rundir_free(b);
        }
        rundir_free(a);
    }
    if (rc != EXIT_OK) fprintf(stderr, "tcpchaos compare: %s\n", a && b ? err : "out of memory");
    free(a);
    free(b);
    return rc;
}
