/* sweep_exec.c: run what a sweep directory lacks, over the worker pool (sweep.h). A run is done
 * when DIR/runs/ID/run.json says "ok"; a missing run, or one recorded as failed, is run (again).
 * Runs sharing an address are run once. Workers end cleanly on SIGINT/SIGTERM (sigstop.h):
 * the run in progress leaves nothing behind, every committed run stays; the parent stops on them
 * only when asked to (o->signals: the CLI), else on the cancel callback (the C API). A worker that
 * crashes (killed by a signal, aborted) fails its run only: the parent records it as failed with
 * the signal, a new worker goes on with the rest, and a rerun runs it again. */
#include <errno.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "chaos/sigstop.h"
#include "chaos/sweep.h"
#include "chaos/workers.h"
#include "core/outdir.h"

/* 1 when DIR/runs/ID holds a finished, successful run. */
static int run_done(const char *dir, const char *id)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/runs/%s/run.json", dir, id);
    json_t *o = json_load_file(path, 0, NULL);
    const char *st = json_string_value(json_object_get(o, "status"));
    int ok = st && !strcmp(st, "ok");
    json_decref(o);
    return ok;
}

struct exec_ctx {
    const struct sw_plan *p;
    const char *dir;
    size_t *todo; /* indices into p->runs */
    /* the parent's progress line */
    const struct wp *pool;
    const struct sw_exec_opts *o;
    size_t failed, before;
    double t0, last;
    int line;
};

static int task(void *vctx, size_t t, struct wp_out *out)
{
    struct exec_ctx *c = vctx;
    volatile sig_atomic_t *stop = sigstop_install();
    char err[2048] = "";
    int rc = sw_run_one(c->p, &c->p->runs[c->todo[t]], c->dir, stop, err, sizeof err);
    wp_out_put(out, err, strlen(err) + 1);
    if (*stop) return 3; /* this worker was signalled: it runs nothing more, the sweep stops */
    return rc == 0 ? 0 : rc == -1 ? 1 : 2;
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

/* "sweep: runs 120/400 (3 failed), 12 s, ETA 28 s" on stderr, at most 5 times a second */
static void line(struct exec_ctx *c, size_t done, size_t total, int final)
{
    double now = wall();
    if (!final && now - c->last < 0.2) return;
    c->last = now;
    double el = now - c->t0, eta = done ? el * (double)(total - done) / (double)done : 0;
    fprintf(stderr, "\rsweep: runs %zu/%zu (%zu failed), %.0f s, ETA %.0f s   %s", c->before + done,
            c->before + total, c->failed, el, eta, final ? "\n" : "");
    fflush(stderr);
    c->line = 1;
}

/* a task status that is a failed run: the run's own failure, or its worker died */
static int failed(int status)
{
    return status == 1 || status == WP_TASK_DIED;
}

static void on_progress(void *vctx, size_t done, size_t total)
{
    struct exec_ctx *c = vctx;
    if (c->o->on_progress) c->o->on_progress(c->o->cb_ctx, c->before + done, c->before + total);
    if (!c->o->progress || wall() - c->last < 0.2) return;
    c->failed = 0; /* recounted when shown: results arrive in any order */
    for (size_t t = 0; t < c->pool->ntasks; t++)
        c->failed += c->pool->res[t].done && failed(c->pool->res[t].status);
    line(c, done, total, 0);
}

static int on_cancel(void *vctx)
{
    const struct exec_ctx *c = vctx;
    return c->o->cancel(c->o->cb_ctx);
}

/* DIR/runs/, with its manifest (it lists nothing: each run directory carries its own). */
static int runs_dir(const char *dir, char *err, size_t len)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/runs", dir);
    if (mkdir(path, 0777) != 0 && errno != EEXIST) {
        snprintf(err, len, "cannot create %s: %s", path, strerror(errno));
        return -1;
    }
    snprintf(path, sizeof path, "%s/runs/.tcpchaos", dir);
    if (access(path, F_OK) == 0) return 0;
    snprintf(path, sizeof path, "%s/runs", dir);
    if (outdir_manifest(path, NULL, 0) != 0) {
        snprintf(err, len, "cannot write %s/.tcpchaos", path);
        return -1;
    }
    return 0;
}

struct by_hash {
    uint64_t hash;
    size_t index;
};

