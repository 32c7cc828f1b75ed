/* write_obj.c - Wavefront OBJ: v, vt, vn and f v/vt/vn, for inspection in
 * other tools.  Positions are the mesh's vertices (one per surface point);
 * vt/vn are its attributes, so seams and poles keep their shading data. */
#include <stdlib.h>
#include <string.h>

#include "out.h"
#include "toric.h"

static void vec(tg_buf *b, const char *tag, const double *x, int n, double scale)
{
    tg_buf_str(b, tag);
    for (int i = 0; i < n; i++) {
        tg_buf_bytes(b, " ", 1);
        tg_buf_double(b, scale * x[i]);
    }
    tg_buf_bytes(b, "\n", 1);
}

/* "f v/a/a v/a/a v/a/a\n" from 0-based corners v[c], a[c]: one room check
 * for the line, and each attribute index formatted once for its two
 * places (a fixed 16-byte copy, as long as any index). */
static void put_face(tg_buf *b, const uint32_t *v, const uint32_t *a)
{
    char *p = tg_buf_room(b, 2 + 3 * (1 + 16 + 2 * (1 + 16)));
    *p++ = 'f';
    for (int c = 0; c < 3; c++) {
        char t[16] = {0};
        size_t n = tg_utoa(a[c] + 1, t);
        *p++ = ' ';
        p += tg_utoa(v[c] + 1, p);
        for (int r = 0; r < 2; r++) {
            *p++ = '/';
            memcpy(p, t, sizeof t);
            p += n;
        }
    }
    *p++ = '\n';
    tg_buf_end(b, p);
}

int tg_write_obj(tg_out *o, const tg_surface *s, const tg_mesh *m, double scale, tg_diag *d)
{
    tg_out_printf(o, "# %s: %u vertices, %u faces (toricgen)\n", s->name, m->nverts, m->nfaces);
    tg_out_printf(o, "o %s\n", s->name);
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    for (uint32_t v = 0; v < m->nverts; v++)
        vec(b, "v", m->pos + 3 * (size_t)v, 3, scale);
    for (uint32_t a = 0; a < m->nattrs; a++)
        vec(b, "vt", m->uv + 2 * (size_t)a, 2, 1);
    for (uint32_t a = 0; a < m->nattrs; a++)
        vec(b, "vn", m->normal + 3 * (size_t)a, 3, 1);
    for (uint32_t f = 0; f < m->nfaces; f++)
        put_face(b, m->tri + 3 * (size_t)f, m->tri_attr + 3 * (size_t)f);
    tg_buf_flush(b);
    free(b);
    if (o->failed) {
        tg_diag_plain(d, "obj: write failed");
        return -1;
    }
    return 0;
}
