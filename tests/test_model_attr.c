/* test_model_attr.c: the attributed packet process and the halving, against hand-worked
 * examples.
 *
 * Congestion avoidance, window from 3 to 5: in band [3,4) the flow sends at the multiples of
 * 1/[w] = 1/3 (3 1/3, 3 2/3) one packet each, and at 4 two (a multiple and an integer); in
 * [4,5) at 4 1/4, 4 1/2, 4 3/4 one each and at 5 two. So 4 packets per unit in [3,4), 5 in
 * [4,5): [w] + 1 per RTT, as ns-2's +1/cwnd per ACK sends. The paper's per-slot check
 * [w(n+1)[w(n)]] != [w(n)[w(n)]] is the same count. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <string.h>

#include "model/model.h"
#include "model/model_impl.h"

static void test_ca_slots(void **st)
{
    (void)st;
    /* slot by slot: (w(n), w(n+1)) -> packets */
    static const struct {
        double w0, w1;
        int64_t sends;
    } c[] = {
        {3.00, 3.30, 0}, {3.30, 3.34, 1}, {3.34, 3.60, 0}, {3.60, 3.70, 1}, {3.70, 3.99, 0},
        {3.99, 4.01, 2}, {4.01, 4.24, 0}, {4.24, 4.26, 1}, {4.26, 4.74, 1}, {4.74, 5.00, 3},
        {1.00, 1.50, 0}, {1.50, 2.00, 2}, {2.00, 2.49, 0}, {2.49, 2.51, 1}, {2.99, 3.00, 2},
    };
    for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
        int64_t s = model_attr_sends(MF_CA, c[k].w0, c[k].w1);
        if (s != c[k].sends)
            fail_msg("CA %g -> %g: %lld packets, want %lld", c[k].w0, c[k].w1, (long long)s,
                     (long long)c[k].sends);
    }
}

static void test_ca_cumulative(void **st)
{
    (void)st;
    /* [w] + 1 packets per unit of window: 2 (band 1), 3 (band 2), 4, 5 ... */
    assert_int_equal(model_attr_count(MF_CA, 1.0), 0);
    assert_int_equal(model_attr_count(MF_CA, 2.0), 2);
    assert_int_equal(model_attr_count(MF_CA, 3.0), 5);
    assert_int_equal(model_attr_count(MF_CA, 4.0), 9);
    assert_int_equal(model_attr_count(MF_CA, 5.0), 14);
    assert_int_equal(model_attr_count(MF_CA, 4.5), 11);     /* 9 + 4 1/4 + 4 1/2 */
    assert_int_equal(model_attr_sends(MF_CA, 3.0, 5.0), 9); /* 4 + 5 */
    /* stepping in small slots adds up to the same count as one jump (the fast path relies on
     * it): 100 -> 101 in 1000 steps */
    int64_t sum = 0;
    for (int k = 0; k < 1000; k++)
        sum += model_attr_sends(MF_CA, 100 + k / 1000.0, 100 + (k + 1) / 1000.0);
    assert_int_equal(sum, model_attr_sends(MF_CA, 100, 101));
    assert_int_equal(sum, 101);
}

static void test_ss_and_frozen(void **st)
{
    (void)st;
    /* slow start: each ACK adds one packet to the window and sends two */
    assert_int_equal(model_attr_sends(MF_SS, 1.0, 2.0), 2);
    assert_int_equal(model_attr_sends(MF_SS, 3.5, 4.1), 2);
    assert_int_equal(model_attr_sends(MF_SS, 2.0, 8.0), 12); /* a window doubles: 2w packets */
    assert_int_equal(model_attr_sends(MF_RECOVERY, 3.0, 9.0), 0);
    assert_int_equal(model_attr_sends(MF_STALL, 3.0, 9.0), 0);
}

static void test_halving(void **st)
{
    (void)st;
    static struct model m;
    struct model_setup su;
    struct model_params p;
    assert_int_equal(model_setup_alloc(&su, 1, 0), 0);
    model_params_preset(&p, 1);
    su.tau_ns = 4416000;
    su.tau = 0.004416;
    su.B = 10;
    su.end = 1000;
    su.D[0] = 0.5;
    assert_int_equal(model_init(&m, &su, &p), 0);
    model_setup_free(&su);
    double w[1];
    static const double in[] = {37.9, 38.0, 38.99, 3.0, 2.5, 1.2};
    static const double want[] = {18, 19, 19, 1, 1, 1};
    static const int ssth[] = {18, 19, 19, 2, 2, 2};
    for (int k = 0; k < 6; k++) {
        w[0] = in[k];
        model_halve(&m, 0, w);
        if (w[0] != want[k] || m.f[0].ssthresh != ssth[k])
            fail_msg("halve %g -> %g (ssthresh %d), want %g (%d)", in[k], w[0], m.f[0].ssthresh,
                     want[k], ssth[k]);
    }
    m.su.precision_reduce = 1; /* precisionReduce_ true: exact halving */
    w[0] = 37.9;
    model_halve(&m, 0, w);
    assert_true(w[0] == 37.9 / 2);
    model_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ca_slots),
        cmocka_unit_test(test_ca_cumulative),
        cmocka_unit_test(test_ss_and_frozen),
        cmocka_unit_test(test_halving),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
