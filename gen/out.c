/* out.c - sinks, safe files, shortest round-trip doubles. */
#define _XOPEN_SOURCE 700 /* POSIX 2008 + XSI: mkstemp, lstat, readlink, realpath, fchmod */
#include "out.h"

#include "diag.h"
#include "dtoa.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void tg_out_bytes(tg_out *o, const void *data, size_t len)
{
    if (o->failed || len == 0)
        return;
    if (o->write(o->ctx, data, len) != 0)
        o->failed = 1;
}

void tg_out_str(tg_out *o, const char *s) { tg_out_bytes(o, s, strlen(s)); }

void tg_out_printf(tg_out *o, const char *fmt, ...)
{
    char small[512];
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0) {
        o->failed = 1;
        return;
    }
    if ((size_t)n < sizeof small) {
        tg_out_bytes(o, small, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        o->failed = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    tg_out_bytes(o, big, (size_t)n);
    free(big);
}

char *tg_fmt_double(char buf[32], double x)
{
    tg_dtoa(x, buf);
    return buf;
}

void tg_out_double(tg_out *o, double x)
{
    char buf[TG_DTOA_BUF];
    tg_out_bytes(o, buf, tg_dtoa(x, buf));
}

/* ---- a write-combining buffer for the large loops of the writers --------- */

void tg_buf_flush(tg_buf *b)
{
    tg_out_bytes(b->o, b->b, b->n);
    b->n = 0;
}

void tg_buf_large(tg_buf *b, const char *s, size_t n)
{
    tg_buf_flush(b);
    tg_out_bytes(b->o, s, n);
}

void tg_ident(char *buf, size_t size, const char *prefix, const char *name)
{
    size_t n = (size_t)snprintf(buf, size, "%s%s", prefix, name);
    if (n >= size)
        n = size - 1;
    for (size_t i = 0; i < n; i++) {
        char c = buf[i];
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                 (c >= '0' && c <= '9') || c == '_';
        if (!ok)
            buf[i] = '_';
    }
}

int tg_membuf_write(void *ctx, const void *data, size_t len)
{
    tg_membuf *b = ctx;
    if (len > ((size_t)1 << 40) - b->len)
        return -1;
    if (b->len + len + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + len + 1)
            cap *= 2;
        char *p = realloc(b->data, cap);
        if (!p)
            return -1;
        b->data = p;
        b->cap = cap;
    }
    memcpy(b->data + b->len, data, len);
    b->len += len;
    b->data[b->len] = 0;
    return 0;
}

void tg_membuf_free(tg_membuf *b)
{
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
}

/* ---- files (toricgen.h, "Safe file output") ---------------------------- */

enum { MAX_LINK_HOPS = 40 };    /* as the kernel's ELOOP limit */

/* Copies src to dst[size]; -1 with errno ENAMETOOLONG if it does not fit. */
static int copy_path(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(dst, src, n + 1);
    return 0;
}

/* Records the first I/O failure of f (errno err) in f->d as "cannot write
 * PATH: reason", before the writer's own "write failed" can. */
static void fail_io(tg_file *f, int err)
{
    if (f->err)
        return;
    f->err = err;
    tg_diag_plain(f->d, "cannot write %s: %s", f->path, strerror(err));
}

/* Replaces cur (a symbolic link) by what it points to; a relative link is
 * taken relative to the link's directory.  -1 with errno on failure. */
static int follow_link(char *cur, size_t size)
{
    char link[PATH_MAX];
    ssize_t n = readlink(cur, link, sizeof link - 1);
    if (n < 0)
        return -1;
    link[n] = 0;
    if (link[0] == '/')
        return copy_path(cur, size, link);
    char *slash = strrchr(cur, '/');
    size_t keep = slash ? (size_t)(slash - cur) + 1 : 0;
    if (keep + (size_t)n >= size) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(cur + keep, link, (size_t)n + 1);
    return 0;
}

/* The file that writing PATH changes, into out[size]: PATH, or the final
 * target of the chain of symbolic links PATH, as an absolute path whose
 * directory has no links left (realpath).  The last name need not exist:
 * a dangling link is written through and its target created, as
 * OpenSCAD's and POV-Ray's own exports and a shell's '>' do.  Returns 0,
 * or -1 with errno (ELOOP after MAX_LINK_HOPS links). */
static int final_target(const char *path, char *out, size_t size)
{
    char cur[PATH_MAX], dir[PATH_MAX], real[PATH_MAX];
    struct stat st;
    if (!path[0]) {
        errno = ENOENT;
        return -1;
    }
    if (copy_path(cur, sizeof cur, path))
        return -1;
    for (int hops = 0; lstat(cur, &st) == 0 && S_ISLNK(st.st_mode); hops++) {
        if (hops == MAX_LINK_HOPS) {
            errno = ELOOP;
            return -1;
        }
        if (follow_link(cur, sizeof cur))
            return -1;
    }
    char *slash = strrchr(cur, '/');
    const char *base = slash ? slash + 1 : cur;
    if (!slash)
        strcpy(dir, ".");
    else if (slash == cur)
        strcpy(dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - cur), cur);
    if (!realpath(dir, real))
        return -1;
    int n = snprintf(out, size, "%s%s%s", real, strcmp(real, "/") ? "/" : "", base);
    if (n < 0 || (size_t)n >= size) {
        errno = ENAMETOOLONG;
        return -1;
    }
    return 0;
}

/* The process's umask, read from /proc/self/status (Linux), which leaves
 * it alone; elsewhere umask() sets it and puts it straight back. */
