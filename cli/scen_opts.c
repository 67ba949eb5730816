/* scen_opts.c: the shared command line of run and model (scen_opts.h). */
#include "cli/scen_opts.h"

#include <errno.h>
#include <getopt.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"

int scen_opts_parse(struct scen_opts *o, const char *cmd, int argc, char **argv, int with_ns2,
                    void (*usage)(FILE *))
{
    static const struct option opts[] = {{"output", required_argument, 0, 'o'},
                                         {"duration", required_argument, 0, 'd'},
                                         {"set", required_argument, 0, 's'},
                                         {"cwnd", required_argument, 0, 'c'},
                                         {"windows", required_argument, 0, 'w'},
                                         {"ns2-trace", required_argument, 0, 't'},
                                         {"quiet", no_argument, 0, 'q'},
                                         {"help", no_argument, 0, 'h'},
                                         {0, 0, 0, 0}};
    memset(o, 0, sizeof *o);
    o->cmd = cmd;
    optind = 1;
    for (int c; (c = getopt_long(argc, argv, "o:qh", opts, NULL)) != -1;) {
        switch (c) {
        case 'o':
            o->out = optarg;
            break;
        case 'd':
            snprintf(o->durset, sizeof o->durset, "duration=%s", optarg);
            if (o->nsets < SO_MAX_SETS) o->sets[o->nsets++] = o->durset;
            break;
        case 's':
            if (o->nsets == SO_MAX_SETS) {
                fprintf(stderr, "tcpchaos %s: too many --set (max %d)\n", cmd, SO_MAX_SETS);
                return EXIT_BADINPUT;
            }
            o->sets[o->nsets++] = optarg;
            break;
        case 'c':
            o->cwnd = optarg;
            break;
        case 'w':
            o->windows = optarg;
            break;
        case 't':
            if (!with_ns2) {
                usage(stderr);
                return EXIT_BADINPUT;
            }
            o->ns2 = optarg;
            break;
        case 'q':
            o->quiet = 1;
            break;
        case 'h':
            usage(stdout);
            return EXIT_OK;
        default:
            usage(stderr);
            return EXIT_BADINPUT;
        }
    }
    if (optind != argc - 1) {
        usage(stderr);
        return EXIT_BADINPUT;
    }
    o->file = argv[optind];
    return -1;
}

int scen_opts_load(struct scen_opts *o, struct scenario *sc)
{
    char err[1024];
    if (scenario_load(sc, o->file, o->sets, o->nsets, err, sizeof err) != 0) {
        fprintf(stderr, "tcpchaos %s: %s\n", o->cmd, err);
        return EXIT_BADINPUT;
    }
    if (o->cwnd) {
        if (!strcmp(o->cwnd, "every")) {
            sc->cwnd = CWND_EVERY;
        } else if (!strcmp(o->cwnd, "off")) {
            sc->cwnd = CWND_OFF;
        } else if (tc_parse_time(o->cwnd, &sc->cwnd_dt) == 0 && sc->cwnd_dt >= TC_US &&
                   sc->cwnd_dt <= TC_TIME_INPUT_MAX) {
            sc->cwnd = CWND_GRID;
        } else {
            fprintf(stderr,
                    "tcpchaos %s: --cwnd: expected 'every', 'off' or an interval of at least "
                    "1us and at most %g s (the time limit), got '%s'\n",
                    o->cmd, TC_TIME_INPUT_MAX_S, o->cwnd);
            scenario_free(sc);
            return EXIT_BADINPUT;
        }
    }
    if (o->windows && scenario_windows_mode(o->windows, &sc->windows)) {
        fprintf(stderr, "tcpchaos %s: --windows: expected 'auto', 'all' or 'loser', got '%s'\n",
                o->cmd, o->windows);
        scenario_free(sc);
        return EXIT_BADINPUT;
    }
    if (o->ns2) snprintf(sc->ns2_trace, sizeof sc->ns2_trace, "%s", o->ns2);
    return 0;
}

const char *scen_opts_outdir(const struct scen_opts *o, const struct scenario *sc,
                             const char *suffix, char *buf, size_t len)
{
    if (o->out) return o->out;
    if (mkdir("runs", 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "tcpchaos %s: cannot create runs/: %s\n", o->cmd, strerror(errno));
        return NULL;
    }
    snprintf(buf, len, "runs/%s%s", sc->name, suffix);
    return buf;
}
