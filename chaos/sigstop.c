/* sigstop.c: SIGINT/SIGTERM raise a flag (sigstop.h). */
#include "chaos/sigstop.h"

#include <string.h>

static volatile sig_atomic_t stop_flag, stop_sig;

static void on_signal(int sig)
{
    stop_sig = sig;
    stop_flag = 1;
}

volatile sig_atomic_t *sigstop_install(void)
{
    struct sigaction sa; /* every call: a forked child may have had them reset */
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    return &stop_flag;
}

int sigstop_signal(void)
{
    return stop_sig;
}
