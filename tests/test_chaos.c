/* test_chaos.c: the chaos experiments' foundations: clone identity (byte-identical
 * continuation), a zero perturbation changes nothing, a perturbation of a lossless single flow
 * stays constant in slow start and never grows, exact orbit detection on a constructed
 * periodic scenario (known period, no false recurrence under forced hash collisions), and the
 * worker pool's results do not depend on the number of workers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "chaos/chaos.h"
#include "chaos/chaos_orbit.h"
#include "chaos/exp_orbit.h"
#include "chaos/workers.h"
#include "core/state.h"
#include "engine/trace.h"
#include "tcp/tcp.h"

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

/* Run s to its end writing losses.csv and an every-change cwnd.csv into memory. */
static char *continuation(struct sim *s, size_t *len)
{
    char *buf = NULL;
    FILE *fp = open_memstream(&buf, len);
    assert_non_null(fp);
    struct tracer tr = {.sc = s->sc, .losses = fp, .cwnd = fp};
    trace_headers(&tr); /* every window on each loss row */
    assert_int_equal(trace_attach(&tr, s), 0);
    sim_run(s, s->sc->duration);
    trace_release(&tr);
    fclose(fp);
    return buf;
}

static void clone_identity(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/paper-3tcp.cfg", "300");
    struct sim a, b;
    assert_int_equal(sim_init(&a, sc), 0);
    sim_run(&a, 120 * TC_S + 12345);
    assert_int_equal(sim_clone(&b, &a), 0);
    struct state_buf sa, sb;
    state_buf_init(&sa);
    state_buf_init(&sb);
    assert_int_equal(state_serialize(&a, &sa), 0);
    assert_int_equal(state_serialize(&b, &sb), 0);
    assert_true(state_equal(&sa, &sb));
    size_t la, lb;
    char *ca = continuation(&a, &la), *cb = continuation(&b, &lb);
    assert_true(la > 1000);
    assert_int_equal(la, lb);
    assert_memory_equal(ca, cb, la);
    assert_int_equal(a.events, b.events);
    free(ca);
    free(cb);
    state_buf_free(&sa);
    state_buf_free(&sb);
    sim_free(&a);
    sim_free(&b);
}

static void zero_perturbation(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/paper-3tcp.cfg", "300");
    struct sim a, b;
    assert_int_equal(sim_init(&a, sc), 0);
    sim_run(&a, 120 * TC_S);
    assert_int_equal(sim_clone(&b, &a), 0);
    double zero[TEST_FLOWS] = {0};
    chaos_perturb(&b, zero);
    for (int f = 0; f < b.nflows; f++) /* also through tcp_set_cwnd itself */
        sim_set_cwnd(&b, f, sim_cwnd(&b, f) + 0.0);
    size_t la, lb;
    char *ca = continuation(&a, &la), *cb = continuation(&b, &lb);
    assert_int_equal(la, lb);
    assert_memory_equal(ca, cb, la);
    free(ca);
    free(cb);
    sim_free(&a);
    sim_free(&b);
}

/* single-noloss: window-limited, never loses. A perturbation of cwnd_ is carried unchanged
 * through slow start (cwnd_ += 1 per ACK in both twins) and afterwards can only shrink
 * (congestion avoidance adds 1/cwnd_, less to the larger window), never grow. */
static void lossless_constant(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/single-noloss.cfg", "60");
    struct sim a, b;
    struct chaos_rec ra, rb;
    assert_int_equal(sim_init(&a, sc), 0);
    sim_run(&a, TC_S / 2);
    assert_int_equal(sim_clone(&b, &a), 0);
    chaos_rec_init(&ra, 1);
    chaos_rec_init(&rb, 1);
    chaos_rec_attach(&ra, &a);
    chaos_rec_attach(&rb, &b);
    const double delta = 0.01;
    double dw[1] = {delta};
    assert_true(tcp_of(&a, 0)->cwnd < tcp_of(&a, 0)->ssthresh); /* still in slow start */
    chaos_perturb(&b, dw);
    double prev = delta;
    int slow_start_samples = 0;
    for (tc_time t = TC_S / 2; t <= 60 * TC_S; t += TC_MS * 10) {
        sim_run(&a, t);
        sim_run(&b, t);
        double d = tcp_of(&b, 0)->cwnd - tcp_of(&a, 0)->cwnd;
        if (tcp_of(&a, 0)->cwnd + 1 < tcp_of(&a, 0)->ssthresh &&
            tcp_of(&b, 0)->cwnd + 1 < tcp_of(&b, 0)->ssthresh) {
            assert_true(fabs(d - delta) < 1e-9); /* up to rounding of w + 1 */
            slow_start_samples++;
        }
        assert_true(d > 0);
        assert_true(d <= prev + 1e-12);
        prev = d;
    }
    assert_true(slow_start_samples > 0);
    assert_int_equal(ra.n, 0);
    assert_int_equal(rb.n, 0);
    assert_true(prev > delta / 10); /* it shrinks like 1/cwnd_, slowly */
    chaos_rec_free(&ra);
    chaos_rec_free(&rb);
    sim_free(&a);
    sim_free(&b);
}

