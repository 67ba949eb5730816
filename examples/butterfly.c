/* butterfly.c: the butterfly effect through the public API (include/tcpchaos.h): run the
 * paper's three flows to t = 120 s, clone the simulation, add 0.01 packets to the twin's
 * windows, follow both to 200 s and print where their loss streams part.
 *
 *   cc butterfly.c $(pkg-config --cflags --libs tcpchaos) -o butterfly
 *   ./butterfly scenarios/paper-3tcp.cfg */
#include <stdio.h>
#include <stdlib.h>
#include <tcpchaos.h>

int main(int argc, char **argv)
{
    tc_error e;
    tc_scenario *sc = tc_scenario_load(argc > 1 ? argv[1] : "scenarios/paper-3tcp.cfg", &e);
    if (!sc) {
        fprintf(stderr, "butterfly: %s\n", e.message);
        return 2;
    }
    tc_sim *ref = tc_sim_new(sc, TC_PACKET, &e);
    if (!ref) {
        fprintf(stderr, "butterfly: %s\n", e.message);
        return 1;
    }
    tc_sim_run(ref, 120);
    tc_sim *twin = tc_sim_clone(ref, &e);
    double dw[64];
    for (int f = 0; f < tc_sim_nflows(ref); f++)
        dw[f] = 0.01;
    tc_sim_perturb(twin, dw);
    tc_sim_run(ref, 200);
    tc_sim_run(twin, 200);
    size_t n =
        tc_sim_nlosses(ref) < tc_sim_nlosses(twin) ? tc_sim_nlosses(ref) : tc_sim_nlosses(twin);
    size_t first = n;
    for (size_t i = 0; i < n && first == n; i++) {
        double ta, tb;
        int fa, fb;
        tc_sim_losses(ref, i, 1, &ta, &fa, NULL, NULL);
        tc_sim_losses(twin, i, 1, &tb, &fb, NULL, NULL);
        if (ta != tb || fa != fb) first = i;
    }
    printf("%s: %zu and %zu losses; first differing loss event #%zu\n", tc_scenario_name(sc),
           tc_sim_nlosses(ref), tc_sim_nlosses(twin), first + 1);
    tc_sim_free(twin);
    tc_sim_free(ref);
    tc_scenario_free(sc);
    return 0;
}
