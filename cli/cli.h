/* cli.h: the tcpchaos command-line tool: one function per subcommand, plus the output helpers
 * every subcommand shares (atomic run directories, progress line). */
#ifndef TC_CLI_H
#define TC_CLI_H

#include <stdio.h>

/* Exit statuses: 0 success, 1 runtime failure, 2 bad input (usage, scenario, data). */
enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_BADINPUT = 2 };

int cmd_run(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_model(int argc, char **argv);
int cmd_export_ns2(int argc, char **argv);
int cmd_import_ns2(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_butterfly(int argc, char **argv);
int cmd_lyapunov(int argc, char **argv);
int cmd_basin(int argc, char **argv);
int cmd_orbit(int argc, char **argv);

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
/* Prints "tcpchaos CMD: why" and returns the exit status (2 refused, 1 failed). */
int outdir_report(const struct outdir *o, const char *cmd);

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

#endif
