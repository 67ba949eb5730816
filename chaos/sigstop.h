/* sigstop.h: a stop flag that SIGINT and SIGTERM raise, for long work in a process that
 * polls it and ends cleanly (removing its temporary outputs) instead of dying mid-write. The
 * one place that installs such handlers, for the sweep's workers and any command that wants
 * the same behaviour. The flag is the process's only mutable global: a signal handler can
 * reach nothing else. */
#ifndef TC_SIGSTOP_H
#define TC_SIGSTOP_H

#include <signal.h>

/* Install the handlers (again on every call); returns the flag, 0 until a signal arrives. */
volatile sig_atomic_t *sigstop_install(void);
/* The signal that raised the flag, 0 if none. */
int sigstop_signal(void);

#endif
