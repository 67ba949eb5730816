/* queues.c: the queue disciplines a scenario can name, one line each (net/queue.h). */
#include <string.h>

#include "net/queue.h"

static const struct queue_ops *const queues[] = {
    &droptail_ops,
};

const struct queue_ops *queue_find(const char *name)
{
    for (size_t i = 0; i < sizeof queues / sizeof *queues; i++) {
        const char *n = queues[i]->name; /* "Queue/X": "X" names it too */
        if (!strcmp(name, n) || !strcmp(name, n + strlen("Queue/"))) return queues[i];
    }
    return NULL;
}
