/* fuzz_io.h: what the harnesses do around a reader. The readers take paths; a harness writes
 * its input to a file under a private directory (in /dev/shm when there is one) that it creates
 * once per process. */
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

/* libconfig 1.5's parser drops the buffer of the string token it fails on (lsan.supp,
 * regress/scenario/libconfig-leak-string-syntax-error.cfg). libFuzzer runs a whole-heap leak
 * check after every input with more mallocs than frees, and turns the check off after 1000 of
 * them: with that defect on most failed parses, a harness ran 25 times slower and then without
 * per-input leak detection. Around a reader that uses libconfig: fz_cfg_begin() records every
 * block allocated until fz_cfg_end(), which frees those still live that libconfig's scanner
 * allocated (libconfig_yylex or strbuf_append, by ASan's allocation stack): memory libconfig
 * never hands over. Any other leak stays a leak. */
void fz_cfg_begin(void);
void fz_cfg_end(void);

#endif
