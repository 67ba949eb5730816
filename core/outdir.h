/* outdir.h: atomic output directories and files, and the guard that never replaces what
 * tcpchaos did not provably write (manifests, outdir.c). Below every layer that writes outputs:
 * the CLI, the experiments and the sweeps (chaos/) all use it. */
#ifndef TC_OUTDIR_H
#define TC_OUTDIR_H

#include <stddef.h>
#include <stdio.h>

/* An output directory that appears under its final name only when complete: files are written
 * into DIR.tmp.PID and the directory is renamed to DIR by outdir_commit(). */
struct outdir {
    char final[4096];
    char tmp[4200];
    char why[1200]; /* on failure: the whole message (names the path, says how to proceed) */
    int refused;    /* on failure: 1 when DIR is not ours to replace (exit 2), 0 a failure */
};
/* 0, or -1 with why and refused set. An existing DIR is replaced only when tcpchaos provably
 * wrote all of it (its manifest .tcpchaos lists every entry, see outdir.c); anything else,
 * a symlink included, is refused and never touched. */
int outdir_begin(struct outdir *o, const char *final);
/* Full path of NAME inside the temporary directory (static buffer per call site not kept). */
const char *outdir_path(const struct outdir *o, const char *name, char *buf, size_t len);
/* Writes the manifests, checks DIR again and replaces it; -1 with why/refused on failure. */
int outdir_commit(struct outdir *o);
void outdir_abort(struct outdir *o); /* removes the temporary directory */
/* Removes the temporary directory that process pid left for final (outdir_begin in a worker
 * that died before it could commit or abort). */
void outdir_abort_pid(const char *final, long pid);

/* A single file written atomically: FILE.tmp.PID renamed to FILE on af_close(ok=1). An
 * existing FILE is replaced only when empty or when it starts with `mark` (what tcpchaos
 * writes first; NULL when the format has no such mark); else af_open refuses (why, refused). */
struct afile {
    FILE *fp;
    char final[4096];
    char tmp[4200];
    char why[1200];
    int refused;
};
int af_open(struct afile *f, const char *path, const char *mark);
int af_close(struct afile *f, int ok);

/* 0 when DIR (an existing directory) is provably ours, as outdir_begin decides before
 * replacing it; else -1 with why. */
int outdir_ours(const char *dir, char *why, size_t n);
/* Write DIR/.tcpchaos listing exactly the entries names[0..n) that exist in DIR (files with
 * their sizes, directories, which must carry their own manifests): for a directory tcpchaos
 * fills over time (a sweep) rather than commits at once. 0, or -1. */
int outdir_manifest(const char *dir, const char *const *names, int n);

#endif
