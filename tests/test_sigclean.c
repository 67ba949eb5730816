/* test_sigclean.c: core/sigclean in a forked child, signalled at known points: the tracked
 * temporary tree (nested directories, files) is removed, the message names what was kept, the
 * exit status is 128 + the signal; a held signal waits for the release; an untracked path is
 * left alone; a forked grandchild that inherits the handler does not clean up; a signal the
 * caller ignores stays ignored. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/sigclean.h"

static char base[64];

static void setup_tree(const char *d)
{
    char p[256];
    assert_int_equal(mkdir(d, 0777), 0);
    snprintf(p, sizeof p, "%s/sub", d);
    assert_int_equal(mkdir(p, 0777), 0);
    for (int i = 0; i < 300; i++) { /* more entries than one getdents64 buffer */
        snprintf(p, sizeof p, "%s/%s/file-with-a-long-name-%03d.csv", d, i % 2 ? "sub" : ".", i);
        FILE *fp = fopen(p, "w");
        assert_non_null(fp);
        fputs("x\n", fp);
        fclose(fp);
    }
}

static int exists(const char *p)
{
    struct stat st;
    return lstat(p, &st) == 0;
}

/* run BODY in a child with stderr to base/err; return its wait status */
static int child(void (*body)(void))
{
    char err[128];
    snprintf(err, sizeof err, "%s/err", base);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        if (!freopen(err, "w", stderr)) _exit(99);
        body();
        _exit(0);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    return st;
}

static void err_has(const char *want)
{
    char p[128], buf[512] = "";
    snprintf(p, sizeof p, "%s/err", base);
    FILE *fp = fopen(p, "r");
    assert_non_null(fp);
    size_t n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    buf[n] = '\0';
    if (!strstr(buf, want)) print_error("stderr: '%s', want '%s'\n", buf, want);
    assert_non_null(strstr(buf, want));
    assert_non_null(strchr(buf, '\n'));
    assert_ptr_equal(strchr(buf, '\n'), buf + n - 1); /* one line */
}

static char tmpdir[128], keep[128];

static void body_term(void)
{
    sigclean_install("run");
    sigclean_track(tmpdir);
    raise(SIGTERM);
    _exit(0); /* not reached */
}

static void removes_tree(void **st)
{
    (void)st;
    setup_tree(tmpdir);
    assert_int_equal(mkdir(keep, 0777), 0); /* untracked: left alone */
    int s = child(body_term);
    assert_true(WIFEXITED(s));
    assert_int_equal(WEXITSTATUS(s), 128 + SIGTERM);
    assert_false(exists(tmpdir));
    assert_true(exists(keep));
    err_has("tcpchaos run: interrupted by SIGTERM: nothing kept (removed ");
    rmdir(keep);
}

static void body_done(void)
{
    sigclean_install("analyze");
    sigclean_track(tmpdir);
    sigclean_untrack(tmpdir);
    sigclean_done(keep);
    raise(SIGHUP);
}

static void says_kept(void **st)
{
    (void)st;
    setup_tree(tmpdir);
    int s = child(body_done);
    assert_int_equal(WEXITSTATUS(s), 128 + SIGHUP);
    assert_true(exists(tmpdir)); /* untracked */
    err_has("interrupted by SIGHUP: kept the finished ");
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    assert_int_equal(system(cmd), 0);
}

static void body_hold(void)
{
    sigclean_install("run");
    sigclean_track(tmpdir);
    sigclean_hold();
    raise(SIGINT); /* waits */
    sigclean_untrack(tmpdir);
    sigclean_done(keep);
    sigclean_release(); /* now: the output is finished, kept */
    _exit(0);
}

static void held_signal_waits(void **st)
{
    (void)st;
    setup_tree(tmpdir);
    int s = child(body_hold);
    assert_int_equal(WEXITSTATUS(s), 128 + SIGINT);
    assert_true(exists(tmpdir));
    err_has("interrupted by SIGINT: kept the finished ");
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    assert_int_equal(system(cmd), 0);
}

static void body_grandchild(void)
{
    sigclean_install("basin");
    sigclean_track(tmpdir);
    pid_t pid = fork();
    if (pid == 0) {
        raise(SIGTERM); /* a worker: dies by the default action, cleans nothing */
        _exit(0);
    }
    int st;
    waitpid(pid, &st, 0);
    _exit(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM ? 7 : 8);
}

static void worker_does_not_clean(void **st)
{
    (void)st;
    setup_tree(tmpdir);
    int s = child(body_grandchild);
    assert_int_equal(WEXITSTATUS(s), 7);
    assert_true(exists(tmpdir));
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    assert_int_equal(system(cmd), 0);
}

static void body_ignored(void)
{
    signal(SIGHUP, SIG_IGN); /* nohup */
    sigclean_install("run");
    sigclean_track(tmpdir);
    raise(SIGHUP);
    _exit(5);
}

static void ignored_stays_ignored(void **st)
{
    (void)st;
    setup_tree(tmpdir);
    int s = child(body_ignored);
    assert_int_equal(WEXITSTATUS(s), 5);
    assert_true(exists(tmpdir));
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    snprintf(base, sizeof base, "/tmp/tcpchaos-sigclean.XXXXXX");
    if (!mkdtemp(base)) return 1;
    snprintf(tmpdir, sizeof tmpdir, "%s/out.tmp.1", base);
    snprintf(keep, sizeof keep, "%s/out", base);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(removes_tree),          cmocka_unit_test(says_kept),
        cmocka_unit_test(held_signal_waits),     cmocka_unit_test(worker_does_not_clean),
        cmocka_unit_test(ignored_stays_ignored),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", base);
    if (system(cmd) != 0) rc = 1;
    return rc;
}
