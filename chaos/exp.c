/* exp.c: the pieces the experiments share (exp.h). */
#define _XOPEN_SOURCE 700 /* nftw */
#include "chaos/exp.h"

#include <errno.h>
#include <ftw.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/sym.h"
#include "chaos/workers.h"
#include "core/jstr.h"
#include "engine/trace.h"
#include "version.h"

int exp_cancelled(const struct exp_ctl *ctl)
{
    return ctl && ctl->cancel && ctl->cancel(ctl->ctx);
}

void exp_progress(const struct exp_ctl *ctl, size_t done, size_t total)
{
    if (ctl && ctl->progress) ctl->progress(ctl->ctx, done, total);
}

void exp_pool_opts(const struct exp_ctl *ctl, const char *label, struct wp_opts *wo)
{
    memset(wo, 0, sizeof *wo);
    wo->label = label;
    if (!ctl) return;
    wo->workers = ctl->workers;
    wo->progress = ctl->bar;
    wo->signals = ctl->signals;
    wo->on_progress = ctl->progress;
    wo->cancel = ctl->cancel;
    wo->cb_ctx = ctl->ctx;
}

int exp_engine(const struct exp_ctl *ctl, const struct scenario *sc, struct chaos_engine *e,
               char *err, size_t len)
{
    char why[1024];
    int rc = chaos_eng_open(e, sc, ctl && ctl->model, why, sizeof why);
    if (rc == 0) return EXP_OK;
    snprintf(err, len, "%s: %s", sc->name, why);
    return rc == -1 ? EXP_BADINPUT : EXP_FAIL;
}

int exp_check_bases(const struct scenario *sc, long bases, tc_time skip, tc_time spacing, char *err,
                    size_t len)
{
    if ((bases > 1 && spacing > (INT64_MAX - skip) / (bases - 1)) ||
        skip + (tc_time)(bases - 1) * spacing >= sc->duration) {
        double last = tc_to_s(skip) + (double)(bases - 1) * tc_to_s(spacing);
        snprintf(err, len,
                 "the last base point (%g s = --skip + (--bases - 1) * --spacing) is not before "
                 "the end of the run (%g s)",
                 last, tc_to_s(sc->duration));
        return EXP_BADINPUT;
    }
    return EXP_OK;
}

int exp_reference(const struct exp_ctl *ctl, const struct scenario *sc, tc_time skip,
                  tc_time spacing, long nbases, struct chaos_rec *rec, struct chaos_engine *bases,
                  const char **engine, char *err, size_t len)
{
    struct chaos_engine ref;
    int rc = exp_engine(ctl, sc, &ref, err, len);
    if (rc) return rc;
    *engine = ref.ops->name;
    ref.ops->attach(&ref, rec);
    long nb = 0;
    for (; nb < nbases; nb++) {
        ref.ops->run(&ref, skip + (tc_time)nb * spacing);
        if (ref.ops->clone(&bases[nb], &ref) != 0) break;
    }
    ref.ops->run(&ref, sc->duration);
    ref.ops->free(&ref);
    if (nb == nbases && !rec->oom) return EXP_OK;
    for (long i = 0; i < nb; i++)
        bases[i].ops->free(&bases[i]);
    snprintf(err, len, "out of memory");
    return EXP_FAIL;
}

int exp_entropies(const struct scenario *sc, const struct chaos_rec *rec, tc_time skip,
                  const char *anadir, int render, struct chaos_entropies *ent, char *err,
                  size_t len)
{
    size_t first = 0;
    while (first < rec->n && rec->t[first] < skip)
        first++;
    char dir[4200], why[512] = "";
    int rc = exp_anadir(anadir, "analysis", dir, sizeof dir);
    if (rc == 0)
        rc = chaos_entropies(rec, first, rec->n, sc->name, dir, render, ent, why, sizeof why);
    else
        snprintf(why, sizeof why, "cannot create a directory for it");
    if (!anadir) exp_tmpdir_remove(dir);
    if (rc == 0) return EXP_OK;
    snprintf(err, len, "analysis: %s", why);
    return EXP_FAIL;
}

int exp_write_losses(const char *path, const struct scenario *sc, const struct chaos_rec *r,
                     size_t from, size_t to)
{
    FILE *fp = fopen(path, "w");
    if (!fp) return -1;
    struct tracer tr = {.sc = sc, .losses = fp};
    trace_headers(&tr);
    for (size_t i = from; i < to && i < r->n; i++) {
        int d = r->dir[i];
        const struct sc_link *l = &sc->links[d / 2];
        int a = d % 2 ? l->b : l->a, b = d % 2 ? l->a : l->b;
        trace_loss(&tr, r->t[i], r->flow[i], r->seqno[i], sc->nodes[a].name, sc->nodes[b].name,
                   r->w + i * (size_t)r->nflows);
    }
    int bad = tr.failed || ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

json_t *exp_json_head(const char *command, const char *engine, const struct scenario *sc)
{
    char hash[32];
    snprintf(hash, sizeof hash, "fnv1a64:%016llx", (unsigned long long)sc->hash);
    json_t *root = json_object();
    json_object_set_new(root, "program", json_string("tcpchaos"));
    json_object_set_new(root, "version", json_string(TCPCHAOS_VERSION));
    json_object_set_new(root, "command", json_string(command));
    if (engine) json_object_set_new(root, "engine", json_string(engine));
    json_object_set_new(root, "scenario",
                        json_pack("{s:o, s:s}", "name", tc_jstr(sc->name), "hash", hash));
    return root;
}

json_t *exp_jreal(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

json_t *exp_jfigures(int rendered, const char *notice)
{
    return json_pack("{s:b, s:s}", "rendered", rendered, "notice", rendered ? "" : notice);
}

json_t *exp_jK1(const struct chaos_entropies *ent)
{
    return json_pack(
        "{s:o, s:o, s:[i, i], s:I, s:s}", "K1", exp_jreal(ent->ok[1] ? ent->K[1] : NAN), "se",
        exp_jreal(ent->ok[1] ? ent->se[1] : NAN), "fit_n", ent->lo[1], ent->hi[1], "symbols",
        (json_int_t)ent->symbols, "from", "reference, losses after --skip (analysis/)");
}

int exp_close(FILE *fp)
{
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

int exp_json_write(const char *path, json_t *root)
{
    if (!root) return -1;
    /* a name that is not valid UTF-8 makes json_string fail: the object then lacks keys, and
     * a missing key is worse than a refused write */
    int rc =
        json_dump_file(root, path, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(root);
    return rc == 0 ? 0 : -1;
}

int exp_render(const char *dir, const char *const *names, int render, char *notice, size_t len)
{
    if (!render) {
        snprintf(notice, len, "figures not rendered (--no-render)");
        return 0;
    }
    notice[0] = 0;
    return chaos_gp_render(dir, names, notice, len);
}

int exp_anadir(const char *dir, const char *sub, char *buf, size_t len)
{
    if (dir) {
        snprintf(buf, len, "%s/%s", dir, sub);
        return mkdir(buf, 0777) == 0 || errno == EEXIST ? 0 : -1;
    }
    const char *t = getenv("TMPDIR");
    snprintf(buf, len, "%s/tcpchaos-%s.XXXXXX", t && *t ? t : "/tmp", sub);
    return mkdtemp(buf) ? 0 : -1;
}

static int rm_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)flag, (void)ftw;
    return remove(path);
}

void exp_tmpdir_remove(const char *path)
{
    nftw(path, rm_one, 16, FTW_DEPTH | FTW_PHYS);
}
