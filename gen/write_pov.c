/* write_pov.c - POV-Ray include file: one mesh2 with exact normals and uv,
 * and with --thickness the printable solid as a second mesh2.
 *
 * Writes "#declare Toric_NAME = mesh2 { ... }" plus a few plain numbers
 * about it (bounding box, closed), and given a shell "#declare
 * Toric_NAME_Solid = mesh2 { ... inside_vector ... }": the solid that
 * stl --thickness writes (same points, same faces, same refusals), flat
 * shaded, closed, for CSG.  Everything sits inside an include guard,
 * "#ifndef (Toric_NAME_Inc)", whose value is the including scene's
 * version: the file sets #version 3.7 and restores that at its end.  No
 * texture, no camera: the include is a shape, in the paper's units and
 * where the paper puts it.
 *
 * Points go through tg_pov_point, which writes the paper's (x, y, z) as
 * POV-Ray's <x, z, y> (pov.h).  The swap reverses the sense of rotation of
 * coordinate triples, so every face is written as (a, c, b): in POV-Ray
 * coordinates vcross(B-A, C-A) then points along the face's normal, as
 * (b-a) x (c-a) did in the paper's. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pov.h"
#include "shell.h"
#include "toric.h"

/* inside_vector: any direction that no edge is parallel to. POV-Ray decides
 * "inside" by the parity of a ray's crossings along it. */
static const double inside_dir[3] = {0.2718281828, 0.5772156649, 0.7937005259};

void tg_pov_point(tg_out *o, const double p[3], double scale)
{
    double q[3];
    tg_pov_frame(p, scale, q);
    tg_out_str(o, "<");
    tg_out_double(o, q[0]);
    tg_out_str(o, ", ");
    tg_out_double(o, q[1]);
    tg_out_str(o, ", ");
    tg_out_double(o, q[2]);
    tg_out_str(o, ">");
}

/* "<a, b>" or "<a, b, c>" into the buffer. */
static void buf_vector(tg_buf *b, const double *v, int dim)
{
    tg_buf_bytes(b, "<", 1);
    for (int k = 0; k < dim; k++) {
        if (k)
            tg_buf_bytes(b, ", ", 2);
        tg_buf_double(b, v[k]);
    }
    tg_buf_bytes(b, ">", 1);
}

void tg_pov_ident(char *buf, size_t size, const char *name)
{
    tg_ident(buf, size, "Toric_", name);
}

/* One "//" comment line; newlines inside text would end the comment, so
 * they become spaces. */
static void put_comment(tg_out *o, const char *prefix, const char *text)
{
    tg_out_str(o, "// ");
    tg_out_str(o, prefix);
    for (const char *c = text; *c; c++)
        tg_out_bytes(o, (*c == '\n' || *c == '\r') ? " " : c, 1);
    tg_out_str(o, "\n");
}

/* The comment lines saying what the file holds, then the opening of the
 * include guard and the version it needs, then the plain numbers. */
static void put_header(tg_out *o, const tg_surface *s, const tg_mesh *m, int offset,
                       const tg_topology *t, const tg_shell *sh,
                       const tg_write_options *opt, const char *id)
{
    double scale = opt->scale;
    char desc[2048];
    tg_surface_describe(s, desc, sizeof desc);
    tg_out_printf(o, "// %s.inc - POV-Ray mesh2 written by toricgen; do not edit.\n", s->name);
    if (s->title[0])
        put_comment(o, "", s->title);
    put_comment(o, "X = ", desc);
    tg_out_str(o,
        "// Paper coordinates (x, y, z), right-handed and z up, are written as\n"
        "// <x, z, y> for POV-Ray's left-handed, y-up frame: the same shape, not\n"
        "// its mirror image.  Normals are the exact unit normals of the surface\n"
        "// (singular points: the limit normal of each triangle); uv are the\n"
        "// domain parameters scaled to [0,1]^2.  No texture.\n");
    tg_out_printf(o, "// %u vertices, %u triangles, Euler characteristic %ld, %s, %s.\n",
                  m->nverts, m->nfaces, t->euler,
                  t->closed ? "closed" : "with boundary",
                  t->orientable ? "orientable" : "non-orientable");
    if (m->res[0]) {
        tg_out_printf(o, "// Resolution %d x %d", m->res[0], m->res[1]);
    } else {
        tg_out_str(o, "// Adaptive, chord error at most ");
        tg_out_double(o, m->tolerance);
        tg_out_str(o, " of the size");
    }
    if (scale != 1) {
        tg_out_str(o, ", scale ");
        tg_out_double(o, scale);
    }
    tg_out_str(o, ".\n");
    if (sh || offset) {
        tg_out_printf(o, "// %s_Solid: the printable solid of 'toricgen stl --thickness ", id);
        tg_out_double(o, opt->thickness);
        if (offset)
            tg_out_str(o, "',\n// the offset solid (every point within half the thickness of the "
                          "surface),\n// closed and flat-shaded, usable in CSG.\n");
        else
            tg_out_printf(o, "',\n// a %s shell, closed and flat-shaded, usable in CSG.\n",
                          tg_shell_kind_name(sh->kind));
    }
    tg_out_printf(o, "// Included twice, it is read once (guard %s_Inc); it keeps the\n"
                     "// including scene's #version, which it restores at its end.\n"
                     "#ifndef (%s_Inc)\n#declare %s_Inc = version;\n#version 3.7;\n",
                  id, id, id);
    tg_out_printf(o, "#declare %s_Min = ", id);
    tg_pov_point(o, t->bbox, scale);
    tg_out_printf(o, ";\n#declare %s_Max = ", id);
    tg_pov_point(o, t->bbox + 3, scale);
    tg_out_printf(o, ";\n#declare %s_Closed = %d;\n", id, t->closed ? 1 : 0);
}

