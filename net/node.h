/* node.h: a node: a packet addressed to it goes to its agent (ns-2's port demultiplexer), any
 * other to the next link direction on its route (ns-2's address classifier). */
#ifndef TC_NODE_H
#define TC_NODE_H

#include <stdint.h>

struct sim;

/* Packet pkt arrived at node n (from a link, or from a local agent sending it). */
void node_recv(struct sim *s, int n, int32_t pkt);

#endif
