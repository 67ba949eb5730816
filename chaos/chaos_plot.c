/* chaos_plot.c: gnuplot scripts beside their CSV data, rendered to PNG and SVG, the same way
 * `tcpchaos analyze` does it ($TCPCHAOS_GNUPLOT overrides the program). */
#include <stdlib.h>
#include <string.h>

#include "analysis/ana.h"
#include "chaos/chaos.h"

FILE *chaos_gp_begin(const char *dir, const char *name, const char *what)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.gp", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp) return NULL;
    fprintf(fp, "# %s.gp: %s\n# Regenerate in this directory: gnuplot %s.gp\n", name, what, name);
    fprintf(fp, "set datafile separator \",\"\nset datafile missing \"nan\"\n");
    fprintf(fp,
            "do for [fmt in \"png svg\"] {\n"
            "if (fmt eq \"png\") { set terminal pngcairo size 900,675 noenhanced font "
            "\"sans,11\" } else { set terminal svg size 900,675 noenhanced font \"sans,11\" }\n"
            "set output \"%s.\".fmt\n",
            name);
    return fp;
}

int chaos_gp_end(FILE *fp)
{
    fprintf(fp, "unset output\n}\n");
    int bad = ferror(fp);
    return fclose(fp) != 0 || bad ? -1 : 0;
}

int chaos_gp_render(const char *dir, const char *const *names, char *notice, size_t len)
{
    int n = 0;
    while (names[n])
        n++;
    return ana_gp_render(dir, names, n, notice, len);
}
