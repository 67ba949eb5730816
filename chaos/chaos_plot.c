/* chaos_plot.c: gnuplot scripts beside their CSV data, rendered to PNG and SVG, the same way
 * `tcpchaos analyze` does it ($TCPCHAOS_GNUPLOT overrides the program). */
#include <stdlib.h>
#include <string.h>

#include "analysis/ana.h"
#include "chaos/chaos.h"

FILE *chaos_gp_begin(const char *dir, const char *name, const char *what)
{
    return ana_gp_begin(dir, name, what);
}

int chaos_gp_end(FILE *fp)
{
    return ana_gp_end(fp);
}

int chaos_gp_render(const char *dir, const char *const *names, char *notice, size_t len)
{
    int n = 0;
    while (names[n])
        n++;
    return ana_gp_render(dir, names, n, notice, len);
}
