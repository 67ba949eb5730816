/* sweep_plot.c: the sweep's figures (docs/sweeps.md). */
#include <stdio.h>

#include "chaos/sweep.h"

int sw_plot(const struct sw_plan *p, const char *dir, int render, char *notice, size_t len)
{
    (void)p;
    (void)dir;
    (void)render;
    if (len) notice[0] = '\0';
    return 0;
}
