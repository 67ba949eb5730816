/* workers.c: the forked worker pool (diagram in workers.h). */
#include "chaos/workers.h"

#include "core/sigclean.h"

#include <errno.h>
#include <ev.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

struct worker {
    struct wrun *run;
    int idx;
    pid_t pid;
    int cmd, res; /* our ends: write task ids, read results; -1 when closed */
    int64_t task; /* outstanding task, -1: none */
    unsigned char *buf;
    size_t n, cap;
    int eof, exited, finished, status;
    ev_io io;
    ev_child cw;
};

struct wrun {
    struct wp *p;
    struct ev_loop *loop;
    const struct wp_opts *o;
    struct worker *w;
    int nw, live, stopping, failed, interrupted;
    size_t next;
    ev_signal sigint, sigterm, sighup;
    ev_timer poll;
    double t0, last;
    wp_task_fn fn; /* for workers started later (died_ok) */
    void *ctx;
};

int wp_out_put(struct wp_out *o, const void *p, size_t n)
{
    if (o->n + n > o->cap) {
        size_t c = o->cap ? o->cap : 256;
        while (c < o->n + n)
            c *= 2;
        unsigned char *d = realloc(o->data, c);
        if (!d) return -1;
        o->data = d;
        o->cap = c;
    }
    memcpy(o->data + o->n, p, n);
    o->n += n;
    return 0;
}

