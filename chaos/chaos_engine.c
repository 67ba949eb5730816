/* chaos_engine.c: engine construction and the engine-independent helpers (chaos_engine.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "chaos/chaos_engine.h"

int chaos_eng_open(struct chaos_engine *e, const struct scenario *sc, int model, char *err,
                   size_t len)
{
    if (model) return chaos_eng_open_model(e, sc, err, len);
    int rc = chaos_eng_open_sim(e, sc);
    if (rc) snprintf(err, len, "out of memory");
    return rc;
}

double chaos_eng_distance(const struct chaos_engine *a, const struct chaos_engine *b, double *d)
{
    double *wa = malloc((2 * (size_t)a->nflows + 1) * sizeof *wa), *wb = wa + a->nflows, sum = 0;
    if (!wa) return NAN;
    a->ops->windows(a, wa);
    b->ops->windows(b, wb);
    for (int f = 0; f < a->nflows; f++) {
        double x = wb[f] - wa[f];
        if (d) d[f] = x;
        sum += x * x;
    }
    free(wa);
    return sqrt(sum);
}
