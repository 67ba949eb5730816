/* test_sched.c: the event heap (core/sched.c).
 *
 * Order: events pop in (time, stamp, seq) order; with sched_at (stamp = now, seq = arming
 * order) that is a *stable* sort on time, i.e. equal-time events fire in the order they were
 * scheduled, as in ns-2. Checked against a reference sort on 10^5 events with many ties, and
 * against a naive O(n) scheduler under a simulator-like mix of pops, re-arms, moves and
 * cancels. Plus the sched_next/sched_done dispatch protocol and sched_clone. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "core/sched.h"
#include "tests/xorshift.h"

/* Heap invariant and index consistency: heap[ev[id].pos] == id, parent never after child. */
static void check_heap(const struct sched *s)
{
    int armed = 0;
    for (int id = 0; id < s->nev; id++)
        if (s->ev[id].pos >= 0) {
            armed++;
            assert_true(s->ev[id].pos < s->n);
            assert_int_equal(s->heap[s->ev[id].pos].id, id);
            assert_int_equal(s->heap[s->ev[id].pos].ticks, s->ev[id].time * s->div + s->ev[id].sub);
        }
    assert_int_equal(armed, s->n);
    for (int i = 1; i < s->n; i++)
        assert_false(sched_before(&s->ev[s->heap[i].id], &s->ev[s->heap[(i - 1) / 2].id]));
}

struct ref {
    tc_time time, stamp;
    double clk;
    uint64_t seq;
    int id;
    int order; /* arming order, for the stable-sort reference */
};

static int cmp_time_then_order(const void *a, const void *b)
{
    const struct ref *x = a, *y = b;
    if (x->time != y->time) return x->time < y->time ? -1 : 1;
    return x->order < y->order ? -1 : x->order > y->order;
}

static int cmp_key(const void *a, const void *b)
{
    const struct ref *x = a, *y = b;
    if (x->time != y->time) return x->time < y->time ? -1 : 1;
    if (x->clk != y->clk) return x->clk < y->clk ? -1 : 1;
    if (x->stamp != y->stamp) return x->stamp < y->stamp ? -1 : 1;
    return x->seq < y->seq ? -1 : x->seq > y->seq;
}

#define BIG 100000

