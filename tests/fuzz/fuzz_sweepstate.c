/* fuzz_sweepstate.c: libFuzzer harness of `sweep merge`'s reader of DIR/sweep.json
 * (chaos/sweep_state.c through analysis/jsonin.c). The input is the sweep.json. */
#include <stdint.h>

#include "chaos/sweep.h"
#include "tests/fuzz/fuzz_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t n)
{
    static struct sw_spec s;
    struct sw_plan p;
    struct sw_shard sh;
    char err[1024];
    (void)fz_write(0, "sweep.json", data, n);
    if (sw_state_read(fz_dir(), &s, &p, &sh, err, sizeof err) == 0) {
        /* what merge does next with it: every run's point index on every axis */
        for (size_t k = 0; k < p.nruns; k++)
            for (int a = 0; a < s.naxes; a++)
                (void)sw_point_index(&p, p.runs[k].point, a);
        sw_plan_free(&p);
        sw_spec_free(&s);
    }
    return 0;
}
