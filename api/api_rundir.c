/* api_rundir.c: run directories through the public API (include/tcpchaos.h): write one as
 * `tcpchaos run` / `tcpchaos model` does, compare two as `tcpchaos compare` does. */
#include <stdio.h>
#include <stdlib.h>

#include "analysis/cmp_report.h"
#include "api/api_impl.h"
#include "chaos/run_write.h"

int tc_run_dir(const tc_scenario *sc, int engine, const char *dir, tc_error *err)
{
    if (!sc || !dir || (engine != TC_PACKET && engine != TC_MODEL))
        return api_fail(err, TC_EINPUT, "tc_run_dir: a scenario, TC_PACKET or TC_MODEL, a dir");
    struct model *m = NULL;
    char why[4400];
    if (engine == TC_MODEL) {
        if (!(m = malloc(sizeof *m))) return api_fail(err, TC_ENOMEM, "out of memory");
        if (rw_model_build(m, &sc->sc, sc->sc.file, why, sizeof why) != 0) {
            free(m);
            return api_fail(err, TC_EINPUT, "%s", why);
        }
    }
    struct rw_opts o = {.wall = 1}; /* as the CLI: summary.json records the wall time */
    struct rw_result res;
    int rc = rw_dir(&sc->sc, m, dir, &o, &res, why, sizeof why);
    if (rc == RW_OK) rw_result_free(&res);
    if (m) model_free(m);
    free(m);
    if (rc == RW_OK) return api_ok(err), TC_OK;
    return api_fail(err, rc == RW_REFUSED ? TC_EINPUT : TC_EFAIL, "%s", why);
}

char *tc_compare(const char *dir_a, const char *dir_b, int json, tc_error *err)
{
    if (!dir_a || !dir_b) return api_fail(err, TC_EINPUT, "tc_compare: two directories"), NULL;
    char *text = NULL, why[4400];
    size_t n = 0;
    FILE *fp = open_memstream(&text, &n);
    if (!fp) return api_fail(err, TC_ENOMEM, "out of memory"), NULL;
    int rc = cmp_dirs(dir_a, dir_b, json, fp, why, sizeof why);
    if (fclose(fp) != 0 && rc == 0) {
        rc = -2;
        snprintf(why, sizeof why, "out of memory");
    }
    if (rc == 0) return api_ok(err), text;
    free(text);
    return api_fail(err, rc == -1 ? TC_EINPUT : TC_EFAIL, "%s", why), NULL;
}
