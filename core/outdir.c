/* outdir.c: atomic output directories and files. A reader never sees a half-written run: the
 * final name appears by rename(2) only after everything inside it was written and closed.
 *
 * Never lose a user's data: an existing DIR is replaced only when tcpchaos provably wrote all
 * of it. Every directory tcpchaos commits carries a manifest, written last:
 *
 *   DIR/.tcpchaos       {"program": "tcpchaos", "version": "0.1.0", "format": 1,
 *                        "entries": {"losses.csv": {"type": "file", "size": 81234},
 *                                    "analysis":   {"type": "dir"}, ...}}
 *   DIR/analysis/.tcpchaos   (each subdirectory has its own)
 *
 * DIR is ours when its manifest parses, every entry in it is listed with the same type (and,
 * for files, the same size: a file the user edited is theirs now), there is no symlink, and
 * every subdirectory is ours in turn. A subdirectory the manifest does not list is accepted
 * when it is itself ours (`analyze DIR` adds DIR/analysis/ to a finished run). */
#define _XOPEN_SOURCE 700
#include "core/outdir.h"

#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <jansson.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/sigclean.h"
#include "version.h"

#define MANIFEST ".tcpchaos"
#define HOWTO "choose a new name, or remove it by hand"

static int rm_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

static void rm_tree(const char *path)
{
    nftw(path, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

static int say(char *why, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, n, fmt, ap);
    va_end(ap);
    return -1;
}

/* 0 when directory DIR (already lstat'ed as a directory) is provably ours; else -1 and why. */
static int tree_ours(const char *dir, char *why, size_t n, int depth)
{
    char path[4200];
    if (depth > 8) return say(why, n, "%s: nested too deeply to be a tcpchaos output", dir);
    snprintf(path, sizeof path, "%s/" MANIFEST, dir);
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return say(why, n, "%s exists and is not a tcpchaos output directory (no %s manifest)", dir,
                   MANIFEST);
    json_t *m = json_load_file(path, 0, NULL);
    json_t *ents = json_object_get(m, "entries");
    const char *prog = json_string_value(json_object_get(m, "program"));
    if (!prog || strcmp(prog, "tcpchaos") || !json_is_object(ents)) {
        json_decref(m);
        return say(why, n, "%s: %s is not a tcpchaos manifest", dir, path);
    }
    DIR *d = opendir(dir);
    int rc = d ? 0 : say(why, n, "%s: %s", dir, strerror(errno));
    for (struct dirent *e; rc == 0 && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || !strcmp(e->d_name, MANIFEST))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (lstat(path, &st) != 0) {
            rc = say(why, n, "%s: %s", path, strerror(errno));
            break;
        }
        json_t *ent = json_object_get(ents, e->d_name);
        const char *type = json_string_value(json_object_get(ent, "type"));
        if (S_ISDIR(st.st_mode)) {
            if (ent && (!type || strcmp(type, "dir")))
                rc = say(why, n, "%s is a directory where tcpchaos wrote a file", path);
            else
                rc = tree_ours(path, why, n, depth + 1);
        } else if (S_ISLNK(st.st_mode)) {
            rc = say(why, n, "%s is a symbolic link, which tcpchaos never writes", path);
        } else if (!ent) {
            rc = say(why, n, "%s was not written by tcpchaos", path);
        } else if (!S_ISREG(st.st_mode) || !type || strcmp(type, "file")) {
            rc = say(why, n, "%s is not the file tcpchaos wrote", path);
        } else if (json_integer_value(json_object_get(ent, "size")) != (json_int_t)st.st_size) {
            rc = say(why, n, "%s was changed after tcpchaos wrote it", path);
        }
    }
    if (d) closedir(d);
    json_decref(m);
    return rc;
}

/* May DIR be replaced? 0 if it is absent, an empty directory, or provably ours; else -1 with
 * why and *refused = 1 (a refusal, not a failure). */
static int replaceable(const char *dir, char *why, size_t n, int *refused)
{
    struct stat st;
    *refused = 0;
    if (lstat(dir, &st) != 0)
        return errno == ENOENT ? 0 : say(why, n, "%s: %s", dir, strerror(errno));
    *refused = 1;
    if (S_ISLNK(st.st_mode))
        return say(why, n, "%s is a symbolic link; not replacing it (" HOWTO ")", dir);
    if (!S_ISDIR(st.st_mode))
        return say(why, n, "%s exists and is not a directory; not replacing it (" HOWTO ")", dir);
    DIR *d = opendir(dir);
    if (!d) {
        *refused = 0;
        return say(why, n, "%s: %s", dir, strerror(errno));
    }
    int entries = 0;
    for (struct dirent *e; (e = readdir(d));)
        entries += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    if (!entries) {
        *refused = 0;
        return 0;
    }
    char inner[1024];
    if (tree_ours(dir, inner, sizeof inner, 0) == 0) {
        *refused = 0;
        return 0;
    }
    return say(why, n, "%s; not replacing it (" HOWTO ")", inner);
}

