/* fuzz_ns2trace.c: libFuzzer harness of `tcpchaos import-ns2`'s ns-2 trace reader
 * (ns2/trace.c): read, then the consistency checks of ns2_trace_finish. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "ns2/trace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    static char empty[1];
    FILE *fp = n ? fmemopen((void *)data, n, "r") : fmemopen(empty, 1, "r");
    if (!fp) return 0;
    if (n == 0) (void)fgetc(fp); /* fmemopen needs a size > 0: consume it, read nothing */
    struct ns2_trace *t = malloc(sizeof *t);
    ns2_trace_init(t);
    char err[512];
    if (ns2_trace_read(t, fp, "fuzz.tr", err, sizeof err) == 0)
        (void)ns2_trace_finish(t, err, sizeof err);
    ns2_trace_free(t);
    free(t);
    fclose(fp);
    return 0;
}
