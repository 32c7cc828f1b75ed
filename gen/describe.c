/* describe.c - the parametrization in the paper's notation (for `info`). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "out.h"
#include "toric.h"

typedef struct {
    char *buf;
    size_t size, len;
} text;

__attribute__((format(printf, 2, 3)))
static void put(text *t, const char *fmt, ...)
{
    va_list ap;
    if (t->len >= t->size)
        return;
    va_start(ap, fmt);
    int n = vsnprintf(t->buf + t->len, t->size - t->len, fmt, ap);
    va_end(ap);
    if (n > 0)
        t->len += (size_t)n;
    if (t->len >= t->size)
        t->len = t->size - 1;
}

/* Greek letters for the usual angle names, so the output reads like the
 * paper. */
static const char *const greek[][2] = {
    {"phi", "φ"}, {"alpha", "α"}, {"beta", "β"}, {"theta", "θ"}, {"psi", "ψ"},
};

static const char *display(const char *name)
{
    for (size_t i = 0; i < sizeof greek / sizeof *greek; i++)
        if (!strcmp(name, greek[i][0]))
            return greek[i][1];
    return name;
}

/* A label such as "Palpha" prints as "Pα". */
static void label(text *t, const char *l)
{
    for (size_t i = 0; i < sizeof greek / sizeof *greek; i++) {
        size_t n = strlen(l), k = strlen(greek[i][0]);
        if (n > k && !strcmp(l + n - k, greek[i][0])) {
            put(t, "%.*s%s", (int)(n - k), l, greek[i][1]);
            return;
        }
    }
    put(t, "%s", l);
}

/* Appends "c var" to a linear form; returns whether nothing was written. */
static int linear_part(text *t, int c, const char *var, int first)
{
    if (!c)
        return first;
    int a = c < 0 ? -c : c;
    if (first)
        put(t, "%s", c < 0 ? "-" : "");
    else
        put(t, " %c ", c < 0 ? '-' : '+');
    if (a != 1)
        put(t, "%d", a);
    put(t, "%s", var);
    return 0;
}

/* The real factor: B_i^n(t), t^k, or a product of the polygon's forms. */
static void real_factor(text *t, const tg_surface *s, const tg_term *term)
{
    int it = -1, i1 = -1;
    for (int i = 0; i < s->nforms; i++) {
        if (s->forms[i].kind == TG_FORM_T) it = i;
        if (s->forms[i].kind == TG_FORM_1MT) i1 = i;
    }
    if (it >= 0 && i1 >= 0) {
        int n = term->e[it] + term->e[i1];
        if (n == 1)
            put(t, "%s", term->e[it] ? "t" : "(1-t)");
        else
            put(t, "B%d^%d(t)", term->e[it], n);
        return;
    }
    if (it >= 0) {
        if (term->e[it] == 1) put(t, "t");
        else if (term->e[it] > 1) put(t, "t^%d", term->e[it]);
        return;
    }
    int nfactor = 0;
    if (term->coef != 1) {
        char num[32];
        put(t, "%s", tg_fmt_double(num, term->coef));
        nfactor++;
    }
    for (int i = 0; i < s->nforms; i++) {
        if (!term->e[i])
            continue;
        if (nfactor++)
            put(t, " ");
        const tg_form *f = &s->forms[i];
        int bare = !f->a && (f->n.x == 0) + (f->n.y == 0) == 1 && abs(f->n.x + f->n.y) == 1 &&
                   f->n.x + f->n.y > 0;
        int first = 1;
        put(t, bare ? "" : "(");
        first = linear_part(t, f->n.x, "x", first);
        first = linear_part(t, f->n.y, "y", first);
        if (first)
            put(t, "%d", f->a);
        else if (f->a)
            put(t, " %c %d", f->a < 0 ? '-' : '+', f->a < 0 ? -f->a : f->a);
        put(t, bare ? "" : ")");
        if (term->e[i] > 1)
            put(t, "^%d", term->e[i]);
    }
}

static void angle_arg(text *t, const tg_surface *s, const tg_term *term)
{
    int first = 1;
    for (int p = 0; p < 2; p++) {
        int f = term->freq[p];
        if (!f)
            continue;
        const char *nm = display(s->param[p].name);
        if (!first) put(t, f < 0 ? " - " : " + ");
        else if (f < 0) put(t, "-");
        if (f != 1 && f != -1) put(t, "%d", f < 0 ? -f : f);
        put(t, "%s", nm);
        first = 0;
    }
}

static int has_real(const tg_surface *s, const tg_term *term)
{
    for (int i = 0; i < s->nforms; i++)
        if (term->e[i])
            return 1;
    return 0;
}

void tg_surface_describe(const tg_surface *s, char *buf, size_t size)
{
    text t = {buf, size, 0};
    buf[0] = 0;
    for (int k = 0; k < s->nterms; k++) {
        const tg_term *term = &s->terms[k];
        int two = term->freq[0] && term->freq[1];
        if (k)
            put(&t, " + ");
        if (!term->pair) {
            label(&t, term->label);
            if (has_real(s, term)) {
                put(&t, " ");
                real_factor(&t, s, term);
            }
            continue;
        }
        if (has_real(s, term)) {
            real_factor(&t, s, term);
            put(&t, " ");
        }
        put(&t, "(");
        label(&t, term->label);
        put(&t, "c cos %s", two ? "(" : "");
        angle_arg(&t, s, term);
        put(&t, "%s + ", two ? ")" : "");
        label(&t, term->label);
        put(&t, "s sin %s", two ? "(" : "");
        angle_arg(&t, s, term);
        put(&t, "%s)", two ? ")" : "");
    }
}
