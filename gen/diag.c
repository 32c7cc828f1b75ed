/* diag.c - first-error-wins diagnostics. */
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>

static void vrecord(tg_diag *d, tg_loc at, int positioned, const char *fmt,
                    va_list ap)
{
    char body[512];
    if (d->set)
        return;
    vsnprintf(body, sizeof body, fmt, ap);
    if (positioned && at.line > 0)
        snprintf(d->msg, sizeof d->msg, "%s:%d:%d: %s", d->file, at.line,
                 at.col, body);
    else if (d->file[0])
        snprintf(d->msg, sizeof d->msg, "%s: %s", d->file, body);
    else
        snprintf(d->msg, sizeof d->msg, "%s", body);
    d->set = 1;
}

void tg_diag_at(tg_diag *d, tg_loc at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vrecord(d, at, 1, fmt, ap);
    va_end(ap);
}

void tg_diag_plain(tg_diag *d, const char *fmt, ...)
{
    va_list ap;
    tg_loc none = {0, 0};
    va_start(ap, fmt);
    vrecord(d, none, 0, fmt, ap);
    va_end(ap);
}
