/* sweep.h: parameter studies (docs/sweeps.md). A spec (libconfig) names a base scenario, axes
 * of `--set` values, an ensemble of initial conditions and the engines; the plan is the cross
 * product of the axes (the last axis varies fastest) times the ensemble times the engines, one
 * run each. Every run is addressed by the hash of what it resolves to (the scenario after every
 * override, the engine, the analysis options), so identical runs happen once, a rerun finds
 * what is done, and shards of one spec on several machines merge into the same table.
 *
 *   sw_spec_load     spec file -> struct sw_spec (errors: FILE:LINE: field: why)
 *   sw_plan_build    spec -> runs, each resolved and hashed (errors before anything runs)
 *   sw_execute       the missing runs of one shard, over the worker pool, into DIR/runs/
 *   sw_table_write   results.csv and results.json from the run directories (sweep_table.c)
 */
#ifndef TC_SWEEP_H
#define TC_SWEEP_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "analysis/ana.h"

#define SW_MAX_AXES 8
#define SW_MAX_SETS 64
#define SW_MAX_ENS 1024
#define SW_MAX_POINTS 1000000
#define SW_MAX_FLOWS (1 << 20)  /* results.csv has columns per flow */
#define SW_MAX_RUNS 1000000     /* points x engines x ensemble members */
#define SW_MAX_SHARDS (1 << 20) /* --shard I/N: N at most */
/* sweep.json: 10^6 run ids (22 MB) and up to 1,000,007 axis values of at most 63 printable
 * bytes, each at most doubled by escapes (160 MB) */
#define SW_STATE_MAX_BYTES (256L << 20)
/* text of one run's overrides (sw_run_sets): SW_MAX_SETS of up to 1,000 bytes (the --set
 * limit), 8 axes of key and value, 16 ensemble starts, seed, duration */
#define SW_SETS_BYTES (1 << 17)
#define SW_MAX_INT_END 9007199254740992.0 /* 2^53: integer range ends, exact in a double */

enum { SW_PACKET = 1, SW_MODEL = 2 };
extern const char *const sw_engine_names[3]; /* [SW_PACKET], [SW_MODEL] */

struct sw_axis {
    char key[256];
    int line;
    int n;
    char (*text)[64]; /* n values as given to --set */
    double *num;      /* numeric value (NAN when not a number), for tables and figures */
};

struct sw_spec {
    char file[1024];         /* the spec */
    char scenario[1024];     /* base scenario, relative to the spec's directory when not absolute */
    char dir[1024];          /* the spec's directory ("" for the current one), for relative paths */
    int scenario_axis;       /* index of the axis over scenario files ("scenario"), or -1 */
    char *sets[SW_MAX_SETS]; /* fixed overrides, applied first */
    int nsets;
    double duration; /* 0: the scenario's */
    int engines;     /* SW_PACKET | SW_MODEL */
    int naxes;
    struct sw_axis axes[SW_MAX_AXES];
    /* ensemble: size members; member i sets flows.F.start for each listed flow (start[i],
     * absolute, or the flow's own start + start[i] when offsets) and/or seed = seed + i */
    int ens_size, ens_seed, ens_offsets, ens_nflows, ens_line;
    char ens_flows[16][64];
    double *ens_start;   /* ens_size values, or NULL */
    struct ana_opts ana; /* skip = the transient; render is always off for runs */
};

/* 0, or -1 with "FILE:LINE: field: why" in err (bad input: exit status 2). */
int sw_spec_load(struct sw_spec *s, const char *file, char *err, size_t len);
void sw_spec_free(struct sw_spec *s);
/* A file named in the spec, relative to the spec's directory unless absolute. */
void sw_resolve(const struct sw_spec *s, const char *name, char *buf, size_t len);

struct sw_run {
    uint64_t hash;
    char id[17]; /* hash in hex: the run directory DIR/runs/ID */
    size_t point;
    int member, engine;
};

struct sw_plan {
    const struct sw_spec *spec;
    size_t npoints, nruns; /* nruns = npoints * nengines * ens (point-major, engine, member) */
    int nengines, engine[2], members;
    struct sw_run *runs;
    uint64_t hash; /* of every point's axis values and run ids: equal plans, equal hash */
    char id[17];
    uint64_t seed0; /* the base scenario's seed and ensemble flows' starts (s) */
    double start0[16];
    int maxflows; /* largest flow count over the plan */
    char **flow;  /* names of flows 1..maxflows (of the first point that has them), owned */
};

/* The scenario file of run r: the spec's, or the value of the "scenario" axis. */
const char *sw_run_scenario(const struct sw_plan *p, const struct sw_run *r, char *buf, size_t len);
/* Axis index of point p on axis a. */
int sw_point_index(const struct sw_plan *p, size_t point, int axis);
/* The overrides of run r ("key=value", in order: fixed sets, axes, ensemble, duration) into
 * out (at most max); count, or -1 when they do not fit. Strings point into buf. */
int sw_run_sets(const struct sw_plan *p, const struct sw_run *r, const char **out, int max,
                char *buf, size_t buflen);

/* Resolve every run (load its scenario; for the model, check it is in the model's class) and
 * hash it. 0, or -1 with "SPEC:LINE: axes[i] (KEY): VALUE: why" in err (bad input). */
int sw_plan_build(struct sw_plan *p, const struct sw_spec *s, char *err, size_t len);
/* The same, calling progress(ctx, done, nruns) after each resolved run (a plan of 10^6 runs
 * takes most of an hour to resolve); progress may be NULL. */
