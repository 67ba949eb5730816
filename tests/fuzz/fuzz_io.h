/* fuzz_io.h: the readers take paths; a harness writes its input to a file under a private
 * directory (in /dev/shm when there is one) that it creates once per process. */
#ifndef TC_FUZZ_IO_H
#define TC_FUZZ_IO_H

#include <stddef.h>
#include <stdint.h>

/* the per-process directory (created on the first call) */
const char *fz_dir(void);
/* writes DATA to DIR/NAME; returns the path (a static buffer per NAME slot 0..3) */
const char *fz_write(int slot, const char *name, const uint8_t *data, size_t n);
/* removes DIR/NAME */
void fz_remove(const char *name);

#endif
