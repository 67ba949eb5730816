/* scenario_impl.h: what the scenario parser's files share (net/scenario.c reads entries,
 * net/scenario_group.c expands flow and link groups into them). Not for use outside net/. */
#ifndef TC_SCENARIO_IMPL_H
#define TC_SCENARIO_IMPL_H

#include <libconfig.h>

#include "net/sc_index.h"
#include "net/scenario.h"

struct sc_ctx {
    const char *file;
    char *err;
    int errlen;
    int line_hint; /* line of the group being expanded: its members have no line of their own */
    struct scenario *sc;
    struct sc_index node_ix, flow_ix, link_ix;
    /* --set overrides naming a group member (flows.f17.x): applied to the member */
    const char **deferred;
    int ndeferred;
    char *deferred_used;
};

int sc_fail(struct sc_ctx *c, const config_setting_t *s, const char *field, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Apply "path=value" below setting `cur` (path relative to it). 0, or -1 with c->err set. */
int sc_override_at(struct sc_ctx *c, config_setting_t *cur, const char *path, const char *value,
                   const char *ov);

/* ---- groups (net/scenario_group.c) ---- */

/* Is list entry g a group (it has a `count`)? */
int sg_is_group(const config_setting_t *g);
/* Check group g of list `what` ("links" or "flows", entry `where`) and return its member count
 * (> 0), or -1 with the error. */
long sg_count(struct sc_ctx *c, const config_setting_t *g, const char *where);
/* Build member k (0-based) of group g as a plain entry in `out` (an empty group setting).
 * 0, or -1 with the error. */
int sg_member(struct sc_ctx *c, const config_setting_t *g, const char *where, long k, long n,
              config_setting_t *out);

#endif
