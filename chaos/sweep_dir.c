/* sweep_dir.c: a sweep directory from start to finish (sweep.h):
 *
 *   DIR/.tcpchaos      manifest (core/outdir.h): DIR is provably ours, so it may be resumed
 *   DIR/sweep.json     the plan and the shard (sweep_state.c)
 *   DIR/runs/ID/       one run directory per address, committed atomically (sweep_run.c)
 *   DIR/results.csv, DIR/results.json   the table (sweep_table.c)
 *   DIR/figures/       gnuplot scripts, data and renders (sweep_plot.c)
 *
 * An existing DIR is used only when it is empty or a sweep directory tcpchaos provably wrote;
 * anything else is refused and left alone. */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "chaos/sweep.h"
#include "core/outdir.h"

static const char *const entries[] = {"sweep.json", "results.csv", "results.json", "runs",
                                      "figures"};
#define NENTRIES ((int)(sizeof entries / sizeof *entries))

/* Make DIR usable: SW_OK, or SW_REFUSED / SW_FAIL with err. */
static int dir_open(const char *dir, char *err, size_t len)
{
    struct stat st;
    if (lstat(dir, &st) != 0) {
        if (errno != ENOENT || mkdir(dir, 0777) != 0) {
            snprintf(err, len, "cannot create %s: %s", dir, strerror(errno));
            return SW_FAIL;
        }
        return SW_OK;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(err, len, "%s exists and is not a directory; not using it", dir);
        return SW_REFUSED;
    }
    char why[1200], path[4300];
    snprintf(path, sizeof path, "%s/.tcpchaos", dir);
    if (access(path, F_OK) != 0) { /* no manifest: only an empty directory will do */
        DIR *d = opendir(dir);
        int n = 0;
        for (struct dirent *e; d && (e = readdir(d));)
            n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
        if (d) closedir(d);
        int rc = d && !n ? SW_OK : SW_REFUSED;
        if (rc)
            snprintf(err, len,
                     "%s exists, is not empty and is not a tcpchaos sweep directory; not using it "
                     "(choose a new name)",
                     dir);
        return rc;
    }
    if (outdir_ours(dir, why, sizeof why) != 0) {
        snprintf(err, len, "%s; not resuming in it (choose a new name, or remove it by hand)", why);
        return SW_REFUSED;
    }
    snprintf(path, sizeof path, "%s/sweep.json", dir);
    if (access(path, F_OK) != 0) {
        snprintf(err, len, "%s is a tcpchaos output but not a sweep directory; not using it", dir);
        return SW_REFUSED;
    }
    return SW_OK;
}

static int mark(const char *dir, char *err, size_t len)
{
    if (outdir_manifest(dir, entries, NENTRIES) == 0) return 0;
    snprintf(err, len, "cannot write %s/.tcpchaos", dir);
    return -1;
}

static int finish(const struct sw_plan *p, const char *dir, const char *const *dirs, int n,
                  const struct sw_shard *sh, int figures, struct sw_report *rep, char *err,
                  size_t len)
{
    if (sw_state_write(p, sh, dir, err, len) || mark(dir, err, len) ||
        sw_table_write(p, dir, dirs, n, sh, &rep->tot, err, len) || mark(dir, err, len))
        return SW_FAIL;
    int r = sw_plot(p, dir, figures, rep->notice, sizeof rep->notice);
    if (r < 0) {
        snprintf(err, len, "%s/figures: cannot write the figures", dir);
        return SW_FAIL;
    }
    if (mark(dir, err, len)) return SW_FAIL;
    return 0;
}

