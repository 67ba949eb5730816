/* scenario_size.c: how much memory a scenario of a given size needs, estimated before anything
 * is allocated, so that a scenario beyond the machine is refused with a message naming the
 * field (exit 2) instead of dying in an allocation or by the OOM killer. The figures are upper
 * estimates of what core/sim.c, net/route.c and the writers allocate per node, link and flow
 * (measured with `tcpchaos run` on dumbbells of 3 to 3,000 flows, docs/scenarios.md "Size"). */
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#include "net/scenario.h"

/* bytes per item; a factor 2 over the structs' sizes covers doubling growth and malloc headers */
#define B_NODE 96.0    /* sc_node + name + parser index */
#define B_LINK 2048.0  /* sc_link, two link directions with their initial rings, events */
#define B_FLOW 4096.0  /* sc_flow, tcp, sink (with its reorder buffer), events, stats, trace */
#define B_PKT 128.0    /* a packet in flight: pool entry + ring entry, data or ACK */
#define B_ROUTE 8.0    /* one router-to-router next hop */
#define B_CONFIG 768.0 /* one expanded group member in the libconfig tree while parsing */

double scenario_estimate(const struct sc_size *z, const char **field)
{
    double routers = (double)z->routers; /* 0: not known yet, checked again after the links */
    double nodes = B_NODE * (double)z->nodes + B_ROUTE * routers * routers;
    double links = (B_LINK + B_CONFIG) * (double)z->links;
    double flows = (B_FLOW + B_CONFIG) * (double)z->flows;
    /* every packet in the network is a data packet in some window or its ACK (window_pkts
     * counts at most WORKING_WINDOW per flow: the working set, not the worst case; the packet
     * pool grows only as packets are in flight, docs/scenarios.md "Size") */
    double pk = 2 * z->window_pkts;
    if (z->queue_pkts < pk) pk = z->queue_pkts + z->window_pkts;
    flows += B_PKT * pk; /* the packets are the flows' */
    const char *f = "flows";
    double top = flows;
    if (nodes > top) top = nodes, f = "nodes";
    if (links > top) top = links, f = "links";
    if (field) *field = f;
    return nodes + links + flows + (1 << 20);
}

double scenario_mem_limit(void)
{
    const char *env = getenv("TCPCHAOS_MEM_LIMIT");
    if (env && *env) return strtod(env, NULL);
    double lim = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    if (lim <= 0) lim = 1e18;
    struct rlimit r;
    if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY && (double)r.rlim_cur < lim)
        lim = (double)r.rlim_cur;
    if (getrlimit(RLIMIT_DATA, &r) == 0 && r.rlim_cur != RLIM_INFINITY && (double)r.rlim_cur < lim)
        lim = (double)r.rlim_cur;
    return lim;
}
