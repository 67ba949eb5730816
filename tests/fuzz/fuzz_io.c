/* fuzz_io.c: see fuzz_io.h. */
#define _GNU_SOURCE /* dladdr1 */
#include "tests/fuzz/fuzz_io.h"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sanitizer/allocator_interface.h>
#include <sanitizer/asan_interface.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];

static void cleanup(void)
{
    static const char *const names[] = {
        "scenario.cfg", "losses.csv", "summary.json", "analysis/analysis.json",
        "analysis",     "trace.tr",   "sweep.cfg",    "sweep.json"};
    char p[512];
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        remove(p);
    }
    rmdir(dir);
}

const char *fz_dir(void)
{
    if (!dir[0]) {
        const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(dir, sizeof dir, "%s/tcpchaos-fuzz.XXXXXX", base);
        if (!mkdtemp(dir)) abort();
        atexit(cleanup);
    }
    return dir;
}

const char *fz_write(int slot, const char *name, const uint8_t *data, size_t n)
{
    static char paths[4][512];
    char *p = paths[slot & 3];
    snprintf(p, sizeof paths[0], "%s/%s", fz_dir(), name);
    /* write(2), not stdio: no FILE and 4 KB buffer to allocate per input under ASan */
    int fd = open(p, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) abort();
    for (size_t done = 0; done < n;) {
        ssize_t k = write(fd, data + done, n - done);
        if (k <= 0) abort();
        done += (size_t)k;
    }
    if (close(fd) != 0) abort();
    return p;
}

void fz_remove(const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", fz_dir(), name);
    remove(p);
}

/* the blocks allocated since fz_cfg_begin: an open-addressing set (freed: a tombstone) */
enum { CFG_SLOTS = 1 << 15, CFG_MAX = CFG_SLOTS / 2 };
#define CFG_TOMB ((uintptr_t)1)
static uintptr_t cfg_set[CFG_SLOTS];
static int cfg_used[CFG_MAX]; /* the slots written, to clear them */
static int cfg_nused, cfg_on, cfg_full;

static size_t cfg_hash(uintptr_t p)
{
    return (size_t)((p >> 4) * 0x9E3779B97F4A7C15u >> 49) & (CFG_SLOTS - 1);
}

static void cfg_malloc_hook(const volatile void *ptr, size_t size)
{
    (void)size;
    if (!cfg_on || !ptr) return;
    if (cfg_nused == CFG_MAX) { /* too many to follow: leave them all to LSan */
        cfg_full = 1;
        return;
    }
    size_t i = cfg_hash((uintptr_t)ptr);
    while (cfg_set[i] > CFG_TOMB)
        i = (i + 1) & (CFG_SLOTS - 1);
    if (!cfg_set[i]) cfg_used[cfg_nused++] = (int)i;
    cfg_set[i] = (uintptr_t)ptr;
}

static void cfg_free_hook(const volatile void *ptr)
{
    if (!cfg_on || !ptr) return;
    for (size_t i = cfg_hash((uintptr_t)ptr); cfg_set[i]; i = (i + 1) & (CFG_SLOTS - 1))
        if (cfg_set[i] == (uintptr_t)ptr) {
            cfg_set[i] = CFG_TOMB;
            return;
        }
}

/* PC is inside libconfig's scanner: libconfig_yylex (an empty string token) or strbuf_append
 * (the others); the symbol's extent, not merely the nearest exported symbol before PC */
static int in_scanner(void *pc)
{
    Dl_info di;
    const ElfW(Sym) *sym = NULL;
    if (!dladdr1(pc, &di, (void **)&sym, RTLD_DL_SYMENT) || !di.dli_sname || !sym) return 0;
    uintptr_t a = (uintptr_t)pc, s0 = (uintptr_t)di.dli_saddr;
    return (!strcmp(di.dli_sname, "libconfig_yylex") || !strcmp(di.dli_sname, "strbuf_append")) &&
           strstr(di.dli_fname, "libconfig") && a >= s0 && a < s0 + sym->st_size;
}

void fz_cfg_begin(void)
{
    static int installed;
    if (!installed && __sanitizer_install_malloc_and_free_hooks(cfg_malloc_hook, cfg_free_hook))
        installed = 1;
    cfg_on = installed;
}

void fz_cfg_end(void)
{
    cfg_on = 0;
    for (int k = 0; k < cfg_nused; k++) {
        uintptr_t p = cfg_set[cfg_used[k]];
        cfg_set[cfg_used[k]] = 0;
        if (p <= CFG_TOMB || cfg_full) continue;
        void *tr[2];
        int tid;
        /* tr[0]: the allocator (calloc), tr[1]: its caller */
        if (__asan_get_alloc_stack((void *)p, tr, 2, &tid) == 2 && in_scanner(tr[1]))
            free((void *)p);
    }
    cfg_nused = cfg_full = 0;
}
