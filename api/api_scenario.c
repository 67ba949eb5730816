/* api_scenario.c: scenarios and errors of the public API (include/tcpchaos.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "api/api_impl.h"
#include "chaos/exp.h"
#include "version.h"

int api_fail(tc_error *err, int code, const char *fmt, ...)
{
    if (err) {
        err->code = code;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return code;
}

void api_ok(tc_error *err)
{
    if (err) {
        err->code = TC_OK;
        err->message[0] = 0;
    }
}

const char *tc_strerror(int code)
{
    switch (code) {
    case TC_OK:
        return "success";
    case TC_EFAIL:
        return "runtime failure";
    case TC_EINPUT:
        return "bad input";
    case TC_ENOMEM:
        return "out of memory";
    case TC_EUNSUPPORTED:
        return "not supported by this engine";
    case TC_ECANCELLED:
        return "cancelled";
    default:
        return "unknown error";
    }
}

const char *tc_version(void)
{
    return TCPCHAOS_VERSION;
}

void tc_free(void *p)
{
    free(p);
}

char *api_slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    size_t n = 0, cap = 4096;
    char *b = malloc(cap);
    for (size_t k; b && (k = fread(b + n, 1, cap - n - 1, fp)) > 0;) {
        n += k;
        if (cap - n < 2) {
            char *nb = realloc(b, cap *= 2);
            if (!nb) free(b);
            b = nb;
        }
    }
    int bad = ferror(fp);
    fclose(fp);
    if (!b || bad) {
        free(b);
        return NULL;
    }
    b[n] = 0;
    return b;
}

struct api_scen *api_scen_new(const struct scenario *sc)
{
    struct api_scen *s = malloc(sizeof *s);
    if (!s) return NULL;
    atomic_init(&s->refs, 1);
    s->sc = *sc;
    return s;
}

void api_scen_put(struct api_scen *s)
{
    if (s && atomic_fetch_sub(&s->refs, 1) == 1) free(s);
}

/* Parse the source with every override into sc->sc (unchanged on error). */
static int reload(tc_scenario *sc, tc_error *err)
{
    char path[4200] = "", dir[4096] = "", why[1024];
    const char *file = sc->path;
    if (sc->text) { /* libconfig reads files: the text goes through a private temporary one */
        if (exp_anadir(NULL, "scenario", dir, sizeof dir) != 0)
            return api_fail(err, TC_EFAIL, "cannot create a temporary directory");
        snprintf(path, sizeof path, "%s/scenario.cfg", dir);
        FILE *fp = fopen(path, "w");
        int bad = !fp || fputs(sc->text, fp) < 0;
        if (fp) bad |= fclose(fp) != 0;
        if (bad) {
            exp_tmpdir_remove(dir);
            return api_fail(err, TC_EFAIL, "cannot write a temporary file");
        }
        file = path;
    }
    struct scenario *tmp = malloc(sizeof *tmp);
    if (!tmp) {
        if (dir[0]) exp_tmpdir_remove(dir);
        return api_fail(err, TC_ENOMEM, "out of memory");
    }
    int rc = scenario_load(tmp, file, (const char *const *)sc->sets, sc->nsets, why, sizeof why);
    if (dir[0]) exp_tmpdir_remove(dir);
    if (rc != 0) {
        free(tmp);
        if (sc->text) { /* name the string, not the temporary file */
            const char *colon = strstr(why, "scenario.cfg");
            return api_fail(err, TC_EINPUT, "<string>%s", colon ? colon + 12 : why);
        }
        return api_fail(err, TC_EINPUT, "%s", why);
    }
    if (sc->text) {
        snprintf(tmp->file, sizeof tmp->file, "<string>");
        if (!strcmp(tmp->name, "scenario") && !strstr(sc->text, "name"))
            snprintf(tmp->name, sizeof tmp->name, "string");
    }
    sc->sc = *tmp;
    free(tmp);
    api_ok(err);
    return TC_OK;
}

static tc_scenario *make(const char *path, const char *text, tc_error *err)
{
    tc_scenario *sc = calloc(1, sizeof *sc);
    if (sc) {
        sc->path = path ? strdup(path) : NULL;
        sc->text = text ? strdup(text) : NULL;
    }
    if (!sc || (path && !sc->path) || (text && !sc->text)) {
        tc_scenario_free(sc);
        api_fail(err, TC_ENOMEM, "out of memory");
        return NULL;
    }
    if (reload(sc, err) != TC_OK) {
        tc_scenario_free(sc);
        return NULL;
    }
    return sc;
}

tc_scenario *tc_scenario_load(const char *path, tc_error *err)
{
    if (!path) return api_fail(err, TC_EINPUT, "no scenario file given"), NULL;
    return make(path, NULL, err);
}

tc_scenario *tc_scenario_parse(const char *text, tc_error *err)
{
    if (!text) return api_fail(err, TC_EINPUT, "no scenario text given"), NULL;
    return make(NULL, text, err);
}

int tc_scenario_set(tc_scenario *sc, const char *kv, tc_error *err)
{
    if (!sc || !kv) return api_fail(err, TC_EINPUT, "no scenario or override given");
    char **sets = realloc(sc->sets, (size_t)(sc->nsets + 1) * sizeof *sets);
    if (!sets) return api_fail(err, TC_ENOMEM, "out of memory");
    sc->sets = sets;
    if (!(sets[sc->nsets] = strdup(kv))) return api_fail(err, TC_ENOMEM, "out of memory");
    sc->nsets++;
    int rc = reload(sc, err);
    if (rc != TC_OK) free(sets[--sc->nsets]); /* a refused override is forgotten */
    return rc;
}

void tc_scenario_free(tc_scenario *sc)
{
    if (!sc) return;
    for (int i = 0; i < sc->nsets; i++)
        free(sc->sets[i]);
    free(sc->sets);
    free(sc->path);
    free(sc->text);
    free(sc);
}

const char *tc_scenario_name(const tc_scenario *sc)
{
    return sc->sc.name;
}

int tc_scenario_nflows(const tc_scenario *sc)
{
    return sc->sc.nflows;
}

const char *tc_scenario_flow_name(const tc_scenario *sc, int flow)
{
    return flow >= 1 && flow <= sc->sc.nflows ? sc->sc.flows[flow - 1].name : NULL;
}

double tc_scenario_duration(const tc_scenario *sc)
{
    return tc_to_s(sc->sc.duration);
}
