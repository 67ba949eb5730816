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
};
/* 0, or -1 with errno: ENOTDIR (DIR is a file), EEXIST (DIR is a non-empty directory that is
 * not an output of ours: it is never replaced), or the mkdir error. */
int outdir_begin(struct outdir *o, const char *final);
/* Full path of NAME inside the temporary directory (static buffer per call site not kept). */
const char *outdir_path(const struct outdir *o, const char *name, char *buf, size_t len);
int outdir_commit(struct outdir *o); /* replaces an existing DIR */
void outdir_abort(struct outdir *o); /* removes the temporary directory */

/* A single file written atomically: FILE.tmp.PID renamed to FILE on af_close(ok=1). */
struct afile {
    FILE *fp;
    char final[4096];
    char tmp[4200];
};
int af_open(struct afile *f, const char *path);
int af_close(struct afile *f, int ok);

#endif
