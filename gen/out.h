/* out.h - output sinks and round-trip number printing.
 *
 * Writers never touch FILE* directly: they write to a tg_out, which forwards
 * bytes to a callback (stb_image_write style).  The same writer can then fill
 * a memory buffer in a test or a temporary file that is renamed into place
 * only when everything was written (tg_out_commit_file). */
#ifndef TG_OUT_H
#define TG_OUT_H

#include <stddef.h>
#include <stdio.h>

#include "diag.h"

typedef int (*tg_write_fn)(void *ctx, const void *data, size_t len);

typedef struct {
    tg_write_fn write;      /* returns 0 on success */
    void *ctx;
    int failed;             /* sticky: set by the first failed write */
} tg_out;

void tg_out_bytes(tg_out *o, const void *data, size_t len);
void tg_out_str(tg_out *o, const char *s);
void tg_out_printf(tg_out *o, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Shortest decimal form of x that reads back as exactly x ("%.15g" to
 * "%.17g").  Never depends on the locale: the program does not call
 * setlocale, and a ',' decimal separator is rewritten to '.' regardless.
 * -0 prints as 0.  buf must hold 32 bytes.  Returns buf. */
char *tg_fmt_double(char buf[32], double x);
void tg_out_double(tg_out *o, double x);

/* Growable memory buffer sink, used by tests and by in-memory writers. */
typedef struct {
    char *data;
    size_t len, cap;
} tg_membuf;
int tg_membuf_write(void *ctx, const void *data, size_t len);
void tg_membuf_free(tg_membuf *b);

/* Atomic file output: tg_file_begin opens "PATH.tmp.PID" and points o at
 * it; tg_file_end closes it and renames it over PATH if nothing failed, or
 * removes it otherwise.  Either way no half-written PATH ever exists.
 * Returns 0 on success; on failure fills d. */
typedef struct {
    FILE *f;
    char path[4096], tmp[4200];
} tg_file;
int tg_file_begin(tg_file *f, const char *path, tg_out *o, tg_diag *d);
int tg_file_end(tg_file *f, tg_out *o, tg_diag *d);

#endif