static mode_t current_umask(void)
{
    FILE *p = fopen("/proc/self/status", "r");
    char line[256];
    unsigned m;
    if (p) {
        while (fgets(line, sizeof line, p))
            if (sscanf(line, "Umask: %o", &m) == 1) {
                fclose(p);
                return (mode_t)m & 0777;
            }
        fclose(p);
    }
    mode_t old = umask(022);
    umask(old);
    return old;
}

/* Removes f's temporary, if any; the name is forgotten only after the
 * unlink, so a signal handler in between unlinks a missing name at worst. */
static void drop_temp(tg_file *f)
{
    if (!f->tmp[0])
        return;
    unlink(f->tmp);
    f->tmp[0] = 0;
}

/* Creates the temporary ".BASE.XXXXXX" in f->target's directory with
 * mkstemp (O_CREAT | O_EXCL, mode 0600: it never opens an existing name,
 * so never follows a symbolic link planted there), then gives it MODE and
 * opens f->f on it.  SIGINT, SIGTERM and SIGHUP are blocked while the file
 * is created and its name stored in f->tmp, so a handler calling
 * tg_file_temp_path sees either no temporary or one this process made.
 * Returns 0, or -1 with errno and nothing left behind. */
static int open_temp(tg_file *f, mode_t mode)
{
    char name[sizeof f->tmp];
    const char *base = strrchr(f->target, '/') + 1;     /* target is absolute */
    int n = snprintf(name, sizeof name, "%.*s.%s.XXXXXX", (int)(base - f->target), f->target, base);
    if (n < 0 || (size_t)n >= sizeof name) {
        errno = ENAMETOOLONG;
        return -1;
    }
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    sigprocmask(SIG_BLOCK, &block, &old);
    int fd = mkstemp(name);
    int err = errno;
    if (fd >= 0)
        strcpy(f->tmp, name);
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (fd < 0) {
        errno = err;
        return -1;
    }
    if (fchmod(fd, mode) != 0 || !(f->f = fdopen(fd, "wb"))) {
        err = errno;
        close(fd);
        drop_temp(f);
        errno = err;
        return -1;
    }
    return 0;
}

/* Opens the existing device, FIFO or socket f->target (or a link to one,
 * such as /dev/stdout) for writing as it is: no O_CREAT, no O_TRUNC, never
 * replaced (a FIFO waits for a reader, as a shell's '>' does; a socket
 * fails with ENXIO).  Refuses a regular file or directory that took its
 * place after tg_file_begin looked.  Returns 0, or -1 with errno. */
static int open_direct(tg_file *f)
{
    struct stat st;
    int fd = open(f->target, O_WRONLY | O_NOCTTY), err;
    if (fd < 0)
        return -1;
    if (fstat(fd, &st) != 0)
        err = errno;
    else if (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode))
        err = EBUSY;
    else if (!(f->f = fdopen(fd, "wb")))
        err = errno;
    else
        return 0;
    close(fd);
    errno = err;
    return -1;
}

/* The tg_out sink of a tg_file: buffered writes to f->f; a failure is
 * reported at once with its errno (fail_io). */
static int file_write(void *ctx, const void *data, size_t len)
{
    tg_file *f = ctx;
    errno = 0;
    if (fwrite(data, 1, len, f->f) == len)
        return 0;
    fail_io(f, errno ? errno : EIO);
    return -1;
}

/* Picks the way to write PATH from what is there now (toricgen.h) and opens
 * it; does not write anything yet.  A device or FIFO is found with stat()
 * on PATH itself, so links the kernel resolves specially (/dev/stdout ->
 * /proc/self/fd/1 -> "pipe:[...]") still reach it. */
int tg_file_begin(tg_file *f, const char *path, tg_out *o, tg_diag *d)
{
    struct stat st;
    f->f = NULL;
    f->d = d;
    f->err = 0;
    f->tmp[0] = 0;
    if (copy_path(f->path, sizeof f->path, path)) {
        tg_diag_plain(d, "output path too long");
        return -1;
    }
    int rc;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
        rc = copy_path(f->target, sizeof f->target, path) ? -1 : open_direct(f);
    else if (final_target(path, f->target, sizeof f->target) != 0)
        rc = -1;
    else if (lstat(f->target, &st) != 0)
        rc = errno == ENOENT ? open_temp(f, 0666 & ~current_umask()) : -1;
    else if (S_ISDIR(st.st_mode)) {
        tg_diag_plain(d, "%s is a directory", path);
        return -1;
    } else if (S_ISREG(st.st_mode))
        rc = open_temp(f, st.st_mode & 0777);   /* keeps the permissions, not setuid */
    else
        rc = open_direct(f);
    if (rc) {
        fail_io(f, errno ? errno : EIO);
        return -1;
    }
    o->write = file_write;
    o->ctx = f;
    o->failed = 0;
    return 0;
}

/* Closes f and, for a temporary, renames it over the target when rc is 0
 * and nothing failed, or removes it; never leaves a temporary behind. */
int tg_file_end(tg_file *f, tg_out *o, int rc, tg_diag *d)
{
    f->d = d;
    errno = 0;
    if (fclose(f->f) != 0)
        fail_io(f, errno ? errno : EIO);
    f->f = NULL;
    int bad = f->err || o->failed || rc != 0;
    if (f->tmp[0] && !bad && rename(f->tmp, f->target) != 0) {
        fail_io(f, errno);
        bad = 1;
    }
    if (bad)
        drop_temp(f);
    f->tmp[0] = 0;
    if (bad)
        tg_diag_plain(d, "cannot write %s", f->path);
    return bad ? -1 : 0;
}

/* The temporary's name while there is one, else NULL; only reads f, so a
 * signal handler may call it. */
const char *tg_file_temp_path(const tg_file *f)
{
    return f->tmp[0] ? f->tmp : NULL;
}
