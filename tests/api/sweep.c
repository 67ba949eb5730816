/* sweep.c: tc_sweep through the shared library (include/tcpchaos.h, docs/api.md): a sweep
 * gives the CLI's table byte for byte; cancelled from its callback it keeps what finished and
 * a second call finishes it with the table of an uninterrupted sweep; progress counts every
 * distinct run; the caller's SIGINT handler stays in place throughout; a bad spec and a
 * directory that is not a sweep's are TC_EINPUT with the file named. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tcpchaos.h"

static int fails;
#define CHECK(c)                                                                                   \
    do {                                                                                           \
        if (!(c)) {                                                                                \
            fprintf(stderr, "FAIL %s:%d: %s\n", __FILE__, __LINE__, #c);                           \
            fails++;                                                                               \
        }                                                                                          \
    } while (0)

static void on_int(int sig)
{
    (void)sig;
}

/* 1 while SIGINT is still this program's handler */
static int ours(void)
{
    struct sigaction sa;
    sigaction(SIGINT, NULL, &sa);
    return sa.sa_handler == on_int;
}

struct watch {
    size_t calls, done, total, cancel_after;
    int handler_kept;
};
static void progress(void *ctx, size_t done, size_t total)
{
    struct watch *w = ctx;
    w->calls++;
    w->done = done;
    w->total = total;
    w->handler_kept &= ours();
}
static int cancel(void *ctx)
{
    const struct watch *w = ctx;
    return w->cancel_after && w->calls >= w->cancel_after;
}

static int same_file(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    int same = fa && fb, ca, cb;
    while (same && ((ca = fgetc(fa)) != EOF) | ((cb = fgetc(fb)) != EOF))
        same = ca == cb;
    if (fa) fclose(fa);
    if (fb) fclose(fb);
    return same;
}

static int same_table(const char *a, const char *b)
{
    char pa[512], pb[512];
    int ok = 1;
    for (int k = 0; k < 2; k++) {
        const char *f = k ? "results.json" : "results.csv";
        snprintf(pa, sizeof pa, "%s/%s", a, f);
        snprintf(pb, sizeof pb, "%s/%s", b, f);
        ok &= same_file(pa, pb);
    }
    return ok;
}

int main(void)
{
    const char *src = getenv("TCPCHAOS_SRC"), *bin = getenv("TCPCHAOS");
    char tmp[] = "/tmp/tcpchaos-api-sweep-XXXXXX", spec[256], d[4][300], cmd[2048];
    if (!src || !mkdtemp(tmp)) return 2;
    snprintf(spec, sizeof spec, "%s/s.cfg", tmp);
    FILE *fp = fopen(spec, "w");
    if (!fp) return 2;
    /* 2 limits x 2 members = 4 packet runs of 300 s */
    fprintf(fp,
            "scenario = \"%s/scenarios/paper-3tcp.cfg\";\nduration = 300.0;\nskip = 20.0;\n"
            "engines = \"packet\";\naxes = ( { key = \"links.r0-r1.limit\"; values = [ 30, 60 ]; "
            "} );\nensemble = { size = 2; flows = [ \"tcp2\" ]; start = [ 0.01, 0.2 ]; };\n",
            src);
    fclose(fp);
    for (int k = 0; k < 4; k++)
        snprintf(d[k], sizeof d[k], "%s/d%d", tmp, k);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_int;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);

    /* the whole sweep */
    tc_error e;
    tc_sweep_report r;
    struct watch w = {.handler_kept = 1};
    tc_run_ctl ctl = {.workers = 2, .progress = progress, .cancel = cancel, .ctx = &w};
    CHECK(tc_sweep(spec, d[0], &ctl, &r, &e) == TC_OK);
    CHECK(r.runs == 4 && r.ran == 4 && r.done_before == 0 && r.ran_failed == 0 && !r.not_run);
    CHECK(r.points == 2 && r.ok == 4 && r.failed == 0 && r.missing == 0);
    CHECK(w.calls == 4 && w.done == 4 && w.total == 4);
    CHECK(w.handler_kept && ours());

    /* the CLI's table of the same spec */
    if (bin) {
        snprintf(cmd, sizeof cmd, "%s sweep %s -o %s -j 1 -q --no-render", bin, spec, d[1]);
        CHECK(system(cmd) == 0);
        CHECK(same_table(d[0], d[1]));
    }

    /* cancelled after the first run, then finished by a second call */
    w = (struct watch){.handler_kept = 1, .cancel_after = 1};
    ctl.workers = 1;
    CHECK(tc_sweep(spec, d[2], &ctl, &r, &e) == TC_ECANCELLED);
    CHECK(e.code == TC_ECANCELLED && strstr(e.message, "call again"));
    CHECK(r.runs == 4 && r.ran >= 1 && r.ran < 4 && r.not_run == 4 - r.ran);
    CHECK(r.missing > 0 && r.ok == r.ran);
    size_t first = r.ran;
    w = (struct watch){.handler_kept = 1};
    CHECK(tc_sweep(spec, d[2], &ctl, &r, &e) == TC_OK);
    CHECK(r.done_before == first && r.ran == 4 - first && r.ok == 4);
    CHECK(w.done == 4 && w.total == 4 && w.handler_kept);
    CHECK(same_table(d[0], d[2]));

    /* bad input */
    snprintf(cmd, sizeof cmd, "%s/bad.cfg", tmp);
    fp = fopen(cmd, "w");
    if (!fp) return 2;
    fprintf(fp, "scenario = \"%s/scenarios/paper-3tcp.cfg\";\naxes = 3;\n", src);
    fclose(fp);
    CHECK(tc_sweep(cmd, d[3], NULL, NULL, &e) == TC_EINPUT);
    CHECK(strstr(e.message, "bad.cfg:") != NULL);
    CHECK(access(d[3], F_OK) != 0); /* refused before anything was made */
    snprintf(cmd, sizeof cmd, "%s/notours", tmp);
    CHECK(mkdir(cmd, 0777) == 0);
    snprintf(d[3], sizeof d[3], "%s/notours/x", tmp);
    fp = fopen(d[3], "w");
    if (fp) fclose(fp);
    CHECK(tc_sweep(spec, cmd, NULL, &r, &e) == TC_EINPUT && strstr(e.message, "not using it"));
    CHECK(access(d[3], F_OK) == 0);
    CHECK(tc_sweep(NULL, cmd, NULL, NULL, &e) == TC_EINPUT);

    snprintf(cmd, sizeof cmd, "rm -rf %s", tmp);
    if (system(cmd) != 0) fails++;
    if (fails) fprintf(stderr, "%d checks failed\n", fails);
    return fails ? 1 : 0;
}
