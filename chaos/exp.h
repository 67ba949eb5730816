/* exp.h: what the four experiments (exp_butterfly.h, exp_lyapunov.h, exp_basin.h,
 * exp_orbit.h) share. Each is an options struct in and a results struct out:
 *
 *   xxx_defaults(&opts)                    the command line's defaults
 *   xxx_run(sc, &opts, &ctl, &res, err)    compute; no files (except the analysis toolkit's
 *                                          outputs where an experiment needs its entropies)
 *   xxx_write(dir, sc, &opts, &res, ...)   every output file of the experiment into dir
 *   xxx_free(&res)
 *
 * `struct exp_ctl` says how to run: which engine, how many workers, and the progress and
 * cancellation callbacks. A sweep calls xxx_run in a loop with its own ctl. */
#ifndef TC_EXP_H
#define TC_EXP_H

#include <jansson.h>
#include <stddef.h>

#include "chaos/chaos.h"
#include "chaos/chaos_ana.h"
#include "chaos/chaos_engine.h"
#include "net/scenario.h"

/* Return codes of xxx_run: bad input (err names the option) or a runtime failure. */
enum { EXP_OK = 0, EXP_BADINPUT = -1, EXP_FAIL = -2 };

struct exp_ctl {
    int model;   /* 1: the fluid+phase model (docs/model.md) instead of the packet simulator */
    int workers; /* worker processes of the pool experiments; 0: one per online CPU */
    int bar;     /* draw the pool's progress bar on stderr (the CLI, on a terminal) */
    int signals; /* SIGINT/SIGTERM stop the pool cleanly (the CLI); 0: signals left alone */
    /* Called in the calling process as work completes (tasks, or samples); may be NULL. */
    void (*progress)(void *ctx, size_t done, size_t total);
    /* Polled in the calling process; nonzero stops the experiment early: what finished is
     * kept and the result says complete = 0. May be NULL. */
    int (*cancel)(void *ctx);
    void *ctx;
};

/* 1 if ctl asks to stop now. */
int exp_cancelled(const struct exp_ctl *ctl);
void exp_progress(const struct exp_ctl *ctl, size_t done, size_t total);
/* The worker pool's options for ctl (NULL: defaults, no bar, no signal handling). */
struct wp_opts;
void exp_pool_opts(const struct exp_ctl *ctl, const char *label, struct wp_opts *wo);
/* A fresh engine per ctl->model: EXP_OK, EXP_BADINPUT (outside the model's class) or EXP_FAIL,
 * with err "SCENARIO: why". */
int exp_engine(const struct exp_ctl *ctl, const struct scenario *sc, struct chaos_engine *e,
               char *err, size_t len);

/* The base points of lyapunov and lyapunov --fsle: "skip + (bases - 1) * spacing" must not
 * overflow and must lie before the end of the run. EXP_OK, or EXP_BADINPUT with err. */
int exp_check_bases(const struct scenario *sc, long bases, tc_time skip, tc_time spacing, char *err,
                    size_t len);
/* Their reference: one run of the whole scenario on ctl's engine with its losses recorded into
 * rec (initialised by the caller), cloned into bases[i] at skip + i spacing, i < nbases.
 * *engine: the engine's name. EXP_OK (bases[] to free by the caller), or EXP_BADINPUT /
 * EXP_FAIL with err (nothing left allocated but rec). */
int exp_reference(const struct exp_ctl *ctl, const struct scenario *sc, tc_time skip,
                  tc_time spacing, long nbases, struct chaos_rec *rec, struct chaos_engine *bases,
                  const char **engine, char *err, size_t len);
/* K1 (and K0, K2) of rec's losses from `skip` on, by the analysis toolkit exactly as
 * `tcpchaos analyze`, its outputs in anadir/analysis (anadir NULL: a temporary directory,
 * removed afterwards). EXP_OK, or EXP_FAIL with err. */
int exp_entropies(const struct scenario *sc, const struct chaos_rec *rec, tc_time skip,
                  const char *anadir, int render, struct chaos_entropies *ent, char *err,
                  size_t len);

/* Loss events [from, to) of r as losses.csv (docs/formats.md). 0, or -1 on a write error. */
int exp_write_losses(const char *path, const struct scenario *sc, const struct chaos_rec *r,
                     size_t from, size_t to);

/* JSON (jansson only): the head every experiment's JSON starts with ("program", "version",
 * "command", "engine" unless NULL, "scenario"); a real, or null when not finite; dumping
 * with the repository's formatting (2-space indent, keys in order, round-trippable reals).
 * exp_json_write takes the reference to root. 0, or -1. */
json_t *exp_json_head(const char *command, const char *engine, const struct scenario *sc);
json_t *exp_jreal(double v);

json_t *exp_jfigures(int rendered, const char *notice);
/* K1 of the reference as lyapunov and lyapunov --fsle report it (value, se, window, symbols). */
json_t *exp_jK1(const struct chaos_entropies *ent);
/* fclose with the stream's error state: 0, or -1 if anything failed. */
int exp_close(FILE *fp);
int exp_json_write(const char *path, json_t *root);

/* Render the gnuplot scripts names (NULL-terminated) in dir if render; rendered: 1 or 0 with
 * notice saying why ("figures not rendered (--no-render)" when render is 0). */
int exp_render(const char *dir, const char *const *names, int render, char *notice, size_t len);

/* A directory for the analysis toolkit's outputs: sub inside dir, or (dir NULL) a fresh
 * temporary directory; exp_tmpdir_remove removes the latter after use. 0, or -1. */
int exp_anadir(const char *dir, const char *sub, char *buf, size_t len);
void exp_tmpdir_remove(const char *path);

#endif
