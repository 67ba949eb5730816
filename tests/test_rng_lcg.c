/* test_rng_lcg.c: core/rng_lcg against the values ns-2.1b5 itself checked. ns-2.1b5's rng.cc
 * (RNGTest) aborted unless, from seed 1, draw 10,000 is 1043618065 and draw 551,246 is 1003,
 * Park and Miller's published checks; its comment also lists 16807, 282475249, 1622650073 as the
 * first draws. ns-2.1b5 cannot be built today, so these are the only known answers; the
 * boot_time_ values below follow from them and ns-2.1b5's scale 4.656612875e-10. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "core/rng_lcg.h"

static void test_known_states(void **st)
{
    (void)st;
    uint32_t s = RNG_LCG_DEFAULT_SEED;
    assert_int_equal(rng_lcg_next(&s), 16807);
    assert_int_equal(rng_lcg_next(&s), 282475249);
    assert_int_equal(rng_lcg_next(&s), 1622650073);
    s = 1;
    uint32_t r = 0;
    for (int i = 0; i < 10000; i++)
        r = rng_lcg_next(&s);
    assert_int_equal(r, 1043618065);
    for (int i = 10000; i < 551246; i++)
        r = rng_lcg_next(&s);
    assert_int_equal(r, 1003);
}

static void test_u01_scale(void **st)
{
    (void)st;
    uint32_t s = 1;
    /* 16807 * 4.656612875e-10, not 16807 / (2^31 - 1) = 7.826369263...e-06 */
    assert_true(rng_lcg_u01(&s) == 16807 * 4.656612875e-10);
    assert_true(rng_lcg_u01(&s) == 282475249 * 4.656612875e-10);
}

static void test_boot_times(void **st)
{
    (void)st;
    double tick[3] = {0.1, 0.1, 0.1}, bt[3];
    /* one agent: draw 1 at creation, draw 2 (282475249) at $ns run */
    assert_int_equal(rng_lcg_boot_times_seeded(1, 1, tick, bt), 0);
    assert_true(bt[0] == 0.1 * (282475249 * 4.656612875e-10));
    assert_true(bt[0] > 0.0131537788 && bt[0] < 0.0131537789);
    /* three agents: draws 4, 5, 6 */
    assert_int_equal(rng_lcg_boot_times_seeded(1, 3, tick, bt), 0);
    assert_true(bt[0] == 0.1 * (984943658 * 4.656612875e-10));
    assert_true(bt[1] == 0.1 * (1144108930 * 4.656612875e-10));
    assert_true(bt[2] == 0.1 * (470211272 * 4.656612875e-10));
    assert_int_equal(rng_lcg_boot_times_seeded(0, 1, tick, bt), -1);
    assert_int_equal(rng_lcg_boot_times_seeded(2147483647u, 1, tick, bt), -1);
    assert_int_equal(rng_lcg_boot_times_seeded(1, -1, tick, bt), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_states),
        cmocka_unit_test(test_u01_scale),
        cmocka_unit_test(test_boot_times),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