int sw_sweep(const struct sw_plan *p, const char *dir, const struct sw_opts *o,
             struct sw_report *rep, char *err, size_t len)
{
    memset(rep, 0, sizeof *rep);
    int rc = dir_open(dir, err, len);
    if (rc) return rc;
    /* the state first: an interrupted DIR is still a sweep directory of ours */
    if (sw_state_write(p, &o->exec.shard, dir, err, len) || mark(dir, err, len)) return SW_FAIL;
    int ex = sw_execute(p, dir, &o->exec, &rep->ex, err, len);
    if (ex < 0) return SW_FAIL;
    const char *dirs[1] = {dir};
    if (finish(p, dir, dirs, 1, &o->exec.shard, o->figures && !ex, rep, err, len)) return SW_FAIL;
    if (ex == 1) return SW_INTERRUPTED;
    return rep->tot.failed || rep->tot.missing ? SW_SOME_FAILED : SW_OK;
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

struct plan_line {
    double t0, last;
};

/* "sweep: planning runs 1200/40000, 4 s, ETA 129 s" on stderr, at most 5 times a second, and
 * once more, with a newline, when every run is resolved */
static void plan_line(void *vctx, size_t done, size_t total)
{
    struct plan_line *c = vctx;
    double now = wall();
    if (done < total && now - c->last < 0.2) return;
    c->last = now;
    double el = now - c->t0, eta = el * (double)(total - done) / (double)done;
    fprintf(stderr, "\rsweep: planning runs %zu/%zu, %.0f s, ETA %.0f s   %s", done, total, el, eta,
            done == total ? "\n" : "");
    fflush(stderr);
}

int sw_sweep_spec(const char *spec, const char *dir, const struct sw_opts *o, struct sw_report *rep,
                  char *err, size_t len)
{
    memset(rep, 0, sizeof *rep);
    struct sw_spec *s = calloc(1, sizeof *s);
    struct sw_plan *p = calloc(1, sizeof *p);
    int rc = SW_FAIL;
    if (!s || !p) {
        snprintf(err, len, "out of memory");
    } else if (sw_spec_load(s, spec, err, len) ||
               sw_plan_build_cb(p, s, o->exec.progress ? plan_line : NULL,
                                &(struct plan_line){wall(), wall()}, err, len)) {
        rc = SW_REFUSED;
    } else {
        rc = sw_sweep(p, dir, o, rep, err, len);
    }
    if (p) sw_plan_free(p);
    if (s) sw_spec_free(s);
    free(p);
    free(s);
    return rc;
}

int sw_merge(const char *out, const char *const *dirs, int n, int figures, struct sw_report *rep,
             char *err, size_t len)
{
    memset(rep, 0, sizeof *rep);
    struct sw_spec s0, s;
    struct sw_plan p0, p;
    struct sw_shard sh0, sh;
    int rc = SW_REFUSED;
    if (n < 1) {
        snprintf(err, len, "no sweep directories to merge");
        return SW_REFUSED;
    }
    int r = sw_state_read(dirs[0], &s0, &p0, &sh0, err, len);
    if (r) {
        if (r > 0) snprintf(err, len, "%s: not a sweep directory (no sweep.json)", dirs[0]);
        return SW_REFUSED;
    }
    int *seen = calloc((size_t)sh0.n, sizeof *seen);
    if (!seen) {
        snprintf(err, len, "out of memory");
        rc = SW_FAIL;
        goto out;
    }
    for (int d = 0; d < n; d++) {
        if (d) {
            r = sw_state_read(dirs[d], &s, &p, &sh, err, len);
            if (r) {
                if (r > 0) snprintf(err, len, "%s: not a sweep directory (no sweep.json)", dirs[d]);
                goto out;
            }
            int same = !strcmp(p.id, p0.id);
            sw_plan_free(&p);
            sw_spec_free(&s);
            if (!same) {
                snprintf(err, len,
                         "%s and %s are shards of different sweeps (plans %s and %s); not merging",
                         dirs[0], dirs[d], p0.id, p.id);
                goto out;
            }
            if (sh.n != sh0.n) {
                snprintf(err, len, "%s is shard %d/%d but %s is shard %d/%d; not merging", dirs[d],
                         sh.i, sh.n, dirs[0], sh0.i, sh0.n);
                goto out;
            }
        } else {
            sh = sh0;
        }
        if (seen[sh.i]++) {
            snprintf(err, len, "%s: shard %d/%d given twice; not merging", dirs[d], sh.i, sh.n);
            goto out;
        }
    }
    for (int i = 0; i < sh0.n; i++)
        if (!seen[i]) {
            snprintf(err, len, "shard %d/%d is missing (%d of %d given); not merging", i, sh0.n, n,
                     sh0.n);
            goto out;
        }
    for (int d = 0; d < n; d++)
        if (!strcmp(dirs[d], out)) {
            snprintf(err, len, "%s: the merged output cannot be one of the shards", out);
            goto out;
        }
    if ((rc = dir_open(out, err, len))) goto out;
    struct sw_shard all = {0, 1};
    if (finish(&p0, out, dirs, n, &all, figures, rep, err, len)) {
        rc = SW_FAIL;
        goto out;
    }
    rc = rep->tot.failed || rep->tot.missing ? SW_SOME_FAILED : SW_OK;
out:
    free(seen);
    sw_plan_free(&p0);
    sw_spec_free(&s0);
    return rc;
}
