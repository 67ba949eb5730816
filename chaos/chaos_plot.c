/* chaos_plot.c: gnuplot scripts beside their CSV data, rendered to PNG and SVG, the same way
 * `tcpchaos analyze` does it ($TCPCHAOS_GNUPLOT overrides the program). */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "chaos/chaos.h"

FILE *chaos_gp_begin(const char *dir, const char *name, const char *what)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.gp", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) return NULL;
    fprintf(fp, "# %s.gp: %s\n# Regenerate in this directory: gnuplot %s.gp\n", name, what, name);
    fprintf(fp, "set datafile separator \",\"\nset datafile missing \"nan\"\n");
    fprintf(fp,
            "do for [fmt in \"png svg\"] {\n"
            "if (fmt eq \"png\") { set terminal pngcairo size 900,675 noenhanced font "
            "\"sans,11\" } else { set terminal svg size 900,675 noenhanced font \"sans,11\" }\n"
            "set output \"%s.\".fmt\n",
            name);
    return fp;
}

int chaos_gp_end(FILE *fp)
{
    fprintf(fp, "unset output\n}\n");
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

static int run_gnuplot(const char *prog, const char *dir, const char *script)
{
    pid_t pid = fork();
    if (pid < 0) return 127;
    if (pid == 0) {
        int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, 1);
            dup2(null, 2);
        }
        if (chdir(dir) != 0) _exit(126);
        execlp(prog, prog, script, (char *)NULL);
        _exit(127);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR) return 127;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

int chaos_gp_render(const char *dir, const char *const *names, char *notice, size_t len)
{
    const char *prog = getenv("TCPCHAOS_GNUPLOT");
    if (!prog || !*prog) prog = "gnuplot";
    for (int i = 0; names[i]; i++) {
        char script[256];
        snprintf(script, sizeof script, "%s.gp", names[i]);
        int st = run_gnuplot(prog, dir, script);
        if (st == 127) {
            snprintf(notice, len,
                     "%s not found: data and gnuplot scripts written, figures not rendered", prog);
            return 0;
        }
        if (st != 0) {
            snprintf(notice, len, "%s failed on %s (status %d): figures incomplete", prog, script,
                     st);
            return 0;
        }
    }
    notice[0] = '\0';
    return 1;
}
