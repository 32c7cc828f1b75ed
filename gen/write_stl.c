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
#include <string.h>

#include "job.h"
#include "shell.h"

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
static void put_facet(tg_out *o, const double *p)
{
    unsigned char b[50];
    float c[3][3];
    double e1[3], e2[3], n[3], l;
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            c[k][i] = (float)p[3 * k + i];
    for (int i = 0; i < 3; i++) {
        e1[i] = (double)c[1][i] - (double)c[0][i];
        e2[i] = (double)c[2][i] - (double)c[0][i];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; i++)
        put_f32(b + 4 * i, l > 0 ? (float)(n[i] / l) : 0.0f);
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            put_f32(b + 12 + 12 * k + 4 * i, c[k][i]);
    b[48] = b[49] = 0;
    tg_out_bytes(o, b, sizeof b);
}

/* The 80-byte header; never starts with "solid" (that marks ASCII STL). */
static void put_header(tg_out *o, const tg_job *job, uint32_t nfacets,
                       const char *what)
{
    unsigned char h[84];
    char text[81];
    memset(h, 0, sizeof h);
    snprintf(text, sizeof text, "toricgen %s: %s", job->surf.name, what);
    memcpy(h, text, strlen(text));
    put_u32(h + 80, nfacets);
    tg_out_bytes(o, h, sizeof h);
}

static int write_surface(tg_out *o, const tg_job *job)
{
    const tg_mesh *m = job->mesh;
    put_header(o, job, m->nfaces,
               job->topo.closed ? "closed surface" : "open surface (not a solid)");
    for (uint32_t f = 0; f < m->nfaces; f++) {
        double p[9];
        for (size_t k = 0; k < 3; k++)
            for (size_t i = 0; i < 3; i++)
                p[3 * k + i] = job->scale * m->pos[3 * (size_t)m->tri[3 * (size_t)f + k] + i];
        put_facet(o, p);
    }
    return o->failed ? -1 : 0;
}

/* Rejects a thickness outside the safe range, with the range in the
 * message. */
static int check_thickness(const tg_job *job, const tg_shell *sh, tg_diag *d)
{
    tg_shell_kind kind = sh->kind;
    double h = job->thickness, lim = job->scale * tg_max_thickness(job, NULL, NULL);
    char a[32], b[32], c[32];
    tg_fmt_double(a, h);
    tg_fmt_double(b, lim);
    tg_fmt_double(c, job->scale);
    if (kind == TG_SHELL_DISPLAY) {
        tg_diag_plain(d, "%s: no solid can be printed from this surface: it %s "
                         "(write it without --thickness for display)",
                      job->surf.name, sh->why ? sh->why : "crosses itself");
        return -1;
    }
    if (!isfinite(h) || h < 0 || (h == 0 && kind != TG_SHELL_HOLLOW) || !(h < lim)) {
        tg_diag_plain(d, "--thickness %s is outside the safe range %s < thickness < %s "
                         "for --scale %s (%s surface: the offset may not reach the "
                         "smallest radius of curvature on its side)",
                      a, kind == TG_SHELL_HOLLOW ? "0 <=" : "0", b, c,
                      tg_shell_kind_name(kind));
        return -1;
    }
    return 0;
}

static int write_solid(tg_out *o, const tg_job *job, tg_diag *d)
{
    const tg_mesh *m = job->mesh;
    tg_shell sh;
    uint32_t nf;
    if (tg_shell_build(m, &job->topo, &sh, d) != 0)
        return -1;
    if (check_thickness(job, &sh, d) != 0) {
        tg_shell_free(&sh);
        return -1;
    }
    /* a solid closed surface is its outer sheet alone */
    nf = sh.kind == TG_SHELL_HOLLOW && job->thickness == 0 ? sh.nsurf : sh.nfaces;
    put_header(o, job, nf, sh.kind == TG_SHELL_HOLLOW && nf == sh.nsurf ? "solid"
                           : sh.kind == TG_SHELL_HOLLOW ? "hollow shell"
                           : "thickened solid");
    for (uint32_t f = 0; f < nf; f++) {
        double p[9];
        for (size_t k = 0; k < 3; k++)
            tg_shell_point(&sh, m, sh.tri[3 * (size_t)f + k], job->scale,
                           job->thickness, &p[3 * k]);
        put_facet(o, p);
    }
    tg_shell_free(&sh);
    return o->failed ? -1 : 0;
}

int tg_write_stl(tg_out *o, const tg_job *job, tg_diag *d)
{
    int rc;
    if (!job->mesh) {
        tg_diag_plain(d, "stl: no mesh");
        return -1;
    }
    if (!(job->scale > 0) || !isfinite(job->scale)) {
        tg_diag_plain(d, "--scale must be a positive number");
        return -1;
    }
    rc = job->has_thickness ? write_solid(o, job, d) : write_surface(o, job);
    if (rc != 0 && !d->set)
        tg_diag_plain(d, "stl: write failed");
    return rc;
}
