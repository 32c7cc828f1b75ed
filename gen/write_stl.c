/* write_stl.c - binary STL: the surface's triangles, or the printable solid.
 *
 * Without --thickness: the mesh triangles as they are (an open surface is
 * not a solid; a closed one is).  With --thickness H: the solid of shell.h,
 * H in the scaled units; rejected beyond the safe range and for surfaces
 * that cross themselves, so a slicer never receives a broken solid.
 * Facets run counter-clockwise seen from outside, facet normals are
 * recomputed from the written (float) corners. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom.h"
#include "out.h"
#include "shell.h"
#include "toric.h"

static void put_u32(unsigned char *b, uint32_t x)
{
    b[0] = (unsigned char)(x & 0xff);
    b[1] = (unsigned char)((x >> 8) & 0xff);
    b[2] = (unsigned char)((x >> 16) & 0xff);
    b[3] = (unsigned char)((x >> 24) & 0xff);
}

static void put_f32(unsigned char *b, float f)
{
    uint32_t x;
    memcpy(&x, &f, sizeof x);
    put_u32(b, x);
}

/* One 50-byte facet from three corners (p[3 * k + i]: coordinate i of
 * corner k). */
static void put_facet(tg_buf *o, const double *p)
{
    unsigned char b[50];
    float c[3][3];
    double w[3][3], n[3];
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++) {
            c[k][i] = (float)p[3 * k + i];
            w[k][i] = c[k][i];
        }
    tri_normal(w[0], w[1], w[2], n);
    for (int i = 0; i < 3; i++)
        put_f32(b + 4 * i, (float)n[i]);
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            put_f32(b + 12 + 12 * k + 4 * i, c[k][i]);
    b[48] = b[49] = 0;
    tg_buf_bytes(o, (const char *)b, sizeof b);
}

/* The 80-byte header; never starts with "solid" (that marks ASCII STL). */
static void put_header(tg_out *o, const tg_surface *s, uint32_t nfacets,
                       const char *what)
{
    unsigned char h[84];
    char text[81];
    memset(h, 0, sizeof h);
    snprintf(text, sizeof text, "toricgen %s: %s", s->name, what);
    memcpy(h, text, strlen(text));
    put_u32(h + 80, nfacets);
    tg_out_bytes(o, h, sizeof h);
}

static int check_scale(double scale, tg_diag *d)
{
    if (scale > 0 && isfinite(scale))
        return 0;
    tg_diag_plain(d, "--scale must be a positive number");
    return -1;
}

static int finish(tg_out *o, tg_diag *d)
{
    if (!o->failed)
        return 0;
    tg_diag_plain(d, "stl: write failed");
    return -1;
}

/* The faces of m as they are, at scale, after a header saying what they
 * are. */
static int put_mesh(tg_out *o, const tg_surface *s, const tg_mesh *m, double scale,
                    const char *what, tg_diag *d)
{
    put_header(o, s, m->nfaces, what);
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    for (uint32_t f = 0; f < m->nfaces; f++) {
        double p[9];
        for (size_t k = 0; k < 3; k++)
            for (size_t i = 0; i < 3; i++)
                p[3 * k + i] = scale * m->pos[3 * (size_t)m->tri[3 * (size_t)f + k] + i];
        put_facet(b, p);
    }
    tg_buf_flush(b);
    free(b);
    return finish(o, d);
}

int tg_write_stl_surface(tg_out *o, const tg_surface *s, const tg_mesh *m,
                         const tg_topology *t, double scale, tg_diag *d)
{
    if (check_scale(scale, d))
        return -1;
    return put_mesh(o, s, m, scale, t->closed ? "closed surface" : "open surface (not a solid)", d);
}

int tg_write_stl_offset(tg_out *o, const tg_surface *s, const tg_mesh *solid,
                        double thickness, tg_diag *d)
{
    char h[32], what[64];
    tg_fmt_double(h, thickness);
    snprintf(what, sizeof what, "offset solid, thickness %s", h);
    return put_mesh(o, s, solid, 1, what, d);
}

/* Rejects a display-only shell, and a thickness outside the safe range
 * with the range in the message (shell.h: also the rules of pov). */
int tg_check_thickness(const tg_surface *s, const tg_shell *sh, const tg_thickness *th,
                       const tg_write_options *opt, tg_diag *d)
{
    tg_shell_kind kind = sh->kind;
    double h = opt->thickness, lim = opt->scale * th->limit;
    char a[32], b[32], c[32];
    tg_fmt_double(a, h);
    tg_fmt_double(b, lim);
    tg_fmt_double(c, opt->scale);
    if (kind == TG_SHELL_DISPLAY) {
        tg_diag_plain(d, "%s: no solid can be printed from this surface: it %s "
                         "(write it without --thickness for display)",
                      s->name, sh->why ? sh->why : "crosses itself");
        return -1;
    }
    if (!isfinite(h) || h < 0 || (h == 0 && kind != TG_SHELL_HOLLOW) || !(h < lim)) {
        tg_diag_plain(d, "--thickness %s is outside the safe range %s thickness < %s "
                         "for --scale %s (%s surface: the offset may not reach the "
                         "smallest radius of curvature on its side; --solid offset makes "
                         "the solid of every point within thickness/2 instead)",
                      a, kind == TG_SHELL_HOLLOW ? "0 <=" : "0 <", b, c,
                      tg_shell_kind_name(kind));
        return -1;
    }
    return 0;
}

int tg_write_stl_solid(tg_out *o, const tg_surface *s, const tg_mesh *m,
                       const tg_shell *sh, const tg_thickness *th,
                       const tg_write_options *opt, tg_diag *d)
{
    uint32_t nf;
    if (check_scale(opt->scale, d) || tg_check_thickness(s, sh, th, opt, d))
        return -1;
    /* a solid closed surface is its outer sheet alone */
    nf = sh->kind == TG_SHELL_HOLLOW && opt->thickness == 0 ? sh->nsurf : sh->nfaces;
    put_header(o, s, nf, sh->kind == TG_SHELL_HOLLOW && nf == sh->nsurf ? "solid"
                         : sh->kind == TG_SHELL_HOLLOW ? "hollow shell"
                         : "thickened solid");
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    for (uint32_t f = 0; f < nf; f++) {
        double p[9];
        for (size_t k = 0; k < 3; k++)
            tg_shell_point(sh, m, sh->tri[3 * (size_t)f + k], opt->scale,
                           opt->thickness, &p[3 * k]);
        put_facet(b, p);
    }
    tg_buf_flush(b);
    free(b);
    return finish(o, d);
}
