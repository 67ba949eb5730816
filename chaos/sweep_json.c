/* sweep_json.c: the plan's axes, engines and members as JSON, one writer for sweep.json
 * (sweep_state.c) and results.json (sweep_table.c) (sweep.h). */
#include <jansson.h>
#include <math.h>

#include "chaos/sweep.h"

void sw_json_plan(json_t *o, const struct sw_plan *p, int numbers)
{
    const struct sw_spec *s = p->spec;
    json_t *axes = json_array(), *eng = json_array();
    for (int a = 0; a < s->naxes; a++) {
        json_t *x = json_object(), *v = json_array(), *nv = numbers ? json_array() : NULL;
        json_object_set_new(x, "key", json_string(s->axes[a].key));
        for (int i = 0; i < s->axes[a].n; i++) {
            json_array_append_new(v, json_string(s->axes[a].text[i]));
            if (nv)
                json_array_append_new(nv, isfinite(s->axes[a].num[i]) ? json_real(s->axes[a].num[i])
                                                                      : json_null());
        }
        json_object_set_new(x, "values", v);
        if (nv) json_object_set_new(x, "numbers", nv);
        json_array_append_new(axes, x);
    }
    json_object_set_new(o, "axes", axes);
    for (int e = 0; e < p->nengines; e++)
        json_array_append_new(eng, json_string(sw_engine_names[p->engine[e]]));
    json_object_set_new(o, "engines", eng);
    json_object_set_new(o, "members", json_integer(p->members));
}
