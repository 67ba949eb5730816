/* sigclean.c: see sigclean.h. The tree remover works with openat/getdents64/unlinkat on a
 * stack buffer (no malloc, no stdio): it may run inside a signal handler. */
#define _GNU_SOURCE
#include "core/sigclean.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stddef.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

enum { SC_SLOTS = 8, SC_PATH = 4352 };

static struct {
    char cmd[32];
    pid_t pid; /* the installer: a forked worker inheriting the handler must not clean up */
    volatile sig_atomic_t noted;
    char done[SC_PATH]; /* the last output finished (renamed to its name): kept */
    char path[SC_SLOTS][SC_PATH];
    volatile sig_atomic_t used[SC_SLOTS];
    sigset_t held; /* the mask before the outermost sigclean_hold */
    int nheld;
} sc;

static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};

struct dent64 {
    unsigned long long ino;
    long long off;
    unsigned short reclen;
    unsigned char type;
    char name[];
};

/* remove NAME in directory DFD, a tree if it is one (depth-limited): 0 when it is gone */
static int rm_at(int dfd, const char *name, int depth)
{
    if (unlinkat(dfd, name, 0) == 0) return 0;
    if ((errno != EISDIR && errno != EPERM) || depth > 16) return -1;
    int fd = openat(dfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return -1;
    char buf[4096];
    for (;;) {
        long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
        if (n <= 0) break;
        int removed = 0;
        for (long off = 0; off < n;) {
            struct dent64 *d = (struct dent64 *)(void *)(buf + off);
            off += d->reclen;
            if (strcmp(d->name, ".") && strcmp(d->name, "..") && rm_at(fd, d->name, depth + 1) == 0)
                removed = 1;
        }
        /* entries moved under the reader: read again from the start while that removes any */
        if (removed) lseek(fd, 0, SEEK_SET);
    }
    close(fd);
    return unlinkat(dfd, name, AT_REMOVEDIR);
}

static void say(const char *s)
{
    size_t n = strlen(s);
    while (n > 0) {
        ssize_t w = write(2, s, n);
        if (w <= 0) return;
        s += w, n -= (size_t)w;
    }
}

static const char *signame(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
}

static void on_signal(int sig)
{
    if (getpid() != sc.pid) { /* a forked child: the default action */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    const char *removed = NULL;
    for (int i = 0; i < SC_SLOTS; i++)
        if (sc.used[i]) {
            (void)rm_at(AT_FDCWD, sc.path[i], 0);
            if (!removed) removed = sc.path[i];
        }
    say("tcpchaos ");
    say(sc.cmd);
    say(": interrupted by ");
    say(signame(sig));
    if (sc.done[0]) {
        say(": kept the finished ");
        say(sc.done);
    } else
        say(": nothing kept");
    if (removed) {
        say(sc.done[0] ? "; removed " : " (removed ");
        say(removed);
        if (!sc.done[0]) say(")");
    }
    say("\n");
    _exit(128 + sig);
}

void sigclean_install(const char *cmd)
{
    size_t n = strlen(cmd);
    if (n >= sizeof sc.cmd) n = sizeof sc.cmd - 1;
    memcpy(sc.cmd, cmd, n);
    sc.cmd[n] = '\0';
    sc.pid = getpid();
    struct sigaction sa = {.sa_handler = on_signal};
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof *sigs; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    for (size_t i = 0; i < sizeof sigs / sizeof *sigs; i++) {
        struct sigaction old;
        /* a signal the caller ignores (nohup, a background job's SIGINT) stays ignored */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sigs[i], &sa, NULL);
    }
}

static void mask(int how, sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    for (size_t i = 0; i < sizeof sigs / sizeof *sigs; i++)
        sigaddset(&set, sigs[i]);
    sigprocmask(how, &set, old);
}

void sigclean_hold(void)
{
    sigset_t old;
    mask(SIG_BLOCK, &old);
    if (sc.nheld++ == 0) sc.held = old;
}

void sigclean_release(void)
{
    if (sc.nheld > 0 && --sc.nheld == 0) sigprocmask(SIG_SETMASK, &sc.held, NULL);
}

void sigclean_done(const char *path)
{
    size_t n = strlen(path);
    if (n >= SC_PATH) return;
    sigclean_hold();
    memcpy(sc.done, path, n + 1);
    sigclean_release();
}

void sigclean_track(const char *path)
{
    size_t n = strlen(path);
    if (n >= SC_PATH) return;
    sigclean_hold();
    for (int i = 0; i < SC_SLOTS; i++)
        if (!sc.used[i]) {
            memcpy(sc.path[i], path, n + 1);
            sc.used[i] = 1;
            break;
        }
    sigclean_release();
}

void sigclean_untrack(const char *path)
{
    sigclean_hold();
    for (int i = 0; i < SC_SLOTS; i++)
        if (sc.used[i] && !strcmp(sc.path[i], path)) sc.used[i] = 0;
    sigclean_release();
}

void sigclean_note(int sig)
{
    sc.noted = sig;
}

int sigclean_status(void)
{
    return 128 + (sc.noted ? sc.noted : SIGINT);
}
