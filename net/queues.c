/* queues.c: the queue disciplines a scenario can name, one line each (net/queue.h). */
#include <string.h>

#include "net/queue.h"

static const struct queue_ops *const queues[] = {
    &droptail_ops,
    &red_ops,
};

void queue_conf_defaults(struct queue_conf *c, const struct queue_ops *ops)
{
    memset(c, 0, sizeof *c);
    c->ops = ops;
    if (ops->defaults) ops->defaults(c);
}

const struct queue_ops *queue_find(const char *name)
{
    for (size_t i = 0; i < sizeof queues / sizeof *queues; i++) {
        const char *n = queues[i]->name; /* "Queue/X": "X" names it too */
        if (!strcmp(name, n) || !strcmp(name, n + strlen("Queue/"))) return queues[i];
    }
    return NULL;
}

const struct queue_ops *queue_find_group(const char *group)
{
    for (size_t i = 0; i < sizeof queues / sizeof *queues; i++)
        if (queues[i]->group && !strcmp(group, queues[i]->group)) return queues[i];
    return NULL;
}
