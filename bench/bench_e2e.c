/* bench_e2e.c: the model against the packet level end to end, per loss event, as a user runs
 * them: `tcpchaos run SCENARIO -o DIR -q` and `tcpchaos model SCENARIO -o DIR -q` (process
 * start, scenario load, the run, losses.csv, summary.json, model.json), and the same each
 * followed by `tcpchaos analyze DIR --no-render`. Each command is a child process; its CPU
 * time (user + system, from wait4) is what counts, so a loaded machine slows the figures less
 * than wall time would; the engines alternate and the best of REPEATS is kept.
 *   build/bench_e2e TCPCHAOS [SCENARIO] [REPEATS] [--set KEY=VALUE ...]
 * The --set options go to both commands (model.* ones only matter to the model). */
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

/* CPU seconds of argv as a child, or -1 when it failed. */
static double cpu_of(char **argv)
{
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(127);
        execv(argv[0], argv);
        _exit(127);
    }
    int st;
    struct rusage ru;
    if (wait4(pid, &st, 0, &ru) != pid || !WIFEXITED(st) || WEXITSTATUS(st) != 0) return -1;
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static long losses_of(const char *dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    json_t *s = json_load_file(path, 0, NULL);
    long n = (long)json_integer_value(json_object_get(json_object_get(s, "totals"), "losses"));
    if (!n) n = (long)json_integer_value(json_object_get(s, "losses"));
    json_decref(s);
    return n;
}

struct engine {
    const char *cmd; /* run or model */
    double best, best_an;
    long losses;
};

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_e2e TCPCHAOS [SCENARIO] [REPEATS] [--set KEY=VALUE ...]\n");
        return 2;
    }
    const char *bin = argv[1], *file = argc > 2 ? argv[2] : "scenarios/paper-3tcp.cfg";
    int reps = argc > 3 ? atoi(argv[3]) : 5, nset = argc > 4 ? argc - 4 : 0;
    char tmpl[] = "/tmp/bench_e2e.XXXXXX";
    if (!mkdtemp(tmpl)) return 1;
    char dir[64], rm[128];
    snprintf(dir, sizeof dir, "%s/out", tmpl);
    snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
    struct engine e[2] = {{"run", 1e30, 1e30, 0}, {"model", 1e30, 1e30, 0}};
    for (int r = 0; r < reps; r++)
        for (int k = 0; k < 2; k++) {
            char *av[64] = {(char *)bin, (char *)e[k].cmd, (char *)file, "-o", dir, "-q"};
            int n = 6;
            for (int i = 0; i < nset && n < 62; i++)
                av[n++] = argv[4 + i];
            av[n] = NULL;
            if (system(rm) != 0) return 1;
            double t = cpu_of(av);
            char *an[] = {(char *)bin, "analyze", dir, "--no-render", NULL};
            double ta = t >= 0 ? cpu_of(an) : -1;
            if (t < 0 || ta < 0) {
                fprintf(stderr, "bench_e2e: tcpchaos %s %s failed\n", e[k].cmd, file);
                return 1;
            }
            e[k].losses = losses_of(dir);
            if (t < e[k].best) e[k].best = t;
            if (t + ta < e[k].best_an) e[k].best_an = t + ta;
        }
    if (system(rm) != 0 || rmdir(tmpl) != 0) return 1;
    printf("%s, best CPU time of %d, child processes\n", file, reps);
    for (int k = 0; k < 2; k++)
        printf("  %-6s %7ld losses  %8.2f ms %8.3f us/loss   with analyze %8.2f ms %8.3f us/loss\n",
               e[k].cmd, e[k].losses, 1e3 * e[k].best, 1e6 * e[k].best / (double)e[k].losses,
               1e3 * e[k].best_an, 1e6 * e[k].best_an / (double)e[k].losses);
    double r = (e[0].best / (double)e[0].losses) / (e[1].best / (double)e[1].losses);
    double ra = (e[0].best_an / (double)e[0].losses) / (e[1].best_an / (double)e[1].losses);
    printf("  ratio per loss, end to end: %.1fx; with analyze: %.1fx\n", r, ra);
    return 0;
}