int wp_default_workers(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static int write_full(int fd, const void *p, size_t n)
{
    const char *c = p;
    while (n) {
        ssize_t k = write(fd, c, n);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return -1;
        c += k;
        n -= (size_t)k;
    }
    return 0;
}

static ssize_t read_full(int fd, void *p, size_t n)
{
    char *c = p;
    size_t got = 0;
    while (got < n) {
        ssize_t k = read(fd, c + got, n - got);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        got += (size_t)k;
    }
    return (ssize_t)got;
}

static void child_main(int cmd, int res, wp_task_fn fn, void *ctx)
{
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    signal(SIGCHLD, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    for (;;) {
        uint64_t task;
        if (read_full(cmd, &task, sizeof task) != (ssize_t)sizeof task) _exit(0);
        struct wp_out out = {0};
        int st = fn(ctx, (size_t)task, &out);
        uint64_t hdr[3] = {task, (uint64_t)(int64_t)st, (uint64_t)out.n};
        if (write_full(res, hdr, sizeof hdr) != 0 || (out.n && write_full(res, out.data, out.n)))
            _exit(3);
        free(out.data);
    }
}

static void stop_all(struct wrun *r);

static void check_cancel(struct wrun *r)
{
    if (!r->stopping && r->o->cancel && r->o->cancel(r->o->cb_ctx)) {
        r->interrupted = 1;
        stop_all(r);
    }
}

static void progress(struct wrun *r, int final)
{
    if (!final && r->o->on_progress) r->o->on_progress(r->o->cb_ctx, r->p->ndone, r->p->ntasks);
    if (!r->o->progress) return;
    double now = wall();
    if (!final && now - r->last < 0.2) return;
    r->last = now;
    size_t done = r->p->ndone, n = r->p->ntasks;
    int width = 30, fill = n ? (int)(width * done / n) : width;
    double el = now - r->t0, eta = done ? el * (double)(n - done) / (double)done : 0;
    fprintf(stderr, "\r[%s] [%.*s%*s] %zu/%zu  %.1f s  ETA %.0f s  (%d workers)%s",
            r->o->label ? r->o->label : "tasks", fill, "##############################",
            width - fill, "", done, n, el, eta, r->nw, final ? "\n" : "  ");
    fflush(stderr);
}

static void stop_all(struct wrun *r)
{
    r->stopping = 1;
    for (int i = 0; i < r->nw; i++) {
        struct worker *w = &r->w[i];
        if (w->cmd >= 0) {
            close(w->cmd);
            w->cmd = -1;
        }
        if (!w->exited && w->pid > 0) kill(w->pid, SIGTERM);
    }
}

static void assign(struct wrun *r, struct worker *w)
{
    if (w->cmd < 0) return;
    if (r->stopping || r->next >= r->p->ntasks) {
        close(w->cmd);
        w->cmd = -1;
        return;
    }
    uint64_t task = r->next++;
    w->task = (int64_t)task;
    if (write_full(w->cmd, &task, sizeof task) != 0) {
        close(w->cmd); /* it died: its exit reports the failure */
        w->cmd = -1;
    }
}

static const char *signame(int sig)
{
    static const struct {
        int sig;
        const char *name;
    } names[] = {{SIGKILL, "SIGKILL"}, {SIGABRT, "SIGABRT"}, {SIGSEGV, "SIGSEGV"},
                 {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},   {SIGILL, "SIGILL"},
                 {SIGTERM, "SIGTERM"}, {SIGINT, "SIGINT"},   {SIGHUP, "SIGHUP"},
                 {SIGPIPE, "SIGPIPE"}, {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].sig == sig) return names[i].name;
    return "?";
}

static void watch(struct wrun *r, struct worker *w);
static int spawn(struct wrun *r, int i, wp_task_fn fn, void *ctx);

/* Worker w died during its task (died_ok): the task fails with why, a new worker replaces w.
 * 0, or -1 when no result can be kept or no worker started (the run then fails). */
static int bury(struct wrun *r, struct worker *w)
{
    char why[160];
    if (WIFSIGNALED(w->status))
        snprintf(why, sizeof why, "worker killed by signal %d (%s)", WTERMSIG(w->status),
                 signame(WTERMSIG(w->status)));
    else
        snprintf(why, sizeof why, "worker exited with status %d", WEXITSTATUS(w->status));
    struct wp_result *res = &r->p->res[w->task];
    if (!res->done) {
        if (!(res->data = malloc(strlen(why) + 1))) return -1;
        memcpy(res->data, why, strlen(why) + 1);
        res->n = strlen(why) + 1;
        res->status = WP_TASK_DIED;
        res->pid = (long)w->pid;
        res->done = 1;
        r->p->ndone++;
    }
    free(w->buf);
    int idx = w->idx;
    *w = (struct worker){.run = r, .idx = idx, .cmd = -1, .res = -1, .task = -1};
    if (r->next >= r->p->ntasks) return 0; /* nothing left to give a new worker */
    if (spawn(r, idx, r->fn, r->ctx) != 0) return r->live > 0 ? 0 : -1;
    r->live++;
    watch(r, w);
    return 0;
}

static void finish(struct wrun *r, struct worker *w)
{
    if (w->finished || !w->eof || !w->exited) return;
    w->finished = 1;
    r->live--;
    if (w->task >= 0 && !r->stopping && r->o->died_ok) {
        if (bury(r, w) != 0) {
            snprintf(r->p->err, sizeof r->p->err, "a worker died and no other could start");
            r->failed = 1;
            stop_all(r);
        }
        progress(r, 0);
    } else if (w->task >= 0 && !r->stopping) {
        snprintf(r->p->err, sizeof r->p->err,
                 "worker %d (pid %ld) died during task %lld (status %d)", w->idx, (long)w->pid,
                 (long long)w->task, w->status);
        r->failed = 1;
        stop_all(r);
    }
    if (r->live == 0) ev_break(r->loop, EVBREAK_ALL);
}

static void take_frames(struct wrun *r, struct worker *w)
{
    for (;;) {
        uint64_t hdr[3];
        if (w->n < sizeof hdr) return;
        memcpy(hdr, w->buf, sizeof hdr);
        size_t len = (size_t)hdr[2], whole = sizeof hdr + len;
        if (w->n < whole) return;
        size_t task = (size_t)hdr[0];
        if (task < r->p->ntasks && !r->p->res[task].done) {
            struct wp_result *res = &r->p->res[task];
            res->data = malloc(len ? len : 1);
            if (!res->data) {
                snprintf(r->p->err, sizeof r->p->err, "out of memory keeping results");
                r->failed = 1;
                stop_all(r);
                return;
            }
            memcpy(res->data, w->buf + sizeof hdr, len);
            res->n = len;
            res->status = (int)(int64_t)hdr[1];
            res->pid = (long)w->pid;
            res->done = 1;
            r->p->ndone++;
        }
        memmove(w->buf, w->buf + whole, w->n - whole);
        w->n -= whole;
        if ((int64_t)task == w->task) {
            w->task = -1;
            assign(r, w);
        }
        progress(r, 0);
        check_cancel(r);
    }
}

static void on_readable(struct ev_loop *loop, ev_io *io, int revents)
{
    (void)revents;
    struct worker *w = io->data;
    struct wrun *r = w->run;
    for (;;) {
        if (w->cap - w->n < 65536) {
            size_t c = w->cap ? w->cap * 2 : 131072;
            unsigned char *b = realloc(w->buf, c);
            if (!b) {
                snprintf(r->p->err, sizeof r->p->err, "out of memory reading results");
                r->failed = 1;
                stop_all(r);
                return;
            }
            w->buf = b;
            w->cap = c;
        }
        ssize_t k = read(w->res, w->buf + w->n, w->cap - w->n);
        if (k > 0) {
            w->n += (size_t)k;
            take_frames(r, w);
            continue;
        }
        if (k < 0 && errno == EINTR) continue;
        if (k < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
        ev_io_stop(loop, io); /* EOF (or an error): the worker is gone */
        close(w->res);
        w->res = -1;
        w->eof = 1;
        finish(r, w);
        return;
    }
}

static void on_exit_cb(struct ev_loop *loop, ev_child *cw, int revents)
{
    (void)revents;
    struct worker *w = cw->data;
    ev_child_stop(loop, cw);
    w->exited = 1;
    w->status = cw->rstatus;
    if (w->cmd >= 0) {
        close(w->cmd);
        w->cmd = -1;
    }
    finish(w->run, w);
}

static void on_signal(struct ev_loop *loop, ev_signal *sw, int revents)
{
    (void)loop;
    (void)revents;
    struct wrun *r = sw->data;
    sigclean_note(sw->signum); /* the command exits with 128 + it, keeping partial results */
    if (!r->stopping) {
        r->interrupted = 1;
        stop_all(r);
    }
}

static void on_poll(struct ev_loop *loop, ev_timer *t, int revents)
{
    (void)loop;
    (void)revents;
    check_cancel(t->data);
}

static int spawn(struct wrun *r, int i, wp_task_fn fn, void *ctx)
{
    struct worker *w = &r->w[i];
    int cp[2], rp[2];
    if (pipe(cp) != 0) return -1;
    if (pipe(rp) != 0) {
        close(cp[0]);
        close(cp[1]);
        return -1;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        close(cp[0]), close(cp[1]), close(rp[0]), close(rp[1]);
        return -1;
    }
    if (pid == 0) {
        for (int j = 0; j < r->nw; j++) { /* the others' pipes: keep their EOFs working */
            if (j == i) continue;
            if (r->w[j].cmd >= 0) close(r->w[j].cmd);
            if (r->w[j].res >= 0) close(r->w[j].res);
        }
        close(cp[1]);
        close(rp[0]);
        child_main(cp[0], rp[1], fn, ctx);
        _exit(0);
    }
    close(cp[0]);
    close(rp[1]);
    w->pid = pid;
    w->cmd = cp[1];
    w->res = rp[0];
    fcntl(w->res, F_SETFL, fcntl(w->res, F_GETFL) | O_NONBLOCK);
    fcntl(w->cmd, F_SETFD, FD_CLOEXEC);
    fcntl(w->res, F_SETFD, FD_CLOEXEC);
    return 0;
}

/* Watch a started worker's results and exit, and give it a task. */
static void watch(struct wrun *r, struct worker *w)
{
    ev_io_init(&w->io, on_readable, w->res, EV_READ);
    w->io.data = w;
    ev_io_start(r->loop, &w->io);
    ev_child_init(&w->cw, on_exit_cb, w->pid, 0);
    w->cw.data = w;
    ev_child_start(r->loop, &w->cw);
    assign(r, w);
}

int wp_run(struct wp *p, size_t ntasks, wp_task_fn fn, void *ctx, const struct wp_opts *o)
{
    memset(p, 0, sizeof *p);
    p->ntasks = ntasks;
    p->res = calloc(ntasks ? ntasks : 1, sizeof *p->res);
    if (!p->res) {
        snprintf(p->err, sizeof p->err, "out of memory");
        return WP_FAILED;
    }
    struct wrun r = {.p = p, .o = o, .fn = fn, .ctx = ctx};
    r.nw = o->workers > 0 ? o->workers : wp_default_workers();
    if ((size_t)r.nw > ntasks) r.nw = ntasks ? (int)ntasks : 1;
    p->workers = r.nw;
    if (ntasks == 0) return WP_DONE;
    r.loop = ev_default_loop(0);
    r.w = calloc((size_t)r.nw, sizeof *r.w);
    if (!r.loop || !r.w) {
        free(r.w);
        snprintf(p->err, sizeof p->err, "cannot start the event loop");
        return WP_FAILED;
    }
    struct sigaction ign = {.sa_handler = SIG_IGN}, oldpipe;
    sigemptyset(&ign.sa_mask);
    sigaction(SIGPIPE, &ign, &oldpipe);
    for (int i = 0; i < r.nw; i++) {
        r.w[i].cmd = r.w[i].res = -1;
        r.w[i].task = -1;
    }
    int started = 0;
    for (; started < r.nw; started++)
        if (spawn(&r, started, fn, ctx) != 0) break;
    if (started == 0) {
        snprintf(p->err, sizeof p->err, "cannot fork a worker: %s", strerror(errno));
        free(r.w);
        sigaction(SIGPIPE, &oldpipe, NULL);
        return WP_FAILED;
    }
    r.nw = started;
    p->workers = started;
    r.live = started;
    r.t0 = r.last = wall();
    ev_signal_init(&r.sigint, on_signal, SIGINT);
    ev_signal_init(&r.sigterm, on_signal, SIGTERM);
    ev_signal_init(&r.sighup, on_signal, SIGHUP);
    r.sigint.data = r.sigterm.data = r.sighup.data = &r;
    struct sigaction oldint, oldterm, oldhup;
    if (o->signals) {
        sigaction(SIGINT, NULL, &oldint);
        sigaction(SIGTERM, NULL, &oldterm);
        sigaction(SIGHUP, NULL, &oldhup);
        ev_signal_start(r.loop, &r.sigint);
        ev_signal_start(r.loop, &r.sigterm);
        ev_signal_start(r.loop, &r.sighup);
    }
    ev_timer_init(&r.poll, on_poll, 0.05, 0.05);
    r.poll.data = &r;
    if (o->cancel) ev_timer_start(r.loop, &r.poll);
    for (int i = 0; i < r.nw; i++) {
        r.w[i].run = &r;
        r.w[i].idx = i;
        watch(&r, &r.w[i]);
    }
    ev_run(r.loop, 0);
    progress(&r, 1);
    if (o->signals) {
        ev_signal_stop(r.loop, &r.sigint);
        ev_signal_stop(r.loop, &r.sigterm);
        ev_signal_stop(r.loop, &r.sighup);
        /* libev leaves SIG_DFL behind: back to core/sigclean's handlers */
        sigaction(SIGINT, &oldint, NULL);
        sigaction(SIGTERM, &oldterm, NULL);
        sigaction(SIGHUP, &oldhup, NULL);
    }
    if (ev_is_active(&r.poll)) ev_timer_stop(r.loop, &r.poll);
    for (int i = 0; i < r.nw; i++) {
        struct worker *w = &r.w[i];
        if (ev_is_active(&w->io)) ev_io_stop(r.loop, &w->io);
        if (ev_is_active(&w->cw)) ev_child_stop(r.loop, &w->cw);
        if (w->cmd >= 0) close(w->cmd);
        if (w->res >= 0) close(w->res);
        free(w->buf);
    }
    free(r.w);
    sigaction(SIGPIPE, &oldpipe, NULL);
    if (r.failed) return WP_FAILED;
    if (r.interrupted || p->ndone < ntasks) {
        if (!p->err[0])
            snprintf(p->err, sizeof p->err, "interrupted: %zu of %zu tasks finished", p->ndone,
                     ntasks);
        return WP_INTERRUPTED;
    }
    return WP_DONE;
}

void wp_free(struct wp *p)
{
    if (p->res)
        for (size_t i = 0; i < p->ntasks; i++)
            free(p->res[i].data);
    free(p->res);
    memset(p, 0, sizeof *p);
}
