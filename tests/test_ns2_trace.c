/* test_ns2_trace.c: the ns-2 trace reader on small hand-written traces. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ns2/trace.h"

static int parse(struct ns2_trace *t, const char *text, char *err, int len)
{
    FILE *fp = fmemopen((void *)text, strlen(text), "r");
    assert_non_null(fp);
    int rc = ns2_trace_read(t, fp, "x.tr", err, len);
    fclose(fp);
    return rc ? rc : ns2_trace_finish(t, err, len);
}

/* a plain ns-2 trace: no tcpchaos lines; windows come from the cwnd_ traces in file order */
static const char plain[] =
    "0.00000  0  0  2  0  cwnd_ 1.000 \n"
    "0.00000  0  1  3  0  cwnd_ 1.000 \n"
    "+ 0.5 0 1 tcp 552 ------- 1 0.0 2.0 7 10\n"
    "+ 0.5 0 1 tcp 552 ------- 2 0.1 3.0 3 11\n"
    "1.00000  0  0  2  0  cwnd_ 9.250 \n"
    "d 1.000003 0 1 tcp 552 ------- 1 0.0 2.0 40 99\n"
    "1.00000  0  1  3  0  cwnd_ 4.500 \n" /* after the drop line: not yet in force */
    "r 1.2 0 1 tcp 552 ------- 2 0.1 3.0 3 11\n"
    "d 1.5 0 1 tcp 552 ------- 2 0.1 3.0 41 100\n";

static void test_plain_trace(void **st)
{
    (void)st;
    struct ns2_trace t;
    char err[256] = "";
    ns2_trace_init(&t);
    assert_int_equal(parse(&t, plain, err, sizeof err), 0);
    assert_int_equal(t.nflows, 2);
    assert_int_equal(t.ndrops, 2);
    assert_int_equal(t.drops[0].flow, 1);
    assert_int_equal(t.drops[0].seqno, 40);
    assert_true(t.drops[0].time == 1.000003);
    assert_true(ns2_drop_w(&t, 0, 0) == 9.25);
    assert_true(ns2_drop_w(&t, 0, 1) == 1.0); /* 4.5 came after the drop in the file */
    assert_true(ns2_drop_w(&t, 1, 1) == 4.5);
    assert_int_equal(t.drops[1].from, 0);
    assert_int_equal(t.drops[1].to, 1);
    ns2_trace_free(&t);
}

/* an exported script's trace: exact drop times and %g windows from tcpchaos-w lines */
static const char exported[] =
    "tcpchaos-meta scenario demo duration 10 flows 2\n"
    "tcpchaos-node 0 src\ntcpchaos-node 1 dst\n"
    "tcpchaos-flow 1 a 512 0 0 0 1\ntcpchaos-flow 2 b 512 0 1 0.01 1\n"
    "d 3.85433 0 1 tcp 552 ------- 2 0.1 1.1 210 726\n"
    "tcpchaos-w 3.8543295999999989 106 64.125\n"
    "tcpchaos-f 1 ack_ 10 ndatapack_ 12 nrexmitpack_ 1 nrexmit_ 0 ndatabytes_ 5120\n"
    "tcpchaos-f 2 ack_ 20 ndatapack_ 22 nrexmitpack_ 2 nrexmit_ 1 ndatabytes_ 10240\n"
    "tcpchaos-end 10\n";

static void test_exported_trace(void **st)
{
    (void)st;
    struct ns2_trace t;
    char err[256] = "";
    ns2_trace_init(&t);
    assert_int_equal(parse(&t, exported, err, sizeof err), 0);
    assert_string_equal(t.scenario, "demo");
    assert_string_equal(t.node[1], "dst");
    assert_string_equal(t.flow[1], "b");
    assert_true(t.duration == 10.0);
    assert_true(t.start[1] == 0.01);
    assert_int_equal(t.ndrops, 1);
    assert_true(t.drops[0].time == 3.8543295999999989);
    assert_true(ns2_drop_w(&t, 0, 1) == 64.125);
    assert_int_equal(t.fin[1].nrexmit, 1);
    assert_int_equal(t.fin[0].ack, 10);
    ns2_trace_free(&t);
}

static void expect_error(const char *text, const char *want)
{
    struct ns2_trace t;
    char err[256] = "";
    ns2_trace_init(&t);
    assert_int_equal(parse(&t, text, err, sizeof err), -1);
    if (!strstr(err, want)) fail_msg("error '%s' lacks '%s'", err, want);
    ns2_trace_free(&t);
}

static void test_errors(void **st)
{
    (void)st;
    expect_error(
        "+ 0.5 0 1 tcp 552 ------- 1 0.0 2.0 7 10\nd 1 0 1 tcp 552 ------- 1 0.0 2.0 x 4\n",
        "x.tr:2: seqno");
    expect_error("d 1 0 1 tcp 552 ------- 1 0.0 2.0 4\n", "x.tr:1: queue event: 11 fields");
    expect_error("hello world\n", "x.tr:1: line");
    expect_error("d -1 0 1 tcp 552 ------- 1 0.0 2.0 4 4\n", "x.tr:1: time");
    expect_error("d 1 0 1 tcp 552 ------- 0 0.0 2.0 4 4\n", "x.tr:1: fid");
    expect_error("tcpchaos-w 1 2 3\n", "x.tr:1: tcpchaos-w: not right after a drop");
    expect_error("d 1 0 1 tcp 552 ------- 1 0.0 2.0 4 4\ntcpchaos-w 2 5\n", "does not match");
    /* a drop with nothing to take windows from */
    expect_error("d 1 0 1 tcp 552 ------- 1 0.0 2.0 4 4\n", "no windows");
    /* a cwnd_ trace of an agent that never sends */
    expect_error("0.0 5 5 2 0 cwnd_ 1.000\n", "no flow sends from 5.5");
}

/* windows from a separate cwnd_ file: matched by time, its 10 us print rounding allowed for */
static void test_separate_cwnd_file(void **st)
{
    (void)st;
    static const char tr[] = "+ 0.5 0 1 tcp 552 ------- 1 0.0 1.0 7 10\n"
                             "d 0.828096 0 1 tcp 552 ------- 1 0.0 1.0 22 36\n"
                             "d 0.9 0 1 tcp 552 ------- 1 0.0 1.0 23 37\n";
    static const char cw[] = "0.00000  0  0  1  0  cwnd_ 1.000 \n"
                             "0.82368  0  0  1  0  cwnd_ 11.000\n"
                             "0.82810  0  0  1  0  cwnd_ 12.000\n" /* the drop's instant */
                             "0.90001  0  0  1  0  cwnd_ 13.000\n";
    struct ns2_trace t;
    char err[256] = "";
    ns2_trace_init(&t);
    FILE *a = fmemopen((void *)tr, strlen(tr), "r"), *b = fmemopen((void *)cw, strlen(cw), "r");
    assert_int_equal(ns2_trace_read(&t, a, "t.tr", err, sizeof err), 0);
    assert_int_equal(ns2_trace_read(&t, b, "c.tr", err, sizeof err), 0);
    fclose(a);
    fclose(b);
    assert_int_equal(ns2_trace_finish(&t, err, sizeof err), 0);
    assert_true(ns2_drop_w(&t, 0, 0) == 12.0);
    assert_true(ns2_drop_w(&t, 1, 0) == 12.0); /* 0.90001 is after 0.9 + 5 us */
    ns2_trace_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plain_trace),
        cmocka_unit_test(test_exported_trace),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_separate_cwnd_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
