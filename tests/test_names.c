/* test_names.c: names at their limits and in figures. tc_utf8_prefix cuts at a character
 * boundary (scenario names, net/scenario.c); ana_gp_str quotes any name into a gnuplot
 * string that neither breaks nor runs anything (every figure writer). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "analysis/ana.h"
#include "core/utf8.h"
#include "net/scenario.h"

static void test_prefix_at_boundaries(void **st)
{
    (void)st;
    assert_int_equal(tc_utf8_prefix("abc", 5), 3);
    assert_int_equal(tc_utf8_prefix("abcdef", 4), 4);
    /* "aé" = 61 c3 a9: a cut at 2 would split é */
    assert_int_equal(tc_utf8_prefix("a\xc3\xa9z", 2), 1);
    assert_int_equal(tc_utf8_prefix("a\xc3\xa9z", 3), 3);
    /* 3-byte € = e2 82 ac, 4-byte U+1F600 = f0 9f 98 80 */
    for (size_t max = 1; max <= 3; max++)
        assert_int_equal(tc_utf8_prefix("x\xe2\x82\xacy", max), 1);
    assert_int_equal(tc_utf8_prefix("x\xe2\x82\xacy", 4), 4);
    for (size_t max = 1; max <= 4; max++)
        assert_int_equal(tc_utf8_prefix("x\xf0\x9f\x98\x80", max), 1);
    /* not UTF-8 (continuation bytes only): a plain byte cut */
    assert_int_equal(tc_utf8_prefix("\x80\x80\x80\x80\x80\x80", 5), 5);
    char b[4];
    tc_utf8_copy(b, sizeof b, "a\xe2\x82\xac");
    assert_string_equal(b, "a");
    tc_utf8_copy(b, sizeof b, "ab\xc3\xa9");
    assert_string_equal(b, "ab");
}

/* a scenario name of 2-byte characters longer than the limit: cut before the split one */
static void test_scenario_name_cut(void **st)
{
    (void)st;
    char path[] = "/tmp/lib-names-XXXXXX.cfg", text[1024], name[200] = "";
    for (int i = 0; i < 40; i++)
        strcat(name, "\xc3\xa9"); /* 80 bytes */
    snprintf(text, sizeof text,
             "name = \"%s\";\nduration = 10.0;\nlinks = ( { from = \"a\"; to = \"b\"; rate = "
             "\"1Mb\"; delay = \"10ms\"; } );\nflows = ( { from = \"a\"; to = \"b\"; } );\n",
             name);
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    static struct scenario sc;
    char err[512];
    int rc = scenario_load(&sc, path, NULL, 0, err, sizeof err);
    unlink(path);
    assert_int_equal(rc, 0);
    size_t keep = (sizeof sc.name - 1) / 2 * 2; /* whole characters that fit */
    assert_int_equal(strlen(sc.name), keep);
    assert_memory_equal(sc.name, name, keep);
}

static void test_gp_str(void **st)
{
    (void)st;
    char b[ANA_GP_STR_LEN(64)];
    assert_string_equal(ana_gp_str(b, sizeof b, "tcp1"), "\"tcp1\"");
    assert_string_equal(ana_gp_str(b, sizeof b, "it's"), "\"it's\"");
    assert_string_equal(ana_gp_str(b, sizeof b, "back\\slash"), "\"back\\\\slash\"");
    assert_string_equal(ana_gp_str(b, sizeof b, "a\"b`c`"), "\"a\\\"b\\`c\\`\"");
    assert_string_equal(ana_gp_str(b, sizeof b, "l1\nl2\t"), "\"l1\\012l2\\011\"");
    char s6[6], s7[7];
    assert_string_equal(ana_gp_str(s6, sizeof s6, "ab\\cd"), "\"ab\""); /* no half escape */
    assert_string_equal(ana_gp_str(s7, sizeof s7, "ab\\cd"), "\"ab\\\\\"");
    assert_string_equal(ana_gp_str(s7, sizeof s7, "abcdefg"), "\"abcd\"");
    char w[ANA_GP_STR_LEN(8)];
    assert_string_equal(ana_gp_str(w, sizeof w, "````````"), "\"\\`\\`\\`\\`\\`\\`\\`\\`\"");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_prefix_at_boundaries),
        cmocka_unit_test(test_scenario_name_cut),
        cmocka_unit_test(test_gp_str),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
