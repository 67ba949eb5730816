/* analyze_help.c: the help text of `tcpchaos analyze`. */
#include "cli/analyze.h"

void analyze_usage(FILE *fp)
{
    fprintf(
        fp,
        "usage: tcpchaos analyze DIR [options]\n"
        "Chaos analysis of a run directory (DIR/losses.csv, DIR/summary.json); writes\n"
        "DIR/analysis/: analysis.json, CSV data, gnuplot scripts, PNG and SVG figures.\n\n"
        "  --skip SECONDS   drop loss events before this simulated time (transient)\n"
        "  --nmax N         longest word for N(n), Kq(n) (default 20; at most 64/ceil(log2 L))\n"
        "  --fit-n A:B      entropies over word lengths A..B (default: automatic)\n"
        "  --estimator E    entropies: plateau (of h(n) = H(n+1) - H(n), default) or slope\n"
        "  --k0 C           K0's word count: chao1 (seen + Chao1's unseen, default) or seen\n"
        "  --boot R         moving-block bootstrap replicates for the errors (default 100; 0: "
        "none)\n"
        "  --boot-block L   bootstrap block length in symbols (default: max(M^1/3, 4 n))\n"
        "  --boot-seed S    bootstrap random seed (default 1)\n"
        "  --fit-eps A:B    fit dimensions over box sizes A <= eps <= B (default: automatic)\n"
        "  --q LIST         Renyi orders, comma separated (default 0,0.5,1,2,3)\n"
        "  --Q VALUE        loss surface sum w = Q (default: summary.json loss_surface.Q)\n"
        "  --mf-n N         word length of the P(x) figure (default 10)\n"
        "  --scales K       box sizes eps = extent/2 ... extent/2^K (default 12)\n"
        "  --min-match M    period: symbols that must repeat beyond one period (default 64)\n"
        "  --no-render      write data and scripts but do not run gnuplot\n"
        "  -h, --help       this text\n\n"
        "Exit status: 0 done, 1 runtime failure, 2 bad input (options or files).\n"
        "See docs/analysis.md for the measurements and docs/figures.md for the figures.\n");
}
