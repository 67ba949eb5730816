/* test_scen_input.c: the input limits of net/scen_input.c. The largest legitimate scenario (3,000
 * flows, each with its own access links and a full tcp group, written out in full) passes; each
 * limit holds at its value and refuses one beyond, naming the line and the limit. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "net/scen_input.h"

struct text {
    char *p;
    size_t n, cap;
};

static void put(struct text *t, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int k = vsnprintf(t->p + t->n, t->cap - t->n, fmt, ap);
        va_end(ap);
        if ((size_t)k < t->cap - t->n) {
            t->n += (size_t)k;
            return;
        }
        t->cap = 2 * t->cap + (size_t)k + 1;
        t->p = realloc(t->p, t->cap);
        assert_non_null(t->p);
    }
}

static int check(const struct text *t, char *err)
{
    return sci_check("x.cfg", t->p, t->n, err, 512);
}

static void big_scenario_passes(void **st)
{
    (void)st;
    enum { F = 3000 };
    struct text t = {malloc(1), 0, 1};
    put(&t, "# 3,000 flows, every setting written out\nname = \"big\";\nduration = 100.0;\n");
    put(&t, "seed = 1;\nnodes = (");
    for (int i = 0; i < F; i++)
        put(&t, "%s\"s%04d\", \"d%04d\"", i ? ", " : "", i, i);
    put(&t, ", \"r0\", \"r1\");\nlinks = (\n  { from = \"r0\"; to = \"r1\"; rate = \"100Mb\"; "
            "delay = \"20ms\"; limit = 1000; }");
    for (int i = 0; i < F; i++)
        put(&t,
            ",\n  { from = \"s%04d\"; to = \"r0\"; rate = \"10Mb\"; delay = \"%d.%03dms\"; },\n"
            "  { from = \"r1\"; to = \"d%04d\"; rate = \"10Mb\"; delay = \"5ms\"; }",
            i, 1 + i % 50, i, i);
    put(&t, "\n);\ntcp = { packetSize_ = 1000; window_ = 10000; };\nflows = (\n");
    for (int i = 0; i < F; i++)
        put(&t,
            "%s  { name = \"flow%04d\"; from = \"s%04d\"; to = \"d%04d\"; start = %d.%03d; "
            "stop = 100.0;\n    tcp = { packetSize_ = 1000; window_ = 10000; windowInit_ = 2; "
            "tcpTick_ = 0.01; minrto_ = 0.2; maxrto_ = 60.0; numdupacks_ = 3; maxburst_ = 0; "
            "maxcwnd_ = 0; precisionReduce_ = true; overhead_ = 0.0; }; }",
            i ? ",\n" : "", i, i, i, i % 10, i % 1000);
    put(&t, "\n);\n");
    char err[512] = "";
    assert_true(t.n > 1000000); /* megabytes, not a toy */
    int rc = check(&t, err);
    if (rc) print_error("%s\n", err);
    assert_int_equal(rc, 0);
    free(t.p);
}

/* one construct repeated N times: at the limit passes, one more is refused with WANT */
static void at_and_beyond(const char *head, const char *unit, const char *sep, const char *tail,
                          long limit, const char *want)
{
    for (long n = limit; n <= limit + 1; n++) {
        struct text t = {malloc(1), 0, 1};
        put(&t, "%s", head);
        for (long i = 0; i < n; i++)
            put(&t, "%s%s", i ? sep : "", unit);
        put(&t, "%s", tail);
        char err[512] = "";
        int rc = check(&t, err);
        if (n == limit) {
            if (rc) print_error("at the limit %ld: %s\n", limit, err);
            assert_int_equal(rc, 0);
        } else {
            assert_int_equal(rc, -1);
            if (!strstr(err, want)) print_error("got: %s\n", err);
            assert_non_null(strstr(err, want));
            assert_non_null(strstr(err, "x.cfg:"));
        }
        free(t.p);
    }
}

