/* test_faults.c: fault injection. Every allocation the simulation library makes on the paths
 * of a run (sim_init, the run itself: packet pool, link rings, sink windows; sim_clone;
 * state_serialize) is made to fail in turn, the Nth for N = 1, 2, ... up to the number a whole
 * workload makes. Each failure must end in a clean, reported error (a -1 from the call, or the
 * run ending with stopped == -1), never a crash, never a silent success, and nothing leaked
 * (the suite runs under AddressSanitizer's leak checker in ./run-tests).
 *
 * The failing allocator is this test's own: the executable is linked with
 * -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc (CMakeLists.txt), so the library's calls
 * reach __wrap_* below and the failure counter lives here, in the test, not as mutable state
 * in the library. (Allocations inside shared libraries -- libconfig, jansson -- are not
 * wrapped; the scenario is loaded before the counter is armed.) */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "engine/sim.h"
#include "core/state.h"

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);

static struct {
    int armed;
    long calls, fail_at; /* fail the fail_at-th call (1-based) while armed; 0: never */
} fi;

static int fail_now(void)
{
    if (!fi.armed) return 0;
    return ++fi.calls == fi.fail_at;
}
void *__wrap_malloc(size_t n)
{
    return fail_now() ? NULL : __real_malloc(n);
}
void *__wrap_calloc(size_t n, size_t m)
{
    return fail_now() ? NULL : __real_calloc(n, m);
}
void *__wrap_realloc(void *p, size_t n)
{
    return fail_now() ? NULL : __real_realloc(p, n);
}

static struct scenario sc;

/* One flow through a slow, long-buffered bottleneck with an unlimited window: the packet pool
 * (1024 to start), the bottleneck's ring (64) and the sink's reordering window (256) all have to
 * grow, and the losses leave gaps at the sink. */
static const char *const CFG =
    "name = \"faults\";\n"
    "duration = 40.0;\n"
    "links = (\n"
    "  { from = \"s\"; to = \"r\"; rate = \"100Mb\"; delay = \"1ms\"; },\n"
    "  { from = \"r\"; to = \"d\"; rate = \"2Mb\"; delay = \"100ms\"; limit = 1500; }\n"
    ");\n"
    "tcp = { packetSize_ = 512; window_ = 100000; };\n"
    "flows = ( { name = \"f1\"; from = \"s\"; to = \"d\"; start = 0.0; },\n"
    "          { name = \"f2\"; from = \"s\"; to = \"d\"; start = 0.5; } );\n";

static int setup(void **state)
{
    (void)state;
    char path[] = "/tmp/tcpchaos-faults-XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return -1;
    FILE *fp = fdopen(fd, "w");
    fputs(CFG, fp);
    fclose(fp);
    char err[1024];
    int rc = scenario_load(&sc, path, NULL, 0, err, sizeof err);
    remove(path);
    if (rc) fprintf(stderr, "%s\n", err);
    return rc;
}

static int teardown(void **state)
{
    (void)state;
    scenario_free(&sc);
    return 0;
}

/* The workload: 0 when it completed, 1 when it reported an allocation failure. */
static int workload(void)
{
    struct sim a, b;
    if (sim_init(&a, &sc) != 0) return 1;
    int failed = 0;
    sim_run(&a, 20 * TC_S);
    if (a.stopped == -1) failed = 1;
    if (!failed && sim_clone(&b, &a) != 0) failed = 1;
    if (!failed) {
        sim_run(&b, 40 * TC_S);
        sim_run(&a, 40 * TC_S);
        if (a.stopped != 1 || b.stopped != 1) failed = 1;
        struct state_buf sa, sb;
        state_buf_init(&sa);
        state_buf_init(&sb);
        if (!failed && (state_serialize(&a, &sa) != 0 || state_serialize(&b, &sb) != 0)) failed = 1;
        if (!failed) assert_true(state_equal(&sa, &sb)); /* the clone ran identically */
        state_buf_free(&sa);
        state_buf_free(&sb);
        sim_free(&b);
    }
    sim_free(&a);
    return failed;
}

static void test_every_allocation_fails_cleanly(void **state)
{
    (void)state;
    fi.armed = 1;
    fi.calls = 0;
    fi.fail_at = 0;
    int rc = workload();
    long total = fi.calls;
    fi.armed = 0;
    assert_int_equal(rc, 0);
    /* the wrapper is in place (or this test would prove nothing) and the buffers did grow:
     * init + run + clone + two serialisations make far more than a handful */
    assert_true(total > 40);
    for (long n = 1; n <= total; n++) {
        fi.armed = 1;
        fi.calls = 0;
        fi.fail_at = n;
        rc = workload();
        fi.armed = 0;
        if (rc != 1)
            fail_msg("allocation %ld of %ld failed but the workload reported success", n, total);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_allocation_fails_cleanly),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
