/* workers.h: a pool of forked worker processes for many independent short runs (basin cells,
 * Lyapunov base points, parameter sweeps). Generic: a task is an index 0..n-1 and a function
 * that runs in the worker and returns bytes; the parent keeps every result under its index, so
 * what the caller sees never depends on the number of workers or on who finished first.
 *
 *   parent (libev loop)                          worker k (forked, same memory image)
 *     cmd pipe  ---- task id (u64) ------------>   run fn(ctx, task, &out)
 *     res pipe  <--- {task, status, len, bytes} --   ... next task id, or EOF: _exit(0)
 *     ev_io on every res pipe, ev_child on every worker, ev_signal on SIGINT/SIGTERM
 *
 * Ctrl-C (SIGINT) or SIGTERM (with o->signals), or the cancel callback, stops cleanly: no new
 * tasks, workers are terminated, results that had arrived are kept and wp_run returns
 * WP_INTERRUPTED so the caller marks its summary. Uses libev's default loop (child watchers
 * need it): one wp_run at a time per process. */
#ifndef TC_WORKERS_H
#define TC_WORKERS_H

#include <stddef.h>
#include <stdint.h>

struct wp_out {
    unsigned char *data;
    size_t n, cap;
};
int wp_out_put(struct wp_out *o, const void *p, size_t n); /* 0, or -1 on ENOMEM */

/* Runs in a worker. 0 ok (out holds the result), nonzero: the task failed (status kept). */
typedef int (*wp_task_fn)(void *ctx, size_t task, struct wp_out *out);

struct wp_result {
    int done;   /* a result arrived */
    int status; /* fn's return value, or WP_TASK_DIED */
    long pid;   /* the worker that ran it */
    unsigned char *data;
    size_t n;
};

struct wp_opts {
    int workers;       /* 0: one per online CPU */
    int progress;      /* progress bar on stderr */
    const char *label; /* shown in the progress bar */
    int signals;       /* stop cleanly on SIGINT/SIGTERM (handlers restored afterwards) */
    /* A worker that dies during a task (killed by a signal, aborted, exited): 0, the run fails
     * (WP_FAILED); 1, that task alone fails: its result is WP_TASK_DIED with a NUL-terminated
     * "worker killed by signal N (SIGNAME)" as data, and a new worker takes the dead one's
     * place. */
    int died_ok;
    /* In the parent: each result that arrives; and polled (every result, and every 50 ms):
     * nonzero stops the run as SIGINT does. Either may be NULL. */
    void (*on_progress)(void *ctx, size_t done, size_t total);
    int (*cancel)(void *ctx);
    void *cb_ctx;
};

enum { WP_DONE = 0, WP_INTERRUPTED = 1, WP_FAILED = -1 };
enum { WP_TASK_DIED = -1000 };

struct wp {
    size_t ntasks, ndone;
    struct wp_result *res; /* ntasks */
    int workers;           /* how many were used */
    char err[256];         /* why, after WP_FAILED */
};

/* Run tasks 0..ntasks-1 over the pool. WP_DONE, WP_INTERRUPTED or WP_FAILED (p->err). */
int wp_run(struct wp *p, size_t ntasks, wp_task_fn fn, void *ctx, const struct wp_opts *o);
void wp_free(struct wp *p);
int wp_default_workers(void);

#endif