/* "  KEYWORD {\n    COUNT" */
static void buf_block(tg_buf *b, const char *kw, uint32_t n)
{
    tg_buf_bytes(b, "  ", 2);
    tg_buf_str(b, kw);
    tg_buf_bytes(b, " {\n    ", 7);
    tg_buf_u32(b, n);
}

/* vertex_vectors, normal_vectors or uv_vectors: n entries of dim numbers
 * (3: paper points, written in POV-Ray's frame). */
static void put_vectors(tg_buf *b, const char *kw, const double *v, uint32_t n,
                        int dim, double scale)
{
    buf_block(b, kw, n);
    for (uint32_t i = 0; i < n; i++) {
        double q[3];
        tg_buf_bytes(b, ",\n    ", 6);
        if (dim == 3)
            tg_pov_frame(v + 3 * (size_t)i, scale, q);
        buf_vector(b, dim == 3 ? q : v + 2 * (size_t)i, dim);
    }
    tg_buf_bytes(b, "\n  }\n", 5);
}

/* face_indices, normal_indices or uv_indices, each face as (a, c, b). */
static void put_indices(tg_buf *b, const char *kw, const uint32_t *idx, uint32_t nfaces)
{
    buf_block(b, kw, nfaces);
    for (uint32_t f = 0; f < nfaces; f++) {
        const uint32_t *t = idx + 3 * (size_t)f;
        tg_buf_bytes(b, ",\n    <", 7);
        tg_buf_u32(b, t[0]);
        tg_buf_bytes(b, ", ", 2);
        tg_buf_u32(b, t[2]);
        tg_buf_bytes(b, ", ", 2);
        tg_buf_u32(b, t[1]);
        tg_buf_bytes(b, ">", 1);
    }
    tg_buf_bytes(b, "\n  }\n", 5);
}

/* "inside_vector <...>" for a closed mesh, then the mesh2's closing brace. */
static void put_inside(tg_buf *b, int closed)
{
    if (closed) {
        double q[3];
        tg_buf_str(b, "  inside_vector ");
        tg_pov_frame(inside_dir, 1.0, q);
        buf_vector(b, q, 3);
        tg_buf_str(b, "\n");
    }
    tg_buf_str(b, "}\n");
}

/* Checks what the writer relies on; the builder guarantees it, a corrupt
 * mesh must still not produce a file POV-Ray rejects. */
static int check_mesh(const tg_mesh *m, tg_diag *d)
{
    if (!m || m->nverts == 0 || m->nfaces == 0 || m->nattrs == 0) {
        tg_diag_plain(d, "pov: empty mesh");
        return -1;
    }
    for (size_t i = 0; i < 3 * (size_t)m->nfaces; i++) {
        if (m->tri[i] >= m->nverts || m->tri_attr[i] >= m->nattrs) {
            tg_diag_plain(d, "pov: face %zu refers to a missing vertex", i / 3);
            return -1;
        }
    }
    return 0;
}

/* The surface: "#declare Toric_NAME = mesh2 {...}" with exact normals and
 * uv, inside_vector when it is closed. */
