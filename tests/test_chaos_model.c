/* test_chaos_model.c: the chaos engines (chaos_engine.h) on the fluid+phase model: a clone
 * continues identically (and slot-by-slot stepping equals one long run), a zero perturbation
 * changes nothing, a perturbation of delta shows as |dw| = delta*sqrt(N), the butterfly twin
 * on paper-3tcp has a first differing loss event, and the packet engine behind the same ops
 * table keeps its own clone identity. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chaos/chaos_engine.h"

#define TEST_FLOWS 64 /* room for the windows of the small scenarios used here */

static struct scenario *load(const char *file, const char *dur)
{
    static struct scenario sc;
    char err[1024], set[64];
    snprintf(set, sizeof set, "duration=%s", dur);
    const char *sets[] = {set};
    int rc = (scenario_free(&sc), scenario_load)(&sc, file, sets, 1, err, sizeof err);
    if (rc) fprintf(stderr, "%s\n", err);
    assert_int_equal(rc, 0);
    return &sc;
}

static void open_at(struct chaos_engine *e, const char *dur, int model, tc_time at)
{
    char err[1024];
    struct scenario *sc = load("scenarios/paper-3tcp.cfg", dur);
    assert_int_equal(chaos_eng_open(e, sc, model, err, sizeof err), 0);
    e->ops->run(e, at);
}

/* Index of the first differing loss event (time, flow, seqno, windows), or -1. */
static long first_diff(const struct chaos_rec *a, const struct chaos_rec *b)
{
    size_t n = a->n < b->n ? a->n : b->n, k = (size_t)a->nflows;
    for (size_t i = 0; i < n; i++)
        if (a->t[i] != b->t[i] || a->flow[i] != b->flow[i] || a->seqno[i] != b->seqno[i] ||
            memcmp(a->w + i * k, b->w + i * k, k * sizeof *a->w) != 0)
            return (long)i;
    return a->n == b->n ? -1 : (long)n;
}

/* Clone e, perturb the twin by dw, run both to `until`: the index of the first differing
 * loss (or -1); *nref: the reference's loss events; *same: states equal at the end. */
static long twins(struct chaos_engine *e, const double *dw, tc_time until, size_t *nref, int *same)
{
    struct chaos_engine t;
    struct chaos_rec ra, rb;
    assert_int_equal(e->ops->clone(&t, e), 0);
    chaos_rec_init(&ra, e->nflows);
    chaos_rec_init(&rb, e->nflows);
    e->ops->attach(e, &ra);
    t.ops->attach(&t, &rb);
    t.ops->perturb(&t, dw);
    e->ops->run(e, until);
    t.ops->run(&t, until);
    long d = first_diff(&ra, &rb);
    *nref = ra.n;
    *same = e->ops->same(e, &t);
    chaos_rec_free(&ra);
    chaos_rec_free(&rb);
    t.ops->free(&t);
    return d;
}

static void model_clone_identity(void **st)
{
    (void)st;
    struct chaos_engine e;
    open_at(&e, "400", 1, 120 * TC_S + 12345);
    assert_string_equal(e.ops->name, "model");
    double zero[TEST_FLOWS] = {0};
    size_t n;
    int same;
    assert_int_equal(twins(&e, zero, 400 * TC_S, &n, &same), -1);
    assert_true(n > 50);
    assert_true(same);
    e.ops->free(&e);
}

static void model_zero_perturbation(void **st)
{
    (void)st;
    struct chaos_engine e, t;
    open_at(&e, "400", 1, 120 * TC_S);
    assert_int_equal(e.ops->clone(&t, &e), 0);
    double zero[TEST_FLOWS] = {0};
    t.ops->perturb(&t, zero);
    assert_true(e.ops->same(&e, &t));
    assert_true(chaos_eng_distance(&e, &t, NULL) == 0);
    t.ops->free(&t);
    size_t n;
    int same;
    assert_int_equal(twins(&e, zero, 400 * TC_S, &n, &same), -1);
    assert_true(same);
    e.ops->free(&e);
}

/* Stepping loss by loss (one slot at a time) gives the same losses as one long run. */
static void model_stepping_equals_run(void **st)
{
    (void)st;
    struct chaos_engine a, b;
    struct chaos_rec ra, rb;
    open_at(&a, "300", 1, 100 * TC_S);
    assert_int_equal(a.ops->clone(&b, &a), 0);
    chaos_rec_init(&ra, a.nflows);
    chaos_rec_init(&rb, b.nflows);
    a.ops->attach(&a, &ra);
    b.ops->attach(&b, &rb);
    a.ops->run(&a, 300 * TC_S);
    while (b.ops->next_loss(&b, &rb, 300 * TC_S) == 0)
        ;
    b.ops->run(&b, 300 * TC_S);
    assert_true(ra.n > 30);
    assert_int_equal(first_diff(&ra, &rb), -1);
    assert_true(a.ops->same(&a, &b));
    chaos_rec_free(&ra);
    chaos_rec_free(&rb);
    a.ops->free(&a);
    b.ops->free(&b);
}

static void model_butterfly(void **st)
{
    (void)st;
    struct chaos_engine e, t;
    open_at(&e, "400", 1, 120 * TC_S);
    double dw[TEST_FLOWS] = {0.01, 0.01, 0.01};
    assert_int_equal(e.ops->clone(&t, &e), 0);
    t.ops->perturb(&t, dw);
    assert_true(fabs(chaos_eng_distance(&e, &t, NULL) - 0.01 * sqrt(3)) < 1e-12);
    assert_false(e.ops->same(&e, &t));
    t.ops->free(&t);
    size_t n;
    int same;
    long d = twins(&e, dw, 400 * TC_S, &n, &same); /* losses counted from the perturbation */
    assert_true(d >= 0);                           /* the twins' loss streams part */
    assert_true((size_t)d < n);
    assert_false(same);
    e.ops->free(&e);
}

static void packet_engine_clone(void **st)
{
    (void)st;
    struct chaos_engine e;
    open_at(&e, "200", 0, 120 * TC_S + 999);
    assert_string_equal(e.ops->name, "packet");
    double zero[TEST_FLOWS] = {0};
    size_t n;
    int same;
    assert_int_equal(twins(&e, zero, 200 * TC_S, &n, &same), -1);
    assert_true(n > 10);
    assert_true(same);
    e.ops->free(&e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(model_clone_identity),      cmocka_unit_test(model_zero_perturbation),
        cmocka_unit_test(model_stepping_equals_run), cmocka_unit_test(model_butterfly),
        cmocka_unit_test(packet_engine_clone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