static void limits(void **st)
{
    (void)st;
    at_and_beyond("s = \"", "a", "", "\";\n", SCI_MAX_TOKEN, "x.cfg:1: string longer than 4096");
    /* adjacent strings are one string to libconfig: joined, over lines */
    at_and_beyond("s = ", "\"ab\"", "\n", ";\n", SCI_MAX_TOKEN / 2, "string longer than 4096");
    at_and_beyond("s = ", "7", "", ";\n", SCI_MAX_TOKEN, "x.cfg:1: word longer than 4096");
    at_and_beyond("", "a = 1;", "\n", "\n", SCI_MAX_MEMBERS, "x.cfg:1025: more than 1024 settings");
    at_and_beyond("g = { ", "a = 1;", " ", " };\n", SCI_MAX_MEMBERS, "more than 1024 settings");
    at_and_beyond("l = (", "1", ",", ");\n", SCI_MAX_ELEMS, "more than 20000 entries");
    at_and_beyond("l = [", "1", ",", "];\n", SCI_MAX_ELEMS, "more than 20000 entries");
    at_and_beyond("l = ", "(", "", "", SCI_MAX_DEPTH, "nested deeper than 32");
    /* a line of many short tokens (linear for libconfig) is bounded by the line limit */
    at_and_beyond("", "w ", "", "", SCI_MAX_LINE / 2, "x.cfg:1: line longer than");
    at_and_beyond("# ", "x", "", "\n", SCI_MAX_LINE - 2, "x.cfg:1: line longer than");
}

static void refused(void **st)
{
    (void)st;
    char err[512];
    static const struct {
        const char *text, *want;
    } cases[] = {
        {"@include \"/etc/passwd\"\n", "x.cfg:1: @ directives"},
        {"a = 1;\n\n/* open\n\n comment", NULL}, /* libconfig's error, not ours */
        {"s = \"a\\\"b\";\nt = 1;\n", NULL},     /* an escaped quote ends nothing */
        {"a = 1; // c\nb = \"#\"; # c\n/* x\n */ c = 2;\n", NULL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        int rc = sci_check("x.cfg", cases[i].text, strlen(cases[i].text), err, sizeof err);
        assert_int_equal(rc, cases[i].want ? -1 : 0);
        if (cases[i].want) assert_non_null(strstr(err, cases[i].want));
    }
    const char nul[] = "a = 1;\nb\0 = 2;\n";
    assert_int_equal(sci_check("x.cfg", nul, sizeof nul - 1, err, sizeof err), -1);
    assert_non_null(strstr(err, "x.cfg:2: NUL byte"));
}

static void file_size(void **st)
{
    (void)st;
    char path[] = "/tmp/tcpchaos-sci.XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *fp = fdopen(fd, "w");
    /* comment lines: nothing but the size is beyond a limit */
    char line[64];
    memset(line, 'x', sizeof line);
    line[0] = '#', line[63] = '\n';
    for (long n = 0; n <= SCI_MAX_BYTES; n += 64)
        assert_int_equal(fwrite(line, 1, sizeof line, fp), sizeof line);
    fclose(fp);
    char *buf, err[512];
    size_t len;
    assert_int_equal(sci_read(path, &buf, &len, err, sizeof err), -1);
    assert_null(buf);
    assert_non_null(strstr(err, "larger than 16777216 bytes"));
    assert_int_equal(truncate(path, SCI_MAX_BYTES), 0);
    int rc = sci_read(path, &buf, &len, err, sizeof err);
    if (rc) print_error("%s\n", err);
    assert_int_equal(rc, 0);
    assert_int_equal(len, SCI_MAX_BYTES);
    free(buf);
    unlink(path);
    assert_int_equal(sci_read("/nonexistent/x.cfg", &buf, &len, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/x.cfg: cannot read"));
    assert_int_equal(sci_read("/tmp", &buf, &len, err, sizeof err), -1);
    assert_non_null(strstr(err, "/tmp: cannot read"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(big_scenario_passes),
        cmocka_unit_test(limits),
        cmocka_unit_test(refused),
        cmocka_unit_test(file_size),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