/* Write DIR's manifest (and, first, its subdirectories'): the proof that tcpchaos wrote it. */
static int mark_tree(const char *dir, int depth)
{
    DIR *d = opendir(dir);
    if (!d || depth > 8) {
        if (d) closedir(d);
        return -1;
    }
    json_t *ents = json_object();
    char path[4200];
    int rc = ents ? 0 : -1;
    for (struct dirent *e; rc == 0 && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || !strcmp(e->d_name, MANIFEST))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct stat st;
        if (lstat(path, &st) != 0) {
            rc = -1;
        } else if (S_ISDIR(st.st_mode)) {
            rc = mark_tree(path, depth + 1);
            if (rc == 0)
                rc = json_object_set_new(ents, e->d_name, json_pack("{s:s}", "type", "dir"));
        } else if (S_ISREG(st.st_mode)) {
            rc = json_object_set_new(
                ents, e->d_name,
                json_pack("{s:s,s:I}", "type", "file", "size", (json_int_t)st.st_size));
        }
    }
    closedir(d);
    json_t *m = rc == 0 ? json_pack("{s:s,s:s,s:i,s:O}", "program", "tcpchaos", "version",
                                    TCPCHAOS_VERSION, "format", 1, "entries", ents)
                        : NULL;
    json_decref(ents);
    snprintf(path, sizeof path, "%s/" MANIFEST, dir);
    rc = m && json_dump_file(m, path, JSON_INDENT(1) | JSON_SORT_KEYS) == 0 ? 0 : -1;
    json_decref(m);
    return rc;
}

int outdir_begin(struct outdir *o, const char *final)
{
    size_t n = strlen(final);
    o->why[0] = '\0';
    o->refused = 0;
    while (n > 1 && final[n - 1] == '/')
        n--;
    if (n + 32 >= sizeof o->final)
        return say(o->why, sizeof o->why, "%.64s...: name too long", final);
    memcpy(o->final, final, n);
    o->final[n] = '\0';
    if (replaceable(o->final, o->why, sizeof o->why, &o->refused) != 0) return -1;
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", o->final, (long)getpid());
    sigclean_hold(); /* a signal between mkdir and tracking would leave the directory */
    int made = mkdir(o->tmp, 0777);
    int e = errno;
    if (made == 0) sigclean_track(o->tmp);
    sigclean_release();
    if (made != 0) {
        o->refused = e == EEXIST;
        return say(o->why, sizeof o->why, "cannot create %s: %s%s", o->tmp, strerror(e),
                   o->refused ? " (" HOWTO ")" : "");
    }
    return 0;
}

const char *outdir_path(const struct outdir *o, const char *name, char *buf, size_t len)
{
    snprintf(buf, len, "%s/%s", o->tmp, name);
    return buf;
}

int outdir_commit(struct outdir *o)
{
    errno = 0;
    if (mark_tree(o->tmp, 0) != 0)
        return say(o->why, sizeof o->why, "cannot write the manifest in %s: %s", o->tmp,
                   errno ? strerror(errno) : "out of memory");
    /* Check again: the user may have put something into DIR while we ran. */
    if (replaceable(o->final, o->why, sizeof o->why, &o->refused) != 0) return -1;
    /* Signals wait (core/sigclean.h) while the earlier output is moved aside, the new one takes
     * its name and the earlier one is removed: a signal finds one finished output, never none
     * and never a DIR.old.PID. */
    sigclean_hold();
    struct stat st;
    char old[4300] = "";
    if (lstat(o->final, &st) == 0) {
        snprintf(old, sizeof old, "%s.old.%ld", o->final, (long)getpid());
        if (lstat(old, &st) == 0 || rename(o->final, old) != 0) {
            sigclean_release();
            return say(o->why, sizeof o->why, "cannot move %s aside to %s", o->final, old);
        }
    }
    if (rename(o->tmp, o->final) != 0) {
        int e = errno;
        if (old[0]) rename(old, o->final); /* the earlier output back */
        sigclean_release();
        return say(o->why, sizeof o->why, "cannot rename %s to %s: %s", o->tmp, o->final,
                   strerror(e));
    }
    if (old[0]) rm_tree(old);
    sigclean_untrack(o->tmp);
    sigclean_done(o->final);
    sigclean_release();
    return 0;
}

