/* test_model_fluid.c: the model's window growth between losses against the closed-form
 * solution of its ODE. One flow, a buffer too large to overflow in the test horizon:
 *   queue empty (w < K):   dw/dt = 1/D          ->  w = w0 + t/D
 *   queue filling (y = w - K in (0, B)):  (D + tau y) dy = dt
 *                          ->  D y + tau y^2/2 = t - t_K  ->  y = (sqrt(D^2 + 2 tau (t - t_K)) -
 * D)/tau with D = T0 + T1 and K = C0 (T0 + T1)/P for the paper's relation; the exact relation gives
 * the same form with D the ACK-clock loop delay and K = D/tau (w/(D/tau + b) = 1). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "model/fluid.h"
#include "model/model.h"

static const char *cfg =
    "name = \"one\"; duration = 400.0;\n"
    "links = ( { from = \"s\"; to = \"r\"; rate = \"1Mb\"; delay = \"200ms\";"
    " limit = 100000; },\n"
    "          { from = \"r\"; to = \"d\"; rate = \"10Mb\"; delay = \"50ms\"; } );\n"
    "tcp = { packetSize_ = 512; window_ = 100000; windowInit_ = 2; };\n"
    "flows = ( { name = \"f\"; from = \"s\"; to = \"d\"; start = 0.0; } );\n";

static void load(struct scenario *sc, const char *const *sets, int n)
{
    char path[] = "/tmp/test_model_fluidXXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *fp = fdopen(fd, "w");
    fputs(cfg, fp);
    fclose(fp);
    char err[512];
    scenario_free(sc);
    int rc = scenario_load(sc, path, sets, n, err, sizeof err);
    unlink(path);
    if (rc) fail_msg("%s", err);
}

static double closed_form(double t, double w0, double D, double K, double tau)
{
    double tK = (K - w0) * D; /* time the queue starts to fill */
    if (t <= tK) return w0 + t / D;
    return K + (sqrt(D * D + 2 * tau * (t - tK)) - D) / tau;
}

static void check_growth(const char *rtt)
{
    static struct scenario sc;
    static struct model m;
    char set[64];
    snprintf(set, sizeof set, "model.rtt=%s", rtt);
    const char *sets[] = {"model.preset=paper", set};
    load(&sc, sets, 2);
    struct model_params p;
    struct model_setup su;
    char err[256];
    assert_int_equal(model_params_parse(&p, &sc, err, sizeof err), 0);
    assert_int_equal(model_setup(&su, &sc, &p, err, sizeof err), 0);
    assert_int_equal(model_init(&m, &su, &p), 0);
    double D = su.D[0], K = p.rtt == MR_PAPER ? su.K : su.D[0] / su.tau;
    if (p.rtt == MR_PAPER) {
        assert_true(fabs(D - 0.5) < 1e-12); /* T0 + T1 */
        assert_true(fabs(K - 1e6 / 8 / 552 * 0.5) < 1e-9);
    }
    double maxerr = 0;
    int checked = 0;
    for (int64_t s = 1000; s < su.end; s += 997) {
        model_run(&m, s);
        double w[1];
        model_windows(&m, m.n, w);
        double t = (double)m.n * su.tau; /* the flow starts in slot 0 at windowInit_ = 2 */
        double want = closed_form(t, 2.0, D, K, su.tau);
        double e = fabs(w[0] - want);
        maxerr = e > maxerr ? e : maxerr;
        checked += want > K + 10; /* the quadratic regime is covered */
    }
    assert_int_equal(m.losses, 0);
    assert_true(checked > 10);
    /* The node after the queue starts to fill sits at the first slot past the kink, so the step
     * before it crosses the kink by up to one slot: ~ (tau/D^2)(tau/D)^2 = 1e-6 packets. */
    model_free(&m);
    model_setup_free(&su);
    if (maxerr > 1e-5) fail_msg("rtt=%s: max |w - closed form| = %g", rtt, maxerr);
}

static void test_growth_paper_rtt(void **st)
{
    (void)st;
    check_growth("paper");
}

static void test_growth_exact_rtt(void **st)
{
    (void)st;
    check_growth("exact");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_growth_paper_rtt),
        cmocka_unit_test(test_growth_exact_rtt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