static uint64_t gcd(uint64_t a, uint64_t b)
{
    while (b) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* single-loss with the integer clock: after the slow-start transient the sawtooth repeats
 * every loss, with cycle D; the whole state also holds the phase of the 10 ms RTT tick clock,
 * so the state's period is tick/gcd(D, tick) sawtooth cycles (3125 here). */
static void orbit_known_period(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/single-loss.cfg", "1e6");
    struct orbit_opts o = {.max_events = 20000, .hash_bits = 64, .int_clock = 1};
    struct orbit_result r;
    assert_int_equal(orbit_find(sc, &o, &r), 0);
    assert_true(r.found);
    assert_true(r.confirmed);
    const struct chaos_rec *L = &r.rec;
    /* the loss stream: one loss per cycle, constant cycle, identical windows */
    size_t i0 = r.transient;
    tc_time D = L->t[i0 + 1] - L->t[i0];
    for (size_t i = i0; i + 1 < L->n; i++) {
        assert_int_equal(L->t[i + 1] - L->t[i], D);
        assert_true(L->w[i + 1] == L->w[i]);
    }
    uint64_t tick = (uint64_t)tc_from_s(sc->flows[0].tcp.tcpTick_);
    uint64_t expect = tick / gcd((uint64_t)D % tick, tick);
    assert_int_equal(r.period, expect);
    assert_int_equal(r.points, expect);
    assert_int_equal(r.t_period, (tc_time)expect * D);
    assert_int_equal(r.collisions, 0);
    /* 10-bit hashes: thousands of collisions, every one rejected by the full comparison */
    struct orbit_opts o2 = o;
    o2.hash_bits = 10;
    o2.keep_states = 1;
    struct orbit_result r2;
    assert_int_equal(orbit_find(sc, &o2, &r2), 0);
    assert_true(r2.found);
    assert_true(r2.collisions > 100);
    assert_int_equal(r2.period, r.period);
    assert_int_equal(r2.transient, r.transient);
    assert_int_equal(r2.t_first, r.t_first);
    orbit_result_free(&r);
    orbit_result_free(&r2);
}

/* No recurrence within a bound where there is none: the chaotic 3-flow case over 300 events. */
static void orbit_none(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/paper-3tcp.cfg", "1e6");
    struct orbit_opts o = {.max_events = 300, .hash_bits = 8, .int_clock = 1, .keep_states = 1};
    struct orbit_result r;
    assert_int_equal(orbit_find(sc, &o, &r), 0);
    assert_false(r.found);
    assert_true(r.collisions > 0);
    orbit_result_free(&r);
}

static void rotation(void **st)
{
    (void)st;
    const int32_t s[] = {2, 1, 0, 1, 0, 0, 2};
    assert_int_equal(orbit_least_rotation(s, 7), 4);   /* 0 0 2 2 1 0 1 */
    const int32_t big[] = {300, 257, 1, 256, 1, 257};  /* letters above 8 bits */
    assert_int_equal(orbit_least_rotation(big, 6), 2); /* 1 256 1 257 300 257 */
    /* against the quadratic definition, words with repeats (several equal rotations: the
     * smallest index) over 2 and 300 letters */
    uint64_t seed = 7;
    for (int trial = 0; trial < 2000; trial++) {
        int32_t w[24];
        size_t n = 1 + (size_t)(trial % 24), p = 1 + (size_t)(trial / 24 % n);
        for (size_t i = 0; i < n; i++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            w[i] = i < p ? (int32_t)((seed >> 33) % (trial % 2 ? 300 : 2)) : w[i - p];
        }
        size_t best = 0;
        for (size_t c = 1; c < n; c++)
            for (size_t k = 0; k < n; k++) {
                int32_t a = w[(c + k) % n], b = w[(best + k) % n];
                if (a != b) {
                    if (a < b) best = c;
                    break;
                }
            }
        assert_int_equal(orbit_least_rotation(w, n), best);
    }
}

/* words.csv's periodic words: one digit per loss up to 9 flows (the bytes of old), flows joined
 * by '-' above (docs/experiments.md). */
static void orbit_words(void **st)
{
    (void)st;
    int32_t flows[] = {0, 2, 1, 11, 299};
    struct orbit_ic ic = {.found = 1, .transient = 1, .period = 3};
    struct orbit_exp_result r = {.nics = 1, .ic = &ic};
    ic.rec.flow = flows;
    char orb[64], words[64], line[2][64];
    snprintf(orb, sizeof orb, "/tmp/tcpchaos-test-orbits.%ld.csv", (long)getpid());
    snprintf(words, sizeof words, "/tmp/tcpchaos-test-words.%ld.csv", (long)getpid());
    for (int pass = 0; pass < 2; pass++) {
        ic.rec.nflows = pass ? 300 : 3;
        ic.period = pass ? 4 : 2;
        assert_int_equal(orbit_exp_write_tables(orb, words, &r), 0);
        FILE *fp = fopen(words, "r");
        assert_non_null(fp);
        assert_non_null(fgets(line[pass], sizeof line[pass], fp)); /* header */
        assert_non_null(fgets(line[pass], sizeof line[pass], fp));
        fclose(fp);
    }
    remove(orb), remove(words);
    assert_string_equal(line[0], "0,2,32\n");
    assert_string_equal(line[1], "0,4,3-2-12-300\n");
}

/* A pool task: a short simulation whose result depends on the task index only. */
static int sim_task(void *ctx, size_t i, struct wp_out *out)
{
    const struct sim *base = ctx;
    struct sim s;
    if (sim_clone(&s, base) != 0) return -1;
    double dw[TEST_FLOWS] = {0};
    dw[i % (size_t)s.nflows] = 0.01 * (double)(i + 1);
    chaos_perturb(&s, dw);
    sim_run(&s, s.now + 20 * TC_S);
    double w[TEST_FLOWS];
    for (int f = 0; f < s.nflows; f++)
        w[f] = tcp_of(&s, f)->cwnd;
    int rc = wp_out_put(out, w, sizeof w[0] * (size_t)s.nflows);
    sim_free(&s);
    return rc;
}

static void pool_workers(void **st)
{
    (void)st;
    struct scenario *sc = load("scenarios/paper-3tcp.cfg", "400");
    struct sim base;
    assert_int_equal(sim_init(&base, sc), 0);
    sim_run(&base, 100 * TC_S);
    struct wp p1, p2;
    struct wp_opts o1 = {.workers = 1, .label = "t"}, o2 = {.workers = 2, .label = "t"};
    assert_int_equal(wp_run(&p1, 13, sim_task, &base, &o1), WP_DONE);
    assert_int_equal(wp_run(&p2, 13, sim_task, &base, &o2), WP_DONE);
    assert_int_equal(p1.workers, 1);
    assert_int_equal(p2.workers, 2);
    for (size_t i = 0; i < 13; i++) {
        assert_true(p1.res[i].done && p2.res[i].done);
        assert_int_equal(p1.res[i].n, p2.res[i].n);
        assert_memory_equal(p1.res[i].data, p2.res[i].data, p1.res[i].n);
        /* and the same as running it here */
        struct wp_out here = {0};
        assert_int_equal(sim_task(&base, i, &here), 0);
        assert_int_equal(here.n, p1.res[i].n);
        assert_memory_equal(here.data, p1.res[i].data, here.n);
        free(here.data);
    }
    wp_free(&p1);
    wp_free(&p2);
    sim_free(&base);
}

static int failing_task(void *ctx, size_t i, struct wp_out *out)
{
    (void)ctx;
    if (i == 3) abort(); /* a crashing worker */
    return wp_out_put(out, &i, sizeof i);
}

static void pool_worker_dies(void **st)
{
    (void)st;
    struct wp p;
    struct wp_opts o = {.workers = 2, .label = "t"};
    assert_int_equal(wp_run(&p, 8, failing_task, NULL, &o), WP_FAILED);
    assert_non_null(strstr(p.err, "task 3"));
    wp_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(clone_identity),    cmocka_unit_test(zero_perturbation),
        cmocka_unit_test(lossless_constant), cmocka_unit_test(orbit_known_period),
        cmocka_unit_test(orbit_none),        cmocka_unit_test(rotation),
        cmocka_unit_test(orbit_words),       cmocka_unit_test(pool_workers),
        cmocka_unit_test(pool_worker_dies),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