static int cmp_hash(const void *a, const void *b)
{
    const struct by_hash *x = a, *y = b;
    if (x->hash != y->hash) return x->hash < y->hash ? -1 : 1;
    return x->index < y->index ? -1 : x->index > y->index;
}

static int cmp_index(const void *a, const void *b)
{
    const struct by_hash *x = a, *y = b;
    return x->index < y->index ? -1 : x->index > y->index;
}

int sw_execute(const struct sw_plan *p, const char *dir, const struct sw_exec_opts *o,
               struct sw_exec_stats *st, char *err, size_t len)
{
    memset(st, 0, sizeof *st);
    err[0] = '\0';
    double t0 = wall();
    if (runs_dir(dir, err, len)) return -1;
    struct exec_ctx c = {
        .p = p, .dir = dir, .o = o, .todo = malloc((p->nruns ? p->nruns : 1) * sizeof(size_t))};
    if (!c.todo) {
        snprintf(err, len, "out of memory");
        return -1;
    }
    size_t ntodo = 0, nmine = 0;
    for (size_t k = 0; k < p->nruns; k++) /* the shard's runs, in plan order */
        if (sw_in_shard(&o->shard, p->runs[k].point)) c.todo[nmine++] = k;
    struct by_hash *u = malloc((nmine ? nmine : 1) * sizeof *u);
    if (!u) {
        free(c.todo);
        snprintf(err, len, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < nmine; i++)
        u[i] = (struct by_hash){p->runs[c.todo[i]].hash, c.todo[i]};
    qsort(u, nmine, sizeof *u, cmp_hash);
    size_t nu = 0; /* one per address: the first in plan order */
    for (size_t i = 0; i < nmine; i++)
        if (!i || u[i].hash != u[i - 1].hash) u[nu++] = u[i];
    qsort(u, nu, sizeof *u, cmp_index);
    for (size_t i = 0; i < nu; i++) {
        size_t k = u[i].index;
        const struct sw_run *r = &p->runs[k];
        st->runs++;
        if (run_done(dir, r->id))
            st->done_before++;
        else
            c.todo[ntodo++] = k;
    }
    free(u);
    struct wp pool;
    struct wp_opts wo = {.workers = o->workers,
                         .signals = o->signals,
                         .died_ok = 1, /* a crashed run is a failed point, not a failed sweep */
                         .on_progress = o->progress || o->on_progress ? on_progress : NULL,
                         .cancel = o->cancel ? on_cancel : NULL,
                         .cb_ctx = &c};
    c.pool = &pool;
    c.before = st->done_before;
    c.t0 = c.last = wall();
    int rc = wp_run(&pool, ntodo, task, &c, &wo);
    if (c.line) {
        c.failed = 0;
        for (size_t t = 0; t < ntodo; t++)
            c.failed += pool.res[t].done && failed(pool.res[t].status);
        line(&c, pool.ndone, ntodo, 1);
    }
    for (size_t t = 0; t < ntodo; t++) {
        const struct wp_result *res = &pool.res[t];
        if (!res->done) {
            st->missing++;
        } else if (res->status == 0) {
            st->ran++;
        } else if (res->status == 1) {
            st->ran++;
            st->failed++;
        } else if (res->status == WP_TASK_DIED) { /* recorded here: the worker could not */
            st->ran++;
            st->failed++;
            char why[2048];
            if (sw_run_failed(p, &p->runs[c.todo[t]], dir, res->pid, (const char *)res->data, why,
                              sizeof why) != 0 &&
                !err[0])
                snprintf(err, len, "%s", why);
        } else if (res->status == 3) {
            st->missing++;
            st->interrupted = 1;
        } else {
            st->missing++;
            if (res->status == 2 && rc == WP_DONE && res->n && !err[0])
                snprintf(err, len, "%.*s", (int)res->n, (const char *)res->data);
        }
    }
    if (rc == WP_FAILED) snprintf(err, len, "%s", pool.err);
    st->interrupted |= rc == WP_INTERRUPTED || (rc == WP_DONE && st->missing && !err[0]);
    if (st->interrupted) err[0] = '\0';
    wp_free(&pool);
    free(c.todo);
    st->wall = wall() - t0;
    if (rc == WP_FAILED || (err[0] && !st->interrupted)) return -1;
    return st->interrupted ? 1 : 0;
}
