/* chaos_cli_run.c: a chaos command's scenario, how its experiment runs (engine, workers,
 * progress bar, Ctrl-C, the tests' cancel point) and its status (chaos_cli.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/chaos_cli.h"
#include "cli/cli.h"

int cc_load(struct cc_common *o, const char *file, struct scenario *sc)
{
    char err[1024];
    if (scenario_load(sc, file, o->sets, o->nsets, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, err);
        return EXIT_BADINPUT;
    }
    return 0;
}

/* TCPCHAOS_CANCEL_AFTER=N (tests): cancel once N results have arrived, as Ctrl-C would but at
 * a known point, so a test can check that what finished is kept. */
static void count_done(void *ctx, size_t done, size_t total)
{
    (void)total;
    ((struct cc_common *)ctx)->arrived = done;
}
static int cancel_now(void *ctx)
{
    const struct cc_common *o = ctx;
    return o->arrived >= o->cancel_after;
}

void cc_ctl(struct cc_common *o, struct exp_ctl *ctl)
{
    memset(ctl, 0, sizeof *ctl);
    const char *n = getenv("TCPCHAOS_CANCEL_AFTER");
    if (n && *n) {
        o->cancel_after = (size_t)strtoul(n, NULL, 10);
        ctl->progress = count_done;
        ctl->cancel = cancel_now;
        ctl->ctx = o;
    }
    ctl->model = o->model;
    ctl->workers = o->workers;
    ctl->bar = isatty(2) && !o->quiet;
    ctl->signals = 1;
}

int cc_status(const struct cc_common *o, int rc, const char *err)
{
    if (rc == EXP_OK) return 0;
    fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, err);
    return rc == EXP_BADINPUT ? EXIT_BADINPUT : EXIT_FAIL;
}
