/* api_sweep.c: a parameter sweep through the public API (include/tcpchaos.h): `tcpchaos sweep
 * SPEC -o DIR` by the same code (chaos/sweep_dir.c), with the caller's progress and cancel
 * callbacks in place of the CLI's progress line and signal handling. */
#include <stdio.h>
#include <string.h>

#include "api/api_impl.h"
#include "chaos/sweep.h"

int tc_sweep(const char *spec, const char *dir, const tc_run_ctl *ctl, tc_sweep_report *rep,
             tc_error *err)
{
    if (rep) memset(rep, 0, sizeof *rep);
    if (!spec || !dir) return api_fail(err, TC_EINPUT, "tc_sweep: a spec file and a directory");
    struct sw_opts o = {.exec = {.shard = {0, 1}}}; /* no progress line, signals left alone */
    if (ctl) {
        o.figures = ctl->render;
        o.exec.workers = ctl->workers;
        o.exec.on_progress = ctl->progress;
        o.exec.cancel = ctl->cancel;
        o.exec.cb_ctx = ctl->ctx;
    }
    struct sw_report r;
    char why[2048] = "";
    int rc = sw_sweep_spec(spec, dir, &o, &r, why, sizeof why);
    if (rep) {
        *rep = (tc_sweep_report){.runs = r.ex.runs,
                                 .done_before = r.ex.done_before,
                                 .ran = r.ex.ran,
                                 .ran_failed = r.ex.failed,
                                 .not_run = r.ex.missing,
                                 .points = r.tot.points,
                                 .ok = r.tot.ok,
                                 .failed = r.tot.failed,
                                 .missing = r.tot.missing};
        snprintf(rep->notice, sizeof rep->notice, "%s", r.notice);
    }
    switch (rc) {
    case SW_OK:
    case SW_SOME_FAILED:
        return api_ok(err), TC_OK;
    case SW_INTERRUPTED:
        return api_fail(err, TC_ECANCELLED,
                        "sweep: cancelled; finished runs are kept in %s/runs: call again to finish",
                        dir);
    case SW_REFUSED:
        return api_fail(err, TC_EINPUT, "%s", why);
    default:
        return api_fail(err, TC_EFAIL, "%s", why);
    }
}
