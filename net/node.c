/* node.c: forwarding at a node (node.h). A data packet is for its flow's receiver, an ACK for
 * its sender (core/agent.h: agent_of). */
#include "net/node.h"

#include "core/sim.h"
#include "net/link.h"
#include "net/route.h"

void node_recv(struct sim *s, int n, int32_t pkt)
{
    const struct packet *p = &s->pool.pk[pkt];
    if (p->dst == n) {
        sim_agent_recv(s, agent_of(p->flow, p->type == PKT_DATA ? AGENT_RECEIVER : AGENT_SENDER),
                       pkt);
        return;
    }
    link_accept(s, route_next(s->route, n, p->dst), pkt);
}
