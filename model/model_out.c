/* model_out.c: model.json. Deterministic (no wall-clock fields), so it is byte-identical for
 * identical inputs like the rest of the run directory. */
#include "core/jstr.h"
#include "model/model_out.h"

#include <jansson.h>
#include <stdlib.h>
#include <string.h>

/* "phase", "largest-delay" or the explicit order as names, first wins (malloc'd) */
static char *winner_name(const struct model *m, const struct scenario *sc)
{
    if (m->p.winner != MW_ORDER) return strdup(m->p.winner == MW_PHASE ? "phase" : "largest-delay");
    size_t len = 1;
    for (int i = 0; i < m->su.n; i++)
        len += strlen(sc->flows[i].name) + 1;
    char *buf = malloc(len), *o = buf;
    for (int r = 0; buf && r < m->su.n; r++) {
        const char *name = sc->flows[m->by_rank[r]].name;
        if (r) *o++ = ',';
        memcpy(o, name, strlen(name));
        o += strlen(name);
    }
    if (buf) *o = '\0';
    return buf;
}

int model_out_json(const char *path, const struct scenario *sc, const struct model *m)
{
    const struct model_params *p = &m->p;
    const struct model_setup *su = &m->su;
    char *wn = winner_name(m, sc);
    if (!wn) return -1;
    json_t *flows = json_array();
    for (int i = 0; i < su->n; i++)
        json_array_append_new(flows, json_pack("{s:o, s:f, s:f, s:f, s:i}", "name",
                                               tc_jstr(sc->flows[i].name), "D_s", su->D[i],
                                               "loop_s", tc_to_s(su->loop_ns[i]), "phase",
                                               su->phase[i], "rank", su->rank[i] + 1));
    json_t *par =
        json_pack("{s:s, s:i, s:b, s:b, s:s, s:b, s:b, s:b, s:b, s:f, s:b, s:i}", "winner", wn,
                  "overflow", p->overflow, "queue", p->queue, "notify", p->notify, "rtt",
                  p->rtt == MR_PAPER ? "paper" : "exact", "recovery", p->recovery, "timeouts",
                  p->timeouts, "slow_start", p->slow_start, "backoff", p->backoff, "rto", p->rto,
                  "fast", p->fast, "macro", p->macro);
    json_t *root =
        json_pack("{s:s, s:o, s:f, s:f, s:f, s:o, s:I, s:I}", "engine", "model", "params", par,
                  "tau_s", su->tau, "B", su->B, "K", su->K, "flows", flows, "slots_stepped",
                  (json_int_t)m->slots_stepped, "nodes", (json_int_t)m->nodes);
    free(wn);
    if (!root) return -1;
    int rc =
        json_dump_file(root, path, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(root);
    return rc;
}
