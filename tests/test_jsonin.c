/* test_jsonin.c: analysis/jsonin.c reads at most its bound plus one byte: a file of exactly
 * the bound parses, one byte more is refused naming the file and the bound (a regular file by
 * its size, before any parsing; a pipe by counting), a missing file is reported as missing.
 * (sweep.json's 256 MiB bound goes through the same jsonin_load_max.) */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "analysis/jsonin.h"

static char path[64];

static void write_file(const char *text)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(text, 1, strlen(text), fp), strlen(text));
    assert_int_equal(fclose(fp), 0);
}

static int setup(void **state)
{
    (void)state;
    snprintf(path, sizeof path, "/tmp/tcpchaos-jsonin.%ld.json", (long)getpid());
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    unlink(path);
    return 0;
}

static void at_the_bound(void **state)
{
    (void)state;
    const char *text = "{\"a\": [1, 2, 3]}"; /* 16 bytes */
    write_file(text);
    char err[256] = "";
    int missing = -1;
    json_t *j = jsonin_load_max(path, strlen(text), &missing, err, sizeof err);
    assert_non_null(j);
    assert_int_equal(missing, 0);
    assert_int_equal(json_array_size(json_object_get(j, "a")), 3);
    json_decref(j);
}

static void one_byte_beyond(void **state)
{
    (void)state;
    write_file("{\"a\": [1, 2, 3]} "); /* 17 bytes, valid JSON */
    char err[256] = "", want[128];
    int missing = -1;
    json_t *j = jsonin_load_max(path, 16, &missing, err, sizeof err);
    assert_null(j);
    assert_int_equal(missing, 0);
    snprintf(want, sizeof want, "%s: larger than 16 bytes", path);
    assert_non_null(strstr(err, want));
}

/* by its size: not JSON at all, yet the message is the bound's, not a parse error */
static void beyond_by_size(void **state)
{
    (void)state;
    write_file("xxxxxxxxxxxxxxxxx"); /* 17 bytes */
    char err[256] = "", want[128];
    int missing = -1;
    assert_null(jsonin_load_max(path, 16, &missing, err, sizeof err));
    snprintf(want, sizeof want, "%s: larger than 16 bytes", path);
    assert_non_null(strstr(err, want));
}

/* a pipe has no size: the counting reader refuses the 17th byte */
static void beyond_through_a_pipe(void **state)
{
    (void)state;
    assert_int_equal(mkfifo(path, 0600), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        FILE *fp = fopen(path, "wb");
        int ok = fp && fputs("{\"a\": [1, 2, 3]} ", fp) >= 0 && fclose(fp) == 0;
        _exit(ok ? 0 : 1);
    }
    char err[256] = "", want[128];
    int missing = -1, st = 0;
    json_t *j = jsonin_load_max(path, 16, &missing, err, sizeof err);
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_null(j);
    snprintf(want, sizeof want, "%s: larger than 16 bytes", path);
    assert_non_null(strstr(err, want));
}

static void default_bound(void **state)
{
    (void)state;
    write_file("{\"a\": 1}");
    char err[256] = "";
    int missing = -1;
    json_t *j = jsonin_load(path, &missing, err, sizeof err);
    assert_non_null(j);
    json_decref(j);
    unlink(path);
    assert_null(jsonin_load(path, &missing, err, sizeof err));
    assert_int_equal(missing, 1);
    assert_non_null(strstr(err, path));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(at_the_bound, setup, teardown),
        cmocka_unit_test_setup_teardown(one_byte_beyond, setup, teardown),
        cmocka_unit_test_setup_teardown(beyond_by_size, setup, teardown),
        cmocka_unit_test_setup_teardown(beyond_through_a_pipe, setup, teardown),
        cmocka_unit_test_setup_teardown(default_bound, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
