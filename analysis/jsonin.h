/* jsonin.h: a run directory's JSON (summary.json, analysis.json) read within a size bound. */
#ifndef TC_JSONIN_H
#define TC_JSONIN_H

#include <jansson.h>
#include <stddef.h>

/* 64 MiB: a summary.json of 3,000 flows is ~1.5 MB. Beyond it the file is refused, read no
 * further. jansson's own depth limit (2048) bounds nesting; its parser is linear. */
#define JSONIN_MAX_BYTES (64L << 20)

/* The parsed file, or NULL with "PATH[:LINE]: why" in err and *missing = 1 if it does not
 * exist. */
json_t *jsonin_load(const char *path, int *missing, char *err, size_t errlen);
/* The same with another bound (a sweep's sweep.json: chaos/sweep.h). */
json_t *jsonin_load_max(const char *path, size_t max, int *missing, char *err, size_t errlen);

#endif
