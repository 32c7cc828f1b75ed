/* out.h - writing to sinks (tg_out, tg_membuf and tg_file are in
 * toricgen.h) and round-trip number printing. */
#ifndef TG_OUT_H
#define TG_OUT_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "dtoa.h"
#include "toricgen.h"

void tg_out_bytes(tg_out *o, const void *data, size_t len);
void tg_out_str(tg_out *o, const char *s);
void tg_out_printf(tg_out *o, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Shortest decimal form of x that reads back as exactly x, laid out as
 * printf("%.17g") lays out those digits (dtoa.h); never depends on the
 * locale; -0 prints as 0.  buf must hold 32 bytes.  Returns buf. */
char *tg_fmt_double(char buf[32], double x);
void tg_out_double(tg_out *o, double x);

/* A 64 KiB write-combining buffer in front of a sink, for the writers'
 * large loops (millions of numbers: one sink call per 64 KiB instead of
 * per number).  tg_buf_flush before writing to o directly again, and at
 * the end. */
typedef struct {
    tg_out *o;
    size_t n;
    char b[1 << 16];
} tg_buf;

static inline void tg_buf_init(tg_buf *b, tg_out *o)
{
    b->o = o;
    b->n = 0;
}
void tg_buf_flush(tg_buf *b);
/* Writes s[n] for n larger than the buffer: flush, then straight to o. */
void tg_buf_large(tg_buf *b, const char *s, size_t n);

/* The next free byte, with room for `need` more (flushes when they would
 * not fit).  Inline, like the appends below: the writers call them once
 * per number or punctuation, where a call and a memcpy of unknown length
 * cost more than the copy itself. */
static inline char *tg_buf_room(tg_buf *b, size_t need)
{
    if (b->n + need > sizeof b->b)
        tg_buf_flush(b);
    return b->b + b->n;
}
/* Ends a run of writes straight into the buffer at p, which started at
 * tg_buf_room's pointer and stayed within its `need` bytes. */
static inline void tg_buf_end(tg_buf *b, const char *p)
{
    b->n = (size_t)(p - b->b);
}
static inline void tg_buf_bytes(tg_buf *b, const char *s, size_t n)
{
    if (n > sizeof b->b) {
        tg_buf_large(b, s, n);
        return;
    }
    memcpy(tg_buf_room(b, n), s, n);
    b->n += n;
}
static inline void tg_buf_double(tg_buf *b, double x)
{
    b->n += tg_dtoa(x, tg_buf_room(b, TG_DTOA_BUF));
}
static inline void tg_buf_u32(tg_buf *b, uint32_t x)
{
    b->n += tg_utoa(x, tg_buf_room(b, 16));
}
static inline void tg_buf_str(tg_buf *b, const char *s)
{
    tg_buf_bytes(b, s, strlen(s));
}

/* prefix + name with every character that cannot appear in an OpenSCAD or
 * POV-Ray identifier replaced by '_', truncated to size - 1 characters. */
void tg_ident(char *buf, size_t size, const char *prefix, const char *name);

#endif
