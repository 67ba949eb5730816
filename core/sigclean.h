/* sigclean.h: SIGINT, SIGTERM and SIGHUP end a command cleanly. Every temporary output (a
 * DIR.tmp.PID directory, a FILE.tmp.PID file) is tracked from its creation to its rename; a
 * signal removes what is tracked, says on stderr in one line what was kept, and exits with
 * 128 + the signal number. While a worker pool runs (chaos/workers.c) the pool catches these
 * signals itself and the command keeps its partial results, marked incomplete; it then exits
 * with sigclean_status().
 *
 * Signals are process-wide, so this is the program's one piece of global state (a handful of
 * paths and the caught signal); the handler uses only async-signal-safe calls. */
#ifndef TC_SIGCLEAN_H
#define TC_SIGCLEAN_H

/* Install the handlers; CMD names the command in the message ("tcpchaos CMD: ..."). */
void sigclean_install(const char *cmd);
/* Track / stop tracking a temporary path (a directory tree or a file). */
void sigclean_track(const char *path);
void sigclean_untrack(const char *path);
/* Block / unblock (nested) the three signals: around a rename that finishes an output, so
 * that a signal finds either the temporary (removed) or a finished output (kept, said so). */
void sigclean_hold(void);
void sigclean_release(void);
/* PATH is a finished output (the message says it was kept). */
void sigclean_done(const char *path);
/* A pool caught SIG (the command keeps its marked partial results). */
void sigclean_note(int sig);
/* 128 + the signal a pool caught (130, SIGINT's, if none was noted). */
int sigclean_status(void);

#endif
