/* lex.h - tokens of the spec language.
 *
 * Line-oriented: NEWLINE is a token, '#' starts a comment.  The lexer never
 * reads past the given length and accepts only printable ASCII outside
 * comments and strings. */
#ifndef TG_LEX_H
#define TG_LEX_H

#include <stddef.h>

#include "diag.h"

typedef enum {
    TK_EOF,
    TK_NEWLINE,
    TK_NUMBER,
    TK_IDENT,
    TK_STRING,
    TK_PUNCT,               /* one of ( ) [ ] , : = + - * / ^ */
    TK_ERROR,               /* the lexer has reported into its tg_diag */
} tg_tok_kind;

typedef struct {
    tg_tok_kind kind;
    tg_loc loc;
    const char *text;       /* points into the source */
    size_t len;
    double number;          /* TK_NUMBER */
    int integral;           /* TK_NUMBER written without '.' or exponent */
    char punct;             /* TK_PUNCT */
} tg_token;

typedef struct {
    const char *src;
    size_t len, pos;
    int line, col;
    tg_token tok;           /* current token */
    tg_diag *d;
} tg_lexer;

void tg_lex_init(tg_lexer *lx, const char *src, size_t len, tg_diag *d);
/* Advances to the next token (into lx->tok). */
void tg_lex_next(tg_lexer *lx);

int tg_tok_is(const tg_token *t, char punct);
int tg_tok_word(const tg_token *t, const char *word);
/* Copies the token text, truncated, for messages. */
void tg_tok_str(const tg_token *t, char *buf, size_t size);

#endif