/* 10^5 events armed with sched_at at random times in [0, 1000): ~100 per time value. */
static void test_order_stable_1e5(void **state)
{
    (void)state;
    struct sched s;
    assert_int_equal(sched_init(&s), 0);
    struct ref *r = calloc(BIG, sizeof *r);
    assert_non_null(r);
    for (int i = 0; i < BIG; i++) {
        int id = sched_event(&s, 0, i);
        assert_int_equal(id, i);
    }
    /* arm in a random permutation of the ids, so id order says nothing */
    int *perm = malloc(sizeof *perm * BIG);
    for (int i = 0; i < BIG; i++)
        perm[i] = i;
    for (int i = BIG - 1; i > 0; i--) {
        int j = (int)(rnd() % (uint64_t)(i + 1));
        int t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (int k = 0; k < BIG; k++) {
        int id = perm[k];
        tc_time t = (tc_time)(rnd() % 1000);
        sched_at(&s, id, t, (double)(t), 0);
        r[k] = (struct ref){.time = t, .id = id, .order = k};
    }
    check_heap(&s);
    assert_int_equal(s.n, BIG);
    qsort(r, BIG, sizeof *r, cmp_time_then_order);
    for (int k = 0; k < BIG; k++) {
        int id = sched_pop(&s);
        if (id != r[k].id)
            fail_msg("pop %d: got event %d (t=%lld), reference (stable sort) says %d (t=%lld)", k,
                     id, (long long)s.ev[id].time, r[k].id, (long long)r[k].time);
        assert_false(sched_pending(&s, id));
    }
    assert_int_equal(sched_pop(&s), -1);
    assert_true(sched_empty(&s));
    free(perm);
    free(r);
    sched_free(&s);
}

/* Explicit keys (as link.c uses sched_set): order is (time, clk, stamp, seq); clk is ns-2's
 * double clock of the same instant, which may differ from time by an ulp either way. */
static void test_order_full_key_1e5(void **state)
{
    (void)state;
    struct sched s;
    assert_int_equal(sched_init(&s), 0);
    struct ref *r = calloc(BIG, sizeof *r);
    for (int i = 0; i < BIG; i++)
        sched_event(&s, 0, i);
    for (int k = 0; k < BIG; k++) {
        int id = (int)(((uint64_t)k * 7919) % BIG); /* a permutation: 7919 is prime, BIG=10^5 */
        tc_time t = (tc_time)(rnd() % 300);
        tc_time st = (tc_time)(rnd() % 20);
        uint64_t seq = rnd() % 1000000; /* seqs need not come in order */
        double clk = (double)t * 1e-9;
        int ulps = (int)(rnd() % 3) - 1;
        clk = ulps < 0 ? nextafter(clk, 0) : ulps > 0 ? nextafter(clk, 1) : clk;
        sched_set(&s, id, t, clk, st, seq);
        r[k] = (struct ref){.time = t, .stamp = st, .clk = clk, .seq = seq, .id = id, .order = k};
    }
    check_heap(&s);
    qsort(r, BIG, sizeof *r, cmp_key);
    struct event prev = {0};
    for (int k = 0; k < BIG; k++) {
        int id = sched_pop(&s);
        assert_true(id >= 0);
        struct event e = s.ev[id];
        assert_true(e.time == r[k].time && e.clk == r[k].clk && e.stamp == r[k].stamp &&
                    e.seq == r[k].seq);
        if (k) assert_false(sched_before(&e, &prev));
        prev = e;
    }
    free(r);
    sched_free(&s);
}

/* ---- a naive reference scheduler: linear scan for the minimum key ---- */
struct naive {
    int armed[1024];
    tc_time time[1024], stamp[1024];
    uint64_t seq[1024];
};

static int naive_min(const struct naive *nv, int nev)
{
    int best = -1;
    for (int i = 0; i < nev; i++) {
        if (!nv->armed[i]) continue;
        if (best < 0)
            best = i;
        else {
            struct event a = {.time = nv->time[i], .stamp = nv->stamp[i], .seq = nv->seq[i]};
            struct event b = {
                .time = nv->time[best], .stamp = nv->stamp[best], .seq = nv->seq[best]};
            if (sched_before(&a, &b)) best = i;
        }
    }
    return best;
}

/* A simulator-like workload through sched_next/sched_done: the firing event is re-armed (often
 * at the same time), other events are moved earlier/later, cancelled or armed. Every dispatch
 * must pick what the naive scheduler picks. */
static void test_against_naive(void **state)
{
    (void)state;
    enum { NEV = 200, STEPS = 100000 };
    struct sched s;
    static struct naive nv;
    memset(&nv, 0, sizeof nv);
    assert_int_equal(sched_init(&s), 0);
    for (int i = 0; i < NEV; i++)
        sched_event(&s, 0, i);
    tc_time now = 0;
    for (int i = 0; i < NEV; i += 2) {
        tc_time t = (tc_time)(rnd() % 50);
        nv.armed[i] = 1;
        nv.time[i] = t;
        nv.stamp[i] = now;
        nv.seq[i] = s.seq;
        sched_at(&s, i, t, (double)(t), now);
    }
    for (int step = 0; step < STEPS; step++) {
        int want = naive_min(&nv, NEV);
        int id = sched_next(&s);
        assert_int_equal(id, want);
        if (id < 0) break;
        assert_true(s.ev[id].time >= now);
        now = s.ev[id].time;
        /* the "handler" */
        uint64_t r = rnd() % 10;
        if (r < 5) { /* re-arm itself, often at now */
            tc_time t = now + (tc_time)(rnd() % 3);
            nv.time[id] = t;
            nv.stamp[id] = now;
            nv.seq[id] = s.seq;
            sched_at(&s, id, t, (double)(t), now);
        } else {
            nv.armed[id] = 0;
        }
        /* touch another event: move (earlier or later), cancel, or arm */
        int o = (int)(rnd() % NEV);
        if (o != id) {
            uint64_t a = rnd() % 4;
            if (a == 0) {
                nv.armed[o] = 0;
                sched_cancel(&s, o);
            } else {
                tc_time t = now + (tc_time)(rnd() % 40);
                nv.armed[o] = 1;
                nv.time[o] = t;
                nv.stamp[o] = now;
                nv.seq[o] = s.seq;
                sched_at(&s, o, t, (double)(t), now);
            }
        }
        sched_done(&s);
        assert_int_equal(sched_pending(&s, id), nv.armed[id]);
        if ((step & 1023) == 0) check_heap(&s);
    }
    check_heap(&s);
    sched_free(&s);
}

static void pop_expect(struct sched *s, const int *ids, int n)
{
    for (int i = 0; i < n; i++)
        assert_int_equal(sched_pop(s), ids[i]);
    assert_int_equal(sched_pop(s), -1);
}

static void test_set_moves(void **state)
{
    (void)state;
    struct sched s;
    sched_init(&s);
    int a = sched_event(&s, 0, 0), b = sched_event(&s, 0, 0), c = sched_event(&s, 0, 0);
    sched_at(&s, a, 10, (double)(10), 0);
    sched_at(&s, b, 20, (double)(20), 0);
    sched_at(&s, c, 30, (double)(30), 0);
    sched_at(&s, c, 5, (double)(5), 0); /* earlier: to the top */
    assert_int_equal(sched_top(&s)->time, 5);
    assert_int_equal(s.heap[0].id, c);
    sched_at(&s, a, 25, (double)(25), 0); /* later: below b */
    check_heap(&s);
    assert_int_equal(s.n, 3); /* moving does not duplicate */
    int want1[] = {c, b, a};
    pop_expect(&s, want1, 3);

    /* re-arming at the same time takes a new seq: it goes after an equal-time event */
    sched_at(&s, a, 10, (double)(10), 0);
    sched_at(&s, b, 10, (double)(10), 0);
    sched_at(&s, a, 10, (double)(10), 0);
    int want2[] = {b, a};
    pop_expect(&s, want2, 2);

    /* the stamp ranks before the seq */
    sched_set(&s, a, 10, (double)(10), 3, 1);
    sched_set(&s, b, 10, (double)(10), 2, 99);
    sched_set(&s, c, 10, (double)(10), 3, 0);
    int want3[] = {b, c, a};
    pop_expect(&s, want3, 3);

    /* equal integer times: the ns-2 clock ranks before stamp and seq; the integer time
     * ranks before the clock */
    sched_set(&s, a, 10, 1.0e-8, 0, 0);
    sched_set(&s, b, 10, nextafter(1.0e-8, 0), 5, 9);
    sched_set(&s, c, 9, 2.0e-8, 7, 7);
    int want4[] = {c, b, a};
    pop_expect(&s, want4, 3);
    sched_free(&s);
}

static void test_cancel(void **state)
{
    (void)state;
    struct sched s;
    sched_init(&s);
    int id[40];
    for (int i = 0; i < 40; i++)
        id[i] = sched_event(&s, 0, i);
    sched_cancel(&s, id[0]); /* idle: no-op */
    assert_int_equal(s.n, 0);
    for (int i = 0; i < 40; i++)
        sched_at(&s, id[i], 100 - i, (double)(100 - i), 0); /* id 39 is earliest */
    sched_cancel(&s, id[39]);                               /* top */
    sched_cancel(&s, id[20]);                               /* middle */
    sched_cancel(&s, (int)s.heap[s.n - 1].id);              /* last slot */
    int last = -1;
    for (int i = 0; i < 40; i++)
        if (i != 39 && i != 20 && !sched_pending(&s, id[i])) last = i;
    assert_true(last >= 0);
    sched_cancel(&s, id[20]); /* twice: no-op */
    check_heap(&s);
    assert_int_equal(s.n, 37);
    assert_false(sched_pending(&s, id[39]));
    assert_false(sched_pending(&s, id[20]));
    sched_at(&s, id[20], 0, (double)(0), 0); /* re-arm after cancel */
    assert_int_equal(sched_pop(&s), id[20]);
    tc_time prev = -1;
    int n = 0, x;
    while ((x = sched_pop(&s)) >= 0) {
        assert_true(x != id[39] && x != id[20] && x != id[last]);
        assert_true(s.ev[x].time >= prev);
        prev = s.ev[x].time;
        n++;
    }
    assert_int_equal(n, 37);
    sched_free(&s);
}

/* sched_next leaves the event in place; sched_done removes it unless the handler re-armed it. */
static void test_next_done(void **state)
{
    (void)state;
    struct sched s;
    sched_init(&s);
    int a = sched_event(&s, 0, 0), b = sched_event(&s, 0, 0), c = sched_event(&s, 0, 0);
    assert_int_equal(sched_next(&s), -1);
    sched_done(&s); /* nothing firing: no-op */

    /* 1. not re-armed: removed by done */
    sched_at(&s, a, 10, (double)(10), 0);
    sched_at(&s, b, 20, (double)(20), 0);
    assert_int_equal(sched_next(&s), a);
    assert_true(sched_pending(&s, a)); /* still in the heap while its handler runs */
    assert_int_equal(s.n, 2);
    sched_done(&s);
    assert_false(sched_pending(&s, a));
    assert_int_equal(s.n, 1);
    assert_int_equal(sched_top(&s)->time, 20);

    /* 2. re-armed later while firing: kept, with its new time */
    assert_int_equal(sched_next(&s), b);
    sched_at(&s, b, 30, (double)(30), 20);
    sched_done(&s);
    assert_true(sched_pending(&s, b));
    assert_int_equal(s.ev[b].time, 30);
    assert_int_equal(s.n, 1);

    /* 3. re-armed at the same time: kept, and fires again after equal-time events armed before */
    sched_at(&s, a, 30, (double)(30), 20);
    assert_int_equal(sched_next(&s), b);
    sched_at(&s, b, 30, (double)(30), 30);
    sched_done(&s);
    assert_int_equal(s.n, 2);
    assert_int_equal(sched_next(&s), a);
    sched_done(&s);
    assert_int_equal(sched_next(&s), b);
    sched_done(&s);
    assert_true(sched_empty(&s));

    /* 4. the handler arms another event that sorts before the firing one (it moves the firing
     * event out of slot 0): done must still remove the firing event, and only it */
    sched_at(&s, a, 40, (double)(40), 30);
    sched_at(&s, b, 50, (double)(50), 30);
    assert_int_equal(sched_next(&s), a);
    sched_set(&s, c, 40, (double)(40), 0, 0); /* key (40,0,0) < a's (40,30,...) */
    assert_int_not_equal(s.heap[0].id, a);
    sched_done(&s);
    assert_false(sched_pending(&s, a));
    assert_true(sched_pending(&s, c));
    assert_true(sched_pending(&s, b));
    assert_int_equal(s.n, 2);
    check_heap(&s);

    /* 5. the handler cancels the firing event: done must not remove anything else */
    assert_int_equal(sched_next(&s), c);
    sched_cancel(&s, c);
    sched_done(&s);
    assert_int_equal(s.n, 1);
    assert_true(sched_pending(&s, b));

    /* 6. cancelled then re-armed in the same handler: kept */
    assert_int_equal(sched_next(&s), b);
    sched_cancel(&s, b);
    sched_at(&s, b, 60, (double)(60), 50);
    sched_done(&s);
    assert_true(sched_pending(&s, b));
    assert_int_equal(s.ev[b].time, 60);

    /* 7. re-armed then cancelled in the same handler: gone */
    assert_int_equal(sched_next(&s), b);
    sched_at(&s, b, 70, (double)(70), 60);
    sched_cancel(&s, b);
    sched_done(&s);
    assert_true(sched_empty(&s));
    check_heap(&s);
    sched_free(&s);
}

/* A clone is deep and independent: same pop sequence, and changing one leaves the other. */
static void test_clone(void **state)
{
    (void)state;
    struct sched s, c;
    sched_init(&s);
    for (int i = 0; i < 1000; i++) {
        tc_time t = (tc_time)(rnd() % 100);
        sched_at(&s, sched_event(&s, i % 7, i), t, (double)t, 0);
    }
    for (int i = 0; i < 300; i++)
        sched_pop(&s);
    assert_int_equal(sched_clone(&c, &s), 0);
    assert_ptr_not_equal(c.ev, s.ev);
    int extra = sched_event(&s, 0, 0); /* only in s */
    sched_at(&s, extra, -5, (double)(-5), 0);
    assert_int_equal(c.nev, 1000);
    assert_int_equal(sched_pop(&s), extra);
    int x, y;
    do {
        x = sched_pop(&s);
        y = sched_pop(&c);
        assert_int_equal(x, y);
        if (x >= 0) {
            assert_int_equal(s.ev[x].kind, c.ev[y].kind);
            assert_int_equal(s.ev[x].owner, c.ev[y].owner);
        }
    } while (x >= 0);
    /* new events in the clone after growth */
    for (int i = 0; i < 5000; i++)
        assert_int_equal(sched_event(&c, 0, 0), 1000 + i);
    assert_int_equal(s.nev, 1001);
    sched_free(&s);
    sched_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_stable_1e5),
        cmocka_unit_test(test_order_full_key_1e5),
        cmocka_unit_test(test_against_naive),
        cmocka_unit_test(test_set_moves),
        cmocka_unit_test(test_cancel),
        cmocka_unit_test(test_next_done),
        cmocka_unit_test(test_clone),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
