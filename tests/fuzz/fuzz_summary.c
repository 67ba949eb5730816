/* fuzz_summary.c: libFuzzer harness of `tcpchaos analyze`'s summary.json reader
 * (analysis/ana_input.c through analysis/jsonin.c). */
#include <stdint.h>

#include "analysis/ana.h"
#include "tests/fuzz/fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    struct ana_input in = {0};
    char err[512];
    const char *path = fz_write(0, "summary.json", data, n);
    (void)ana_read_summary(path, &in, err, sizeof err);
    ana_input_free(&in);
    return 0;
}
