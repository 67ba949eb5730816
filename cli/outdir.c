/* outdir.c: atomic output directories and files. A reader never sees a half-written run: the
 * final name appears by rename(2) only after everything inside it was written and closed. */
#define _XOPEN_SOURCE 700
#include "cli/cli.h"

#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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

/* May DIR be replaced? Only if it is absent, empty, or an earlier output of ours. */
static int replaceable(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) != 0) return errno == ENOENT ? 0 : -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    char path[4200];
    static const char *const marks[] = {"summary.json",
                                        "analysis.json",
                                        "butterfly.json",
                                        "basin.json",
                                        "lyapunov.json",
                                        "orbit.json",
                                        NULL};
    for (const char *const *m = marks; *m; m++) {
        snprintf(path, sizeof path, "%s/%s", dir, *m);
        if (access(path, F_OK) == 0) return 0;
    }
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    closedir(d);
    if (n) {
        errno = EEXIST; /* someone else's directory: never delete it */
        return -1;
    }
    return 0;
}

int outdir_begin(struct outdir *o, const char *final)
{
    size_t n = strlen(final);
    while (n > 1 && final[n - 1] == '/')
        n--;
    if (n + 32 >= sizeof o->final) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(o->final, final, n);
    o->final[n] = '\0';
    if (replaceable(o->final) != 0) return -1;
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", o->final, (long)getpid());
    rm_tree(o->tmp);
    return mkdir(o->tmp, 0777);
}

const char *outdir_path(const struct outdir *o, const char *name, char *buf, size_t len)
{
    snprintf(buf, len, "%s/%s", o->tmp, name);
    return buf;
}

int outdir_commit(struct outdir *o)
{
    struct stat st;
    if (stat(o->final, &st) == 0) {
        char old[4200];
        snprintf(old, sizeof old, "%s.old.%ld", o->final, (long)getpid());
        if (rename(o->final, old) != 0) return -1;
        rm_tree(old);
    }
    return rename(o->tmp, o->final);
}

void outdir_abort(struct outdir *o)
{
    rm_tree(o->tmp);
}

int af_open(struct afile *f, const char *path)
{
    snprintf(f->final, sizeof f->final, "%s", path);
    snprintf(f->tmp, sizeof f->tmp, "%s.tmp.%ld", path, (long)getpid());
    f->fp = fopen(f->tmp, "w");
    return f->fp ? 0 : -1;
}

int af_close(struct afile *f, int ok)
{
    if (!f->fp) return -1;
    int err = ferror(f->fp);
    if (fclose(f->fp) != 0) err = 1;
    f->fp = NULL;
    if (!ok || err) {
        remove(f->tmp);
        return -1;
    }
    return rename(f->tmp, f->final);
}
