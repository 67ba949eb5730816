/* agents.c: the agent types, one line each (tcp/agents.h). A new variant is its file in tcp/
 * and a line here. */
#include "tcp/agents.h"

#include <string.h>

#include "tcp/sink.h"
#include "tcp/tcp.h"

static const struct agent_type types[] = {
    {"Agent/TCP/Reno", AGENT_SENDER, &tcp_reno_agent, tcp_agent_init, &tcp_reno},
    {"Agent/TCP", AGENT_SENDER, &tcp_agent, tcp_agent_init, &tcp_tahoe},
    {"Agent/TCP/Newreno", AGENT_SENDER, &tcp_agent, tcp_agent_init, &tcp_newreno},
    {"Agent/TCP/Sack1", AGENT_SENDER, &tcp_sack1_agent, tcp_sack1_init, &tcp_sack1},
    {"Agent/TCPSink", AGENT_RECEIVER, &tcp_sink_agent, sink_agent_init, NULL},
    {"Agent/TCPSink/DelAck", AGENT_RECEIVER, &tcp_delack_agent, delack_agent_init, NULL},
    {"Agent/TCPSink/Sack1", AGENT_RECEIVER, &tcp_sink_agent, sack1_sink_agent_init, NULL},
    {"Agent/TCPSink/Sack1/DelAck", AGENT_RECEIVER, &tcp_delack_agent, sack1_delack_agent_init,
     NULL},
};

const struct agent_type *agent_type_find(const char *name, int role)
{
    for (size_t i = 0; i < sizeof types / sizeof *types; i++)
        if (types[i].role == role && !strcmp(types[i].name, name)) return &types[i];
    return NULL;
}
