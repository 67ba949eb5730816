/* chaos_cli_out.c: a chaos command's output directory: its name, and writing it atomically
 * (chaos_cli.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/chaos_cli.h"
#include "cli/cli.h"

const char *cc_outdir(struct cc_common *o, const struct scenario *sc, char *buf, size_t len)
{
    if (o->out) return o->out;
    if (mkdir("runs", 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "tcpchaos %s: cannot create runs/: %s\n", o->cmd, strerror(errno));
        return NULL;
    }
    snprintf(buf, len, "runs/%s-%s", sc->name, o->cmd);
    return buf;
}

int cc_out_begin(const struct cc_common *o, const char *dir, struct outdir *od)
{
    return outdir_begin(od, dir) == 0 ? 0 : outdir_report(od, o->cmd);
}

int cc_out_end(const struct cc_common *o, struct outdir *od, int bad, const char *dir,
               const char *notice)
{
    if (bad || outdir_commit(od) != 0) {
        int rc = bad ? EXIT_FAIL : outdir_report(od, o->cmd);
        if (bad) fprintf(stderr, "tcpchaos %s: writing %s failed\n", o->cmd, dir);
        outdir_abort(od);
        return rc;
    }
    if (notice[0] && o->render) fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, notice);
    return 0;
}
