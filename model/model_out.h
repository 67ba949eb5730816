/* model_out.h: the model's part of a run directory beyond the shared files: model.json (the
 * resolved switches, tau, the phases and winner order), and the context the trace hooks use. */
#ifndef TC_MODEL_OUT_H
#define TC_MODEL_OUT_H

#include "engine/trace.h"
#include "model/model.h"

struct model_out {
    struct tracer *tr;
    const char *node, *link;
};

int model_out_json(const char *path, const struct scenario *sc, const struct model *m);

#endif
