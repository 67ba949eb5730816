/* model_out.c: model.json. Deterministic (no wall-clock fields), so it is byte-identical for
 * identical inputs like the rest of the run directory. */
#include "core/jstr.h"
#include "model/model_out.h"

#include <jansson.h>

int model_out_json(const char *path, const struct scenario *sc, const struct model *m)
{
    const struct model_params *p = &m->p;
    const struct model_setup *su = &m->su;
    char wn[256];
    json_t *flows = json_array();
    for (int i = 0; i < su->n; i++)
        json_array_append_new(flows, json_pack("{s:o, s:f, s:f, s:f, s:i}", "name",
                                               tc_jstr(sc->flows[i].name), "D_s", su->D[i],
                                               "loop_s", tc_to_s(su->loop_ns[i]), "phase",
                                               su->phase[i], "rank", su->rank[i] + 1));
    json_t *par =
        json_pack("{s:s, s:i, s:b, s:b, s:s, s:b, s:b, s:b, s:b, s:f, s:b, s:i}", "winner",
                  model_winner_name(p, sc, wn, sizeof wn), "overflow", p->overflow, "queue",
                  p->queue, "notify", p->notify, "rtt", p->rtt == MR_PAPER ? "paper" : "exact",
                  "recovery", p->recovery, "timeouts", p->timeouts, "slow_start", p->slow_start,
                  "backoff", p->backoff, "rto", p->rto, "fast", p->fast, "macro", p->macro);
    json_t *root =
        json_pack("{s:s, s:o, s:f, s:f, s:f, s:o, s:I, s:I}", "engine", "model", "params", par,
                  "tau_s", su->tau, "B", su->B, "K", su->K, "flows", flows, "slots_stepped",
                  (json_int_t)m->slots_stepped, "nodes", (json_int_t)m->nodes);
    if (!root) return -1;
    int rc =
        json_dump_file(root, path, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(root);
    return rc;
}