int sw_plan_build_cb(struct sw_plan *p, const struct sw_spec *s,
                     void (*progress)(void *ctx, size_t done, size_t total), void *ctx, char *err,
                     size_t len);
void sw_plan_free(struct sw_plan *p);

/* Shard I of N: the points with point % N == I. */
struct sw_shard {
    int i, n;
};
int sw_in_shard(const struct sw_shard *sh, size_t point);
/* "I/N" with 0 <= I < N <= 2^20: 0, or -1 (sh unchanged). */
int sw_shard_parse(struct sw_shard *sh, const char *text);

struct sw_exec_opts {
    int workers;  /* 0: one per CPU */
    int progress; /* progress line on stderr */
    int signals;  /* SIGINT/SIGTERM/SIGHUP stop the sweep cleanly (the CLI); 0: left alone */
    struct sw_shard shard;
    /* In the calling process, as runs finish: done of total, the shard's distinct runs (done
     * counts those finished before); and polled: nonzero stops the sweep as SIGINT does
     * (what finished is kept, sw_execute returns 1). Either may be NULL. */
    void (*on_progress)(void *ctx, size_t done, size_t total);
    int (*cancel)(void *ctx);
    void *cb_ctx;
};
struct sw_exec_stats {
    size_t runs, done_before, ran, failed, missing; /* of the shard */
    int interrupted;
    double wall;
};
/* Run what DIR/runs/ lacks (or recorded as failed) for the shard. 0 finished (some runs may
 * have failed: st->failed), 1 interrupted, -1 runtime failure (err). */
int sw_execute(const struct sw_plan *p, const char *dir, const struct sw_exec_opts *o,
               struct sw_exec_stats *st, char *err, size_t len);

/* One run in the calling process into DIR/runs/ID. 0 ok; -1 failed (err, also recorded in
 * the run's run.json); -2 could not even record (err). stop: polled, nonzero aborts. */
int sw_run_one(const struct sw_plan *p, const struct sw_run *r, const char *dir,
               volatile sig_atomic_t *stop, char *err, size_t len);

/* Record run r as failed with why (its worker died: pid), as sw_run_one records a failure:
 * DIR/runs/ID with run.json only; what worker pid left unfinished there is removed. 0, or -1
 * (err). */
int sw_run_failed(const struct sw_plan *p, const struct sw_run *r, const char *dir, long pid,
                  const char *why, char *err, size_t len);

struct sw_totals {
    size_t points, ok, failed, missing; /* runs, counted per point, engine and member */
};
/* results.csv and results.json into DIR from the run directories found under dirs[0..n)
 * (each a sweep directory holding runs/); only the shard's points. 0, or -1 (err). */
int sw_table_write(const struct sw_plan *p, const char *out, const char *const *dirs, int n,
                   const struct sw_shard *sh, struct sw_totals *tot, char *err, size_t len);

/* The plan's "axes" (each key, its values as given and, with numbers, as numbers), "engines"
 * and "members", in that order, into o: the part sweep.json and results.json share
 * (sweep_json.c). */
struct json_t;
void sw_json_plan(struct json_t *o, const struct sw_plan *p, int numbers);

/* DIR/sweep.json: the whole plan (axes, engines, every run's point, member, engine and id) and
 * the shard, so that `sweep merge` rebuilds the table from directories alone. */
int sw_state_write(const struct sw_plan *p, const struct sw_shard *sh, const char *dir, char *err,
                   size_t len);
/* Read it back into a spec (the table's part only) and a plan; p->spec points at s. 0; 1 when
 * DIR has no sweep.json; -1 malformed (err). Free with sw_plan_free and sw_spec_free. */
int sw_state_read(const char *dir, struct sw_spec *s, struct sw_plan *p, struct sw_shard *sh,
                  char *err, size_t len);

/* ---- the whole command (sweep_dir.c) ---- */

struct sw_opts {
    struct sw_exec_opts exec;
    int figures; /* render gnuplot figures into DIR/figures */
};
struct sw_report {
    struct sw_exec_stats ex;
    struct sw_totals tot;
    char notice[512]; /* figures not rendered, why */
};
enum { SW_OK = 0, SW_INTERRUPTED = 1, SW_SOME_FAILED = 2, SW_FAIL = -1, SW_REFUSED = -2 };

/* Run the plan's shard into DIR (absent, empty, or an earlier sweep directory: resumed), then
 * write the table, the state and the figures. SW_OK, SW_SOME_FAILED (finished, some runs
 * failed), SW_INTERRUPTED (rerun to finish), SW_FAIL or SW_REFUSED (DIR is not ours), err. */
int sw_sweep(const struct sw_plan *p, const char *dir, const struct sw_opts *o,
             struct sw_report *rep, char *err, size_t len);
/* The whole sweep of the spec file: sw_spec_load, sw_plan_build (a bad spec is SW_REFUSED,
 * before anything runs), then sw_sweep. */
int sw_sweep_spec(const char *spec, const char *dir, const struct sw_opts *o, struct sw_report *rep,
                  char *err, size_t len);
/* The table of shards dirs[0..n) of one plan into OUT. SW_OK, SW_SOME_FAILED (runs failed or
 * missing), SW_REFUSED (different plans, shards missing or twice, OUT not ours), SW_FAIL. */
int sw_merge(const char *out, const char *const *dirs, int n, int figures, struct sw_report *rep,
             char *err, size_t len);

/* Figures of the table in DIR (sweep_plot.c): 1 rendered, 0 not (notice), -1 write error. */
int sw_plot(const struct sw_plan *p, const char *dir, int render, char *notice, size_t len);

#endif
