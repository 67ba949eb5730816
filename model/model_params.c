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
static int parse_order(struct model_params *p, const struct scenario *sc, const char *v)
{
    char buf[256];
    int seen[MODEL_MAX_FLOWS] = {0}, n = 0;
    snprintf(buf, sizeof buf, "%s", v);
    for (char *save = NULL, *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        int f = -1;
        for (int i = 0; i < sc->nflows; i++)
            if (!strcmp(sc->flows[i].name, t)) f = i;
        if (f < 0 && parse_int(t, 1, sc->nflows, &f) == 0) f--;
        if (f < 0 || seen[f] || n == sc->nflows) return -1;
        seen[f] = 1;
        p->order[n++] = f;
    }
    return n == sc->nflows ? 0 : -1;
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
            else if (parse_order(p, sc, v) == 0)
                p->winner = MW_ORDER;
            else
                return bad(sc, k, err, len,
                           "expected largest-delay, phase, or every flow once (tcp3,tcp1,...)");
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

const char *model_winner_name(const struct model_params *p, const struct scenario *sc, char *buf,
                              int len)
{
    if (p->winner == MW_LARGEST_DELAY)
        snprintf(buf, (size_t)len, "largest-delay");
    else if (p->winner == MW_PHASE)
        snprintf(buf, (size_t)len, "phase");
    else {
        int o = 0;
        buf[0] = '\0';
        for (int i = 0; i < sc->nflows && o < len; i++)
            o += snprintf(buf + o, (size_t)(len - o), "%s%s", i ? "," : "",
                          sc->flows[p->order[i]].name);
    }
    return buf;
}
