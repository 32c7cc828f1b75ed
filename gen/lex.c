/* lex.c - the spec tokenizer. */
#include "lex.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tg_lex_init(tg_lexer *lx, const char *src, size_t len, tg_diag *d)
{
    lx->src = src;
    lx->len = len;
    lx->pos = 0;
    lx->line = 1;
    lx->col = 1;
    lx->d = d;
    tg_lex_next(lx);
}

static int peekc(const tg_lexer *lx, size_t ahead)
{
    return lx->pos + ahead < lx->len ? (unsigned char)lx->src[lx->pos + ahead] : -1;
}

static void advance(tg_lexer *lx)
{
    if (lx->src[lx->pos] == '\n') {
        lx->line++;
        lx->col = 1;
    } else {
        lx->col++;
    }
    lx->pos++;
}

static int is_digit(int c) { return c >= '0' && c <= '9'; }
static int is_alpha(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

/* Number: digits [. digits] [e [+-] digits]; converted by strtod, which
 * reads '.' as the decimal point because the program never calls setlocale. */
static void lex_number(tg_lexer *lx, tg_token *t)
{
    size_t start = lx->pos;
    t->integral = 1;
    while (is_digit(peekc(lx, 0)))
        advance(lx);
    if (peekc(lx, 0) == '.') {
        t->integral = 0;
        advance(lx);
        while (is_digit(peekc(lx, 0)))
            advance(lx);
    }
    int e = peekc(lx, 0), s1 = peekc(lx, 1);
    if ((e == 'e' || e == 'E') &&
        (is_digit(s1) || ((s1 == '+' || s1 == '-') && is_digit(peekc(lx, 2))))) {
        t->integral = 0;
        advance(lx);
        advance(lx);
        while (is_digit(peekc(lx, 0)))
            advance(lx);
    }
    t->len = lx->pos - start;
    char buf[64], *end;
    if (t->len < sizeof buf) {
        memcpy(buf, lx->src + start, t->len);
        buf[t->len] = 0;
        t->number = strtod(buf, &end);
        if (*end == 0 && t->number < 1e300)
            return;
    }
    tg_diag_at(lx->d, t->loc, "malformed or out-of-range number '%.*s'",
               (int)(t->len > 40 ? 40 : t->len), t->text);
    t->kind = TK_ERROR;
}

static void lex_string(tg_lexer *lx, tg_token *t)
{
    advance(lx); /* opening quote */
    t->text = lx->src + lx->pos;
    while (peekc(lx, 0) != '"') {
        int c = peekc(lx, 0);
        if (c < 0 || c == '\n') {
            tg_diag_at(lx->d, t->loc, "unterminated string");
            t->kind = TK_ERROR;
            return;
        }
        advance(lx);
    }
    t->len = (size_t)(lx->src + lx->pos - t->text);
    advance(lx);
}

void tg_lex_next(tg_lexer *lx)
{
    tg_token *t = &lx->tok;
    if (t->kind == TK_ERROR && lx->d->set)
        return;
    for (;;) {
        int c = peekc(lx, 0);
        if (c == ' ' || c == '\t' || c == '\r') {
            advance(lx);
        } else if (c == '#') {
            while (peekc(lx, 0) >= 0 && peekc(lx, 0) != '\n')
                advance(lx);
        } else {
            break;
        }
    }
    memset(t, 0, sizeof *t);
    t->loc.line = lx->line;
    t->loc.col = lx->col;
    t->text = lx->src + lx->pos;
    int c = peekc(lx, 0);
    if (c < 0) {
        t->kind = TK_EOF;
    } else if (c == '\n') {
        t->kind = TK_NEWLINE;
        t->len = 1;
        advance(lx);
    } else if (is_digit(c) || (c == '.' && is_digit(peekc(lx, 1)))) {
        t->kind = TK_NUMBER;
        lex_number(lx, t);
    } else if (is_alpha(c)) {
        t->kind = TK_IDENT;
        while (is_alpha(peekc(lx, 0)) || is_digit(peekc(lx, 0)))
            advance(lx);
        t->len = (size_t)(lx->src + lx->pos - t->text);
    } else if (c == '"') {
        t->kind = TK_STRING;
        lex_string(lx, t);
    } else if (c && strchr("()[],:=+-*/^", c)) {
        t->kind = TK_PUNCT;
        t->punct = (char)c;
        t->len = 1;
        advance(lx);
    } else {
        if (c >= 32 && c < 127)
            tg_diag_at(lx->d, t->loc, "unexpected character '%c'", c);
        else
            tg_diag_at(lx->d, t->loc, "unexpected byte 0x%02x (specs are ASCII)", c);
        t->kind = TK_ERROR;
    }
}

int tg_tok_is(const tg_token *t, char punct)
{
    return t->kind == TK_PUNCT && t->punct == punct;
}

int tg_tok_word(const tg_token *t, const char *word)
{
    return t->kind == TK_IDENT && strlen(word) == t->len &&
           memcmp(t->text, word, t->len) == 0;
}

void tg_tok_str(const tg_token *t, char *buf, size_t size)
{
    switch (t->kind) {
    case TK_EOF: snprintf(buf, size, "end of file"); return;
    case TK_NEWLINE: snprintf(buf, size, "end of line"); return;
    default: break;
    }
    size_t n = t->len < size - 1 ? t->len : size - 1;
    if (n > 32)
        n = 32;
    memcpy(buf, t->text, n);
    buf[n] = 0;
}
