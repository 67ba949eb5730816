/* api_impl.h: what the public API's files (api_*.c) share: the handles' insides. */
#ifndef TC_API_IMPL_H
#define TC_API_IMPL_H

#include <stdatomic.h>

#include "chaos/chaos.h"
#include "chaos/chaos_engine.h"
#include "include/tcpchaos.h"
#include "net/scenario.h"

/* A scenario shared by a simulation and its clones (struct sim keeps a pointer to it). */
struct api_scen {
    atomic_int refs;
    struct scenario sc;
};
struct api_scen *api_scen_new(const struct scenario *sc);
void api_scen_put(struct api_scen *s);

struct tc_scenario {
    char *path;  /* the file, or */
    char *text;  /* the text (tc_scenario_parse) */
    char **sets; /* overrides, in order */
    int nsets;
    struct scenario sc;
};

struct tc_sim {
    struct chaos_rec rec; /* first: the packet engine's hooks.ctx is &rec, i.e. the tc_sim */
    struct chaos_engine e;
    struct api_scen *scen;
    int engine;
    tc_loss_fn on_loss;
    void *loss_ctx;
    tc_cwnd_fn on_cwnd;
    void *cwnd_ctx;
    size_t reported; /* losses already passed to on_loss */
};

/* Fill err (may be NULL); returns code. */
int api_fail(tc_error *err, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
void api_ok(tc_error *err);
/* The whole file at path as a string (tc_free), or NULL. */
char *api_slurp(const char *path);

#endif