void outdir_abort(struct outdir *o)
{
    rm_tree(o->tmp);
    sigclean_untrack(o->tmp);
}

void outdir_abort_pid(const char *final, long pid)
{
    char tmp[4200];
    size_t n = strlen(final);
    while (n > 1 && final[n - 1] == '/') /* as outdir_begin names it */
        n--;
    snprintf(tmp, sizeof tmp, "%.*s.tmp.%ld", (int)n, final, pid);
    rm_tree(tmp);
}

/* A single file: replaceable when absent, empty, or starting with `mark` (NULL: never). */
int af_open(struct afile *f, const char *path, const char *mark)
{
    f->fp = NULL;
    f->why[0] = '\0';
    f->refused = 0;
    snprintf(f->final, sizeof f->final, "%s", path);
    snprintf(f->tmp, sizeof f->tmp, "%s.tmp.%ld", path, (long)getpid());
    struct stat st;
    if (lstat(path, &st) == 0) {
        f->refused = 1;
        if (!S_ISREG(st.st_mode))
            return say(f->why, sizeof f->why,
                       "%s exists and is not a regular file; not replacing it (" HOWTO ")", path);
        char head[256] = "";
        size_t len = mark ? strlen(mark) : 0;
        FILE *in = st.st_size ? fopen(path, "r") : NULL;
        size_t got = in ? fread(head, 1, len < sizeof head ? len : sizeof head - 1, in) : 0;
        if (in) fclose(in);
        if (st.st_size && !(mark && got == len && !memcmp(head, mark, len)))
            return say(f->why, sizeof f->why,
                       "%s exists and tcpchaos cannot prove it wrote it; not replacing it (" HOWTO
                       ")",
                       path);
        f->refused = 0;
    }
    sigclean_hold();
    f->fp = fopen(f->tmp, "wx");
    int e = errno;
    if (f->fp) sigclean_track(f->tmp);
    sigclean_release();
    if (!f->fp) return say(f->why, sizeof f->why, "cannot write %s: %s", f->tmp, strerror(e));
    return 0;
}

int af_close(struct afile *f, int ok)
{
    if (!f->fp) return -1;
    int err = ferror(f->fp);
    if (fclose(f->fp) != 0) err = 1;
    f->fp = NULL;
    if (!ok || err) {
        int e = errno;
        remove(f->tmp);
        sigclean_untrack(f->tmp);
        errno = e; /* the write's error, for the caller's message */
        return -1;
    }
    sigclean_hold();
    int rc = rename(f->tmp, f->final);
    if (rc == 0)
        sigclean_done(f->final);
    else
        remove(f->tmp);
    sigclean_untrack(f->tmp);
    sigclean_release();
    return rc;
}

int outdir_ours(const char *dir, char *why, size_t n)
{
    return tree_ours(dir, why, n, 0);
}

int outdir_manifest(const char *dir, const char *const *names, int n)
{
    json_t *ents = json_object();
    char path[4200];
    int rc = ents ? 0 : -1;
    for (int i = 0; i < n && rc == 0; i++) {
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        if (lstat(path, &st) != 0) continue;
        if (S_ISDIR(st.st_mode))
            rc = json_object_set_new(ents, names[i], json_pack("{s:s}", "type", "dir"));
        else if (S_ISREG(st.st_mode))
            rc = json_object_set_new(
                ents, names[i],
                json_pack("{s:s,s:I}", "type", "file", "size", (json_int_t)st.st_size));
    }
    json_t *m = rc == 0 ? json_pack("{s:s,s:s,s:i,s:O}", "program", "tcpchaos", "version",
                                    TCPCHAOS_VERSION, "format", 1, "entries", ents)
                        : NULL;
    json_decref(ents);
    snprintf(path, sizeof path, "%s/" MANIFEST, dir);
    char tmp[4300];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    rc = m && json_dump_file(m, tmp, JSON_INDENT(1) | JSON_SORT_KEYS) == 0 ? 0 : -1;
    json_decref(m);
    if (rc == 0 && rename(tmp, path) != 0) rc = -1;
    if (rc) remove(tmp);
    return rc;
}
