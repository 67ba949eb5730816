/* model_params.c: presets and the `model` group interpreter. Strict like the scenario reader:
 * an unknown key or a malformed value is an error, never silently the default. */
#include "model/model_params.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void model_params_preset(struct model_params *p, int paper)
{
    memset(p, 0, sizeof *p);
    p->winner = MW_PHASE;
    p->overflow = 0;
    p->queue = 1;
    p->notify = 1;
    p->rtt = MR_EXACT;
    p->recovery = 0; /* freezing through fast recovery made the agreement worse (docs/model.md) */
    p->timeouts = 1;
    p->slow_start = 1;
    p->backoff = 0; /* helps K1 on paper-2tcp but costs D0 (docs/model.md) */
    p->rto = 1.15;
    p->fast = 1;
    p->macro = 256;
    if (paper) {
        p->winner = MW_LARGEST_DELAY;
        p->overflow = 0;
        p->notify = p->queue = p->recovery = p->timeouts = p->slow_start = p->backoff = 0;
        p->rtt = MR_PAPER;
    }
}

static int bad(const struct scenario *sc, const struct sc_setting *k, char *err, int len,
               const char *what)
{
    if (k->line > 0)
        snprintf(err, (size_t)len, "%s:%d: model.%s: %s (got \"%s\")", sc->file, k->line, k->key,
                 what, k->value);
    else /* from --set: no line of the file (it printed ":0:") */
        snprintf(err, (size_t)len, "%s: model.%s: %s (got \"%s\")", sc->file, k->key, what,
                 k->value);
    return -1;
}

static int parse_bool(const char *v, int *out)
{
    if (!strcmp(v, "true") || !strcmp(v, "1") || !strcmp(v, "on"))
        *out = 1;
    else if (!strcmp(v, "false") || !strcmp(v, "0") || !strcmp(v, "off"))
        *out = 0;
    else
        return -1;
    return 0;
}

static int parse_int(const char *v, int lo, int hi, int *out)
{
    char *end;
    long x = strtol(v, &end, 10);
    if (!*v || *end || x < lo || x > hi) return -1;
    *out = (int)x;
    return 0;
}

/* "tcp3,tcp1,tcp2" or "3,1,2": every flow exactly once */
int model_params_order(const struct scenario *sc, const char *v, int *order)
{
    char *buf = strdup(v);
    unsigned char *seen = calloc((size_t)sc->nflows + 1, 1);
    int n = 0, rc = buf && seen ? 0 : -2;
    for (char *save = NULL, *t = rc ? NULL : strtok_r(buf, ",", &save); t;
         t = strtok_r(NULL, ",", &save)) {
        int f = -1;
        for (int i = 0; i < sc->nflows; i++)
            if (!strcmp(sc->flows[i].name, t)) f = i;
        if (f < 0 && parse_int(t, 1, sc->nflows, &f) == 0) f--;
        if (f < 0 || seen[f] || n == sc->nflows) {
            rc = -1;
            break;
        }
        seen[f] = 1;
        order[n++] = f;
    }
    if (rc == 0 && n != sc->nflows) rc = -1;
    free(seen);
    free(buf);
    return rc;
}

int model_params_parse(struct model_params *p, const struct scenario *sc, char *err, int len)
{
    int paper = 0;
    for (int i = 0; i < sc->nmodel; i++) {
        const struct sc_setting *k = &sc->model[i];
        if (strcmp(k->key, "preset")) continue;
        if (strcmp(k->value, "paper") && strcmp(k->value, "best"))
            return bad(sc, k, err, len, "expected \"paper\" or \"best\"");
        paper = !strcmp(k->value, "paper");
    }
    model_params_preset(p, paper);
    for (int i = 0; i < sc->nmodel; i++) {
        const struct sc_setting *k = &sc->model[i];
        const char *v = k->value;
        int r = 0;
        if (!strcmp(k->key, "preset")) continue;
        if (!strcmp(k->key, "winner")) {
            if (!strcmp(v, "largest-delay"))
                p->winner = MW_LARGEST_DELAY;
            else if (!strcmp(v, "phase"))
                p->winner = MW_PHASE;
            else {
                int *order = malloc(((size_t)sc->nflows + 1) * sizeof *order);
                int o = order ? model_params_order(sc, v, order) : -2;
                free(order);
                if (o == -2) return bad(sc, k, err, len, "out of memory");
                if (o != 0)
                    return bad(sc, k, err, len,
                               "expected largest-delay, phase, or every flow once (tcp3,tcp1,...)");
                p->winner = MW_ORDER;
                p->order_key = i;
            }
        } else if (!strcmp(k->key, "rtt")) {
            if (!strcmp(v, "paper"))
                p->rtt = MR_PAPER;
            else if (!strcmp(v, "exact"))
                p->rtt = MR_EXACT;
            else
                return bad(sc, k, err, len, "expected \"paper\" or \"exact\"");
        } else if (!strcmp(k->key, "overflow")) {
            r = parse_int(v, 0, 1000, &p->overflow);
        } else if (!strcmp(k->key, "macro")) {
            r = parse_int(v, 1, 1 << 20, &p->macro);
        } else if (!strcmp(k->key, "rto")) {
            char *end;
            p->rto = strtod(v, &end);
            r = (!*v || *end || !(p->rto >= 0 && p->rto < 1000)) ? -1 : 0;
        } else {
            static const char *const names[] = {"notify", "recovery", "timeouts", "slow_start",
                                                "fast",   "queue",    "backoff"};
            int *dst[] = {&p->notify, &p->recovery, &p->timeouts, &p->slow_start,
                          &p->fast,   &p->queue,    &p->backoff};
            int found = -1;
            for (int j = 0; j < 7; j++)
                if (!strcmp(k->key, names[j])) found = j;
            if (found < 0)
                return bad(sc, k, err, len,
                           "unknown key (preset, winner, overflow, queue, notify, rtt, recovery, "
                           "timeouts, slow_start, backoff, rto, fast, macro)");
            if (parse_bool(v, dst[found]) != 0)
                return bad(sc, k, err, len, "expected true or false");
        }
        if (r != 0) return bad(sc, k, err, len, "out of range or not a number");
    }
    return 0;
}
