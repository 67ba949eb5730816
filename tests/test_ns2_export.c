/* test_ns2_export.c: the ns-2 script exporter on a hand-built paper-3tcp scenario. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/rng_lcg.h"
#include "ns2/export.h"

/* ns-2.35 Agent/TCP defaults, as `Agent/TCP set X` prints them (tcp_params_ns2_defaults lives
 * in net/scenario.c; this test keeps its own copy so it checks the exporter alone). */
static void defaults(struct tcp_params *p)
{
    memset(p, 0, sizeof *p);
    p->packetSize_ = 1000, p->window_ = 20, p->windowInit_ = 2, p->windowInitOption_ = 1;
    p->syn_ = 1, p->delay_growth_ = 1, p->tcpTick_ = 0.01, p->minrto_ = 0.2, p->maxrto_ = 60;
    p->rtxcur_init_ = 3.0, p->srtt_init_ = 0, p->rttvar_init_ = 12, p->T_SRTT_BITS = 3;
    p->T_RTTVAR_BITS = 2, p->rttvar_exp_ = 2, p->numdupacks_ = 3, p->bugFix_ = 1;
    p->bugfix_ss_ = 1, p->precisionReduce_ = 1, p->rfc2988_ = 1, p->singledup_ = 1;
    p->exitFastRetrans_ = 1, p->decrease_num_ = 0.5, p->increase_num_ = 1.0;
    p->windowOption_ = 1, p->restart_bugfix_ = 1, p->slow_start_restart_ = 1;
    p->tcpip_base_hdr_size_ = 40, p->useHeaders_ = 1, p->timerfix_ = 1;
    p->aggressive_maxburst_ = 1, p->boot_time_ = -1;
    p->exitedState_ = 1, p->newtimerMaxseq_ = 1;
}

static struct scenario *paper3(void)
{
    struct scenario *sc = calloc(1, sizeof *sc);
    static struct sc_node nodes[5];
    static struct sc_link links[4];
    static struct sc_flow flows[3];
    sc->nodes = nodes, sc->links = links, sc->flows = flows;
    snprintf(sc->file, sizeof sc->file, "scenarios/paper-3tcp.cfg");
    snprintf(sc->name, sizeof sc->name, "paper-3tcp");
    sc->duration = 20000 * TC_S, sc->seed = 1;
    static char names[5][4] = {"r0", "r1", "d1", "d2", "d3"};
    sc->nnodes = 5;
    for (int i = 0; i < 5; i++)
        sc->nodes[i].name = names[i];
    sc->nlinks = 4;
    for (int i = 0; i < 4; i++) {
        struct sc_link *l = &sc->links[i];
        l->a = i == 0 ? 0 : 1, l->b = i + 1, l->cost = 1, l->line = 20 + i;
        for (int d = 0; d < 2; d++) {
            l->rate_bps[d] = i == 0 ? 1000000 : 10000000;
            l->delay[d] = i == 0 ? 200 * TC_MS : (25 + 25 * i) * TC_MS;
            l->limit[d] = i == 0 && d == 0 ? 100 : 50;
            queue_conf_defaults(&l->queue[d], &droptail_ops);
        }
    }
    sc->nflows = 3;
    for (int k = 0; k < 3; k++) {
        struct sc_flow *f = &sc->flows[k];
        static char fnames[3][8];
        snprintf(fnames[k], sizeof fnames[k], "tcp%d", k + 1);
        f->name = fnames[k];
        f->src = 0, f->dst = 2 + k, f->start = k * 10 * TC_MS, f->stop = -1, f->line = 40 + k;
        defaults(&f->tcp);
        f->tcp.packetSize_ = 512, f->tcp.window_ = 100000, f->tcp.precisionReduce_ = 0;
        f->sink_packetSize_ = 40;
    }
    return sc;
}

static char *export_text(const struct scenario *sc, int cwnd)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    struct ns2_export_opts o = {"out.tr", cwnd, NULL};
    assert_int_equal(ns2_export_write(sc, &o, fp), 0);
    fclose(fp);
    return buf;
}

static void test_paper3_script(void **st)
{
    (void)st;
    struct scenario *sc = paper3();
    char err[256] = "";
    assert_int_equal(ns2_export_check(sc, err, sizeof err), 0);
    char *s = export_text(sc, 0);
    assert_non_null(strstr(s, "$ns simplex-link $n(0) $n(1) 1000000 0.2 DropTail\n"));
    assert_non_null(strstr(s, "$ns queue-limit $n(0) $n(1) 100\n"));
    assert_non_null(strstr(s, "$ns queue-limit $n(1) $n(0) 50\n"));
    assert_non_null(strstr(s, "$ns simplex-link $n(1) $n(4) 10000000 0.1 DropTail\n"));
    assert_non_null(strstr(s, "$tcp(2) set fid_ 2\n"));
    assert_non_null(strstr(s, "$tcp(3) set packetSize_ 512\n"));
    assert_non_null(strstr(s, "$tcp(1) set precisionReduce_ false\n"));
    assert_non_null(strstr(s, "$tcp(1) set window_ 100000\n"));
    assert_non_null(strstr(s, "$ns at 0.01 \"$ftp(2) start\"\n"));
    assert_non_null(strstr(s, "$ns at 20000 \"finish\"\n"));
    assert_null(strstr(s, "$defaultRNG seed")); /* seed 1 is ns-2's own */
    assert_null(strstr(s, "trace cwnd_"));
    assert_null(strstr(s, "stop\""));
    free(s);
    s = export_text(sc, 1);
    assert_non_null(strstr(s, "$tcp(3) trace cwnd_\n"));
    free(s);
    sc->seed = 7;
    s = export_text(sc, 0);
    assert_non_null(strstr(s, "$defaultRNG seed 7\n"));
    free(s);
    free(sc);
}

static void test_refusals(void **st)
{
    (void)st;
    struct scenario *sc = paper3();
    char err[256] = "";
    sc->flows[1].tcp.boot_time_ = 0.003;
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "boot_time_"));
    assert_non_null(strstr(err, "tcp2"));
    sc->flows[1].tcp.boot_time_ = -1;
    sc->flows[2].tcp.exitedState_ = 0; /* ns-2.1b5 logic: no ns-2.35 parameter */
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "exitedState_"));
    sc->flows[2].tcp.exitedState_ = 1;
    sc->flows[2].sink_MWS_ = 1024;
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "sink_MWS_"));
    sc->flows[2].sink_MWS_ = 0;
    sc->rng = RNG_LCG16807;
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "LCG16807"));
    sc->rng = RNG_MRG32K3A;
    sc->seed = 0;
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "seed"));
    sc->seed = 1;
    sc->links[2].a = 1, sc->links[2].b = 2; /* a second r1-d1 link */
    assert_int_equal(ns2_export_check(sc, err, sizeof err), -1);
    assert_non_null(strstr(err, "second link"));
    free(sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper3_script),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
