/* fuzz_sweep.c: libFuzzer harness of the sweep spec reader (chaos/sweep_spec.c: the scenario
 * input limits, libconfig, every field's bounds). The input is the spec; the scenarios it names
 * are not opened (that is planning, i.e. the scenario harness's reader). */
#include <stdint.h>

#include "chaos/sweep.h"
#include "tests/fuzz/fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    static struct sw_spec s; /* large (file names): not on the stack */
    char err[1024];
    const char *path = fz_write(0, "sweep.cfg", data, n);
    fz_cfg_begin();
    if (sw_spec_load(&s, path, err, sizeof err) == 0) sw_spec_free(&s);
    fz_cfg_end();
    return 0;
}