static void put_surface(tg_buf *b, const tg_mesh *m, const tg_topology *t,
                        double scale, const char *id)
{
    tg_buf_str(b, "#declare ");
    tg_buf_str(b, id);
    tg_buf_str(b, " = mesh2 {\n");
    put_vectors(b, "vertex_vectors", m->pos, m->nverts, 3, scale);
    put_vectors(b, "normal_vectors", m->normal, m->nattrs, 3, 1.0);
    put_vectors(b, "uv_vectors", m->uv, m->nattrs, 2, 1.0);
    put_indices(b, "face_indices", m->tri, m->nfaces);
    put_indices(b, "normal_indices", m->tri_attr, m->nfaces);
    put_indices(b, "uv_indices", m->tri_attr, m->nfaces);
    put_inside(b, t->closed);
}

/* The printable solid of stl --thickness: "#declare Toric_NAME_Solid =
 * mesh2 {...}", the shell's points and faces (closed, counter-clockwise
 * seen from outside), flat-shaded like the STL, always with inside_vector.
 * A hollow shell at thickness 0 is its outer sheet alone, on the (v,+)
 * points.  -1: no memory. */
static int put_solid(tg_buf *b, const tg_mesh *m, const tg_shell *sh,
                     const tg_write_options *opt, const char *id)
{
    int outer = sh->kind == TG_SHELL_HOLLOW && opt->thickness == 0;
    uint32_t nf = outer ? sh->nsurf : sh->nfaces;
    uint32_t np = outer ? sh->nverts : 2 * sh->nverts;     /* the points nf uses */
    double *p = malloc(3 * (size_t)np * sizeof *p);
    if (!p)
        return -1;
    for (uint32_t i = 0; i < np; i++)
        tg_shell_point(sh, m, i, opt->scale, opt->thickness, p + 3 * (size_t)i);
    tg_buf_str(b, "#declare ");
    tg_buf_str(b, id);
    tg_buf_str(b, "_Solid = mesh2 {\n");
    put_vectors(b, "vertex_vectors", p, np, 3, 1.0);
    put_indices(b, "face_indices", sh->tri, nf);
    put_inside(b, 1);
    free(p);
    return 0;
}

/* The offset solid as "#declare Toric_NAME_Solid = mesh2 {...}" (its
 * points are scaled already). */
static void put_offset(tg_buf *b, const tg_mesh *solid, const char *id)
{
    tg_buf_str(b, "#declare ");
    tg_buf_str(b, id);
    tg_buf_str(b, "_Solid = mesh2 {\n");
    put_vectors(b, "vertex_vectors", solid->pos, solid->nverts, 3, 1.0);
    put_indices(b, "face_indices", solid->tri, solid->nfaces);
    put_inside(b, 1);
}

/* The whole include: header, then inside the guard Toric_NAME_Inc (which
 * keeps the including scene's version, restored at the end) the numbers,
 * the surface and, given sh or offset (at most one), the solid. */
static int write_inc(tg_out *o, const tg_surface *s, const tg_mesh *m,
                     const tg_topology *t, const tg_shell *sh, const tg_mesh *offset,
                     const tg_write_options *opt, tg_diag *d)
{
    char id[96];
    if (check_mesh(m, d) != 0)
        return -1;
    if (!(opt->scale > 0)) {
        tg_diag_plain(d, "pov: scale must be positive");
        return -1;
    }
    tg_pov_ident(id, sizeof id, s->name);
    put_header(o, s, m, offset != NULL, t, sh, opt, id);
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    put_surface(b, m, t, opt->scale, id);
    int rc = sh ? put_solid(b, m, sh, opt, id) : 0;
    if (offset)
        put_offset(b, offset, id);
    tg_buf_flush(b);
    free(b);
    tg_out_printf(o, "#version %s_Inc;\n#end // %s_Inc\n", id, id);
    if (rc)
        tg_diag_plain(d, "out of memory");
    else if (o->failed)
        tg_diag_plain(d, "pov: write failed");
    return rc || o->failed ? -1 : 0;
}

int tg_write_pov(tg_out *o, const tg_surface *s, const tg_mesh *m,
                 const tg_topology *t, const tg_write_options *opt,
                 tg_diag *d)
{
    return write_inc(o, s, m, t, NULL, NULL, opt, d);
}

int tg_write_pov_offset(tg_out *o, const tg_surface *s, const tg_mesh *m,
                        const tg_topology *t, const tg_mesh *solid,
                        const tg_write_options *opt, tg_diag *d)
{
    return write_inc(o, s, m, t, NULL, solid, opt, d);
}

int tg_write_pov_solid(tg_out *o, const tg_surface *s, const tg_mesh *m,
                       const tg_topology *t, const tg_shell *sh,
                       const tg_thickness *th, const tg_write_options *opt,
                       tg_diag *d)
{
    if (tg_check_thickness(s, sh, th, opt, d))
        return -1;
    return write_inc(o, s, m, t, sh, NULL, opt, d);
}
