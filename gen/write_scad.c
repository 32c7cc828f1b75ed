/* write_scad.c - an OpenSCAD library file for one surface.
 *
 * Defines, prefixed toric_NAME:
 *   module   toric_NAME(scale, thickness)       the solid (or display object)
 *   function toric_NAME_vnf(scale, thickness)   [points, faces], BOSL2 VNF
 *   function toric_NAME_max_thickness(scale)    the safe limit, exclusive
 * The thickness is applied inside OpenSCAD from the base points and unit
 * offset normals written here (points = scale * base +- thickness * dir,
 * plain vector arithmetic, no per-point function calls), so changing it
 * needs no rerun; the face lists are the shell's (shell.h) and know the
 * topology.  Faces are triangles, clockwise seen from outside (OpenSCAD's
 * order), one point or face per line.  Output is a pure function of the
 * inputs: numbers through tg_out_double, no time stamps, no paths but the
 * spec's file name. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "out.h"
#include "pieces.h"
#include "toric.h"

/* Largest m * 10^k <= x with m in a short list of round mantissas. */
static double nice_below(double x)
{
    static const double mant[] = {8, 6, 5, 4, 3, 2.5, 2, 1.5, 1.2, 1};
    double p;
    if (!(x > 0) || !isfinite(x))
        return 0;
    p = pow(10, floor(log10(x)));
    for (size_t i = 0; i < sizeof mant / sizeof mant[0]; i++)
        if (mant[i] * p <= x * (1 + 1e-12))
            return mant[i] * p;
    return p;
}

/* Default scale: --scale when given, else a round factor that makes the
 * largest extent about 60 units (mm). */
static double default_scale(const tg_topology *t, const tg_write_options *opt)
{
    double ext = 0;
    if (opt->has_scale)
        return opt->scale;
    for (int k = 0; k < 3; k++)
        if (t->bbox[3 + k] - t->bbox[k] > ext)
            ext = t->bbox[3 + k] - t->bbox[k];
    return ext > 0 ? nice_below(60 / ext) : 1;
}

/* Default thickness: --thickness when given; a solid for closed surfaces
 * and the bare surface for display; 1.2 mm for open ones, or less when
 * that would pass half the safe limit. */
static double default_thickness(const tg_write_options *opt, tg_shell_kind kind, double lim)
{
    double t;
    if (opt->has_thickness)
        return opt->thickness;
    if (kind == TG_SHELL_HOLLOW || kind == TG_SHELL_DISPLAY)
        return 0;
    t = nice_below(0.5 * lim);
    return t < 1.2 ? t : 1.2;
}

/* Spec file name without directories: generated files never carry paths. */
static const char *base_name(const char *path)
{
    const char *s = path ? strrchr(path, '/') : NULL;
    return s ? s + 1 : path ? path : "";
}

/* Text safe inside a // comment and an OpenSCAD string (no newline, quote
 * or backslash). */
static void put_plain(tg_out *o, const char *s)
{
    for (; *s; s++) {
        char c = *s;
        if (c == '\n' || c == '\r' || c == '"' || c == '\\')
            c = ' ';
        tg_out_bytes(o, &c, 1);
    }
}

static void put_vec3(tg_buf *b, const double *v)
{
    tg_buf_bytes(b, "[", 1);
    tg_buf_double(b, v[0]);
    tg_buf_bytes(b, ", ", 2);
    tg_buf_double(b, v[1]);
    tg_buf_bytes(b, ", ", 2);
    tg_buf_double(b, v[2]);
    tg_buf_bytes(b, "]", 1);
}

/* "_toric_NAME_WHAT" */
static void put_name(tg_buf *b, const char *id, const char *what)
{
    tg_buf_str(b, "_toric_");
    tg_buf_str(b, id);
    tg_buf_bytes(b, "_", 1);
    tg_buf_str(b, what);
}

/* "\nfunction _toric_NAME_WHAT() = [\n" */
static void put_function(tg_buf *b, const char *id, const char *what)
{
    tg_buf_str(b, "\nfunction ");
    put_name(b, id, what);
    tg_buf_str(b, "() = [\n");
}

/* function _toric_NAME_WHAT() = [ one vector per line ]; */
static void put_vectors(tg_buf *b, const char *id, const char *what,
                        const double *v, uint32_t n)
{
    put_function(b, id, what);
    for (uint32_t i = 0; i < n; i++) {
        put_vec3(b, &v[3 * (size_t)i]);
        tg_buf_bytes(b, i + 1 < n ? ",\n" : "\n", i + 1 < n ? 2 : 1);
    }
    tg_buf_str(b, "];\n");
}

/* Faces lo .. hi of tri (3 per face, counter-clockwise from outside),
 * reversed to OpenSCAD's clockwise order; mod (nonzero) folds point
 * indices into 0 .. mod-1. */
static void put_faces(tg_buf *b, const char *id, const char *what,
                      const uint32_t *tri, uint32_t lo, uint32_t hi, uint32_t mod)
{
    put_function(b, id, what);
    for (uint32_t f = lo; f < hi; f++) {
        const uint32_t *t = &tri[3 * (size_t)f];
        uint32_t i = t[0], j = t[2], k = t[1];
        if (mod)
            i %= mod, j %= mod, k %= mod;
        tg_buf_bytes(b, "[", 1);
        tg_buf_u32(b, i);
        tg_buf_bytes(b, ", ", 2);
        tg_buf_u32(b, j);
        tg_buf_bytes(b, ", ", 2);
        tg_buf_u32(b, k);
        tg_buf_bytes(b, f + 1 < hi ? "],\n" : "]\n", f + 1 < hi ? 3 : 2);
    }
    tg_buf_str(b, "];\n");
}

static const char *kind_text(tg_shell_kind k)
{
    switch (k) {
    case TG_SHELL_SLAB:
        return "// An open two-sided surface.  The solid is a slab: two offset sheets at\n"
               "// +-thickness/2 along the unit normal, joined by a wall along every boundary\n"
               "// curve.  Needs 0 < thickness < toric_@_max_thickness(scale); at thickness 0\n"
               "// toric_@_vnf returns the bare sheet (a VNF for BOSL2's tools, not a solid).\n";
    case TG_SHELL_ONESIDED:
        return "// An open one-sided surface (Moebius strip).  Its two offset sheets at\n"
               "// +-thickness/2 form one surface: the sheet above the core at phi + pi is the\n"
               "// sheet below it at phi, and they are glued there; one wall runs along the\n"
               "// boundary.  The solid's boundary is a torus.\n"
               "// Needs 0 < thickness < toric_@_max_thickness(scale); at thickness 0\n"
               "// toric_@_vnf returns the bare sheet (a VNF for BOSL2's tools, not a solid).\n";
    case TG_SHELL_HOLLOW:
        return "// A closed surface.  thickness = 0 gives the solid it bounds; thickness > 0 a\n"
               "// hollow shell: the surface outside and an inner wall offset inward by\n"
               "// thickness (two shells).  Needs 0 <= thickness < toric_@_max_thickness(scale).\n"
               "// drain = D > 0 (module only, needs thickness > 0) cuts a hole of diameter D\n"
               "// through the wall at the lowest point, along the normal there, so that the\n"
               "// print is one part (a CGAL difference(): slower to render than the polyhedron).\n";
    case TG_SHELL_DISPLAY:
        return "// NOT PRINTABLE AS A SOLID: no polyhedron of this surface bounds a solid (a\n"
               "// full render or a slicer will fail on it).  For display only: thickness = 0\n"
               "// is the bare surface, thickness > 0 two offset sheets at +-thickness/2 (they\n"
               "// cross where the surface does); limit toric_@_max_thickness(scale).\n";
    }
    return "";
}

/* text with every '@' replaced by id. */
static void put_with_id(tg_out *o, const char *text, const char *id)
{
    for (const char *at; (at = strchr(text, '@')) != NULL; text = at + 1) {
        tg_out_bytes(o, text, (size_t)(at - text));
        tg_out_str(o, id);
    }
    tg_out_str(o, text);
}

/* The parts the header describes. */
typedef struct {
    const tg_surface *surf;
    const tg_topology *topo;
    const tg_shell *sh;
    const tg_thickness *th;
    const tg_scad_coarse *coarse;   /* NULL: no coarse level */
    const tg_scad_print *print;     /* NULL: no printable union */
    const char *spec_path;
} scad_parts;

static void put_header(tg_out *o, const scad_parts *p, const char *id, double s, double t)
{
    const tg_shell *sh = p->sh;
    const tg_thickness *th = p->th;
    const tg_topology *topo = p->topo;
    char desc[1024];
    tg_out_printf(o, "// %s.scad - ", id);
    put_plain(o, p->surf->title[0] ? p->surf->title : p->surf->name);
    tg_out_str(o, "\n// OpenSCAD library written by toricgen from ");
    put_plain(o, base_name(p->spec_path));
    tg_out_str(o, "; regenerate rather than edit.\n//\n// Usage:\n");
    tg_out_printf(o, "//   use <%s.scad>\n//   toric_%s(scale = ", id, id);
    tg_out_double(o, s);
    tg_out_str(o, ", thickness = ");
    tg_out_double(o, t);
    tg_out_printf(o, ");\n//   vnf = toric_%s_vnf(scale, thickness);  // [points, faces], BOSL2 VNF\n", id);
    if (p->sh->kind == TG_SHELL_HOLLOW)
        tg_out_printf(o, "//   toric_%s(scale, thickness, drain = 3);  // a 3 mm drain hole at the bottom\n", id);
    if (p->coarse)
        tg_out_printf(o, "//   vnf = toric_%s_coarse_vnf(scale, thickness);  // %lu triangles thickened, for vnf_validate\n",
                      id, (unsigned long)p->coarse->shell->nfaces);
    if (p->print)
        tg_out_printf(o, "//   toric_%s_print(scale, thickness, ball = 0);  // printable: a union of slabs and balls\n"
                         "//   echo(toric_%s_thickening_limit(scale));  // where its cavities or holes close\n",
                      id, id);
    tg_out_printf(o, "//   echo(toric_%s_max_thickness(scale));\n//\n", id);
    tg_out_str(o, "// scale multiplies the paper's coordinates; thickness is in the scaled units\n"
                  "// (mm).  Faces are clockwise seen from outside.\n");
    if (!p->print || sh->kind != TG_SHELL_DISPLAY)
        put_with_id(o, kind_text(sh->kind), id);
    if (p->print)
        put_with_id(o, sh->kind == TG_SHELL_DISPLAY
                           ? "// PRINTABLE AS A UNION: no single offset of this surface is a solid, so\n"
                             "// toric_@(scale, thickness > 0) is toric_@_print(scale, thickness), a union()\n"
                             "// of slabs and balls (below); thickness = 0 is the bare surface.\n"
                             "// toric_@_vnf(scale, thickness > 0) gives two offset sheets at +-thickness/2\n"
                             "// (they cross where the surface does): for display, not a solid; limit\n"
                             "// toric_@_max_thickness(scale).\n"
                           : "// From toric_@_max_thickness(scale) on (a limit that a singular point keeps\n"
                             "// small), toric_@(scale, thickness) is toric_@_print(scale, thickness): a\n"
                             "// union() of slabs and balls (below), valid up to\n"
                             "// toric_@_print_max_thickness(scale).\n",
                    id);
    if (sh->why) {
        tg_out_str(o, "// Why: the surface ");
        tg_out_str(o, sh->why);
        tg_out_str(o, ".\n");  /* one line: the reasons are short */
    }
    tg_out_str(o, "// Safe thickness: no offset may reach the smallest principal radius of\n"
                  "// curvature on the side it goes to; at scale 1 the limit is ");
    tg_out_double(o, th->curvature);
    tg_out_str(o, th->mesh_dependent
                      ? ".\n// The surface has singular points (curvature unbounded there), so the limit is\n"
                        "// taken at the mesh vertices and holds for this mesh only.\n"
                      : ".\n");
    if (th->flip < th->curvature) {
        tg_out_str(o, "// This mesh is coarser than the bending: one of its faces would turn over at\n// ");
        tg_out_double(o, th->flip);
        tg_out_str(o, ", which is the limit used here (a finer --res raises it).\n");
    }
    tg_surface_describe(p->surf, desc, sizeof desc);
    tg_out_str(o, "//\n// Surface: ");
    put_plain(o, desc);
    tg_out_printf(o, "\n// Mesh: %lu vertices, %lu triangles, euler %ld, %d boundary curve(s), %s.\n",
                  (unsigned long)topo->vertices, (unsigned long)topo->faces,
                  topo->euler, topo->boundary_components,
                  topo->orientable ? "orientable" : "one-sided");
    tg_out_printf(o, "// Solid: %lu points, %lu triangles (%s).\n",
                  (unsigned long)(2 * sh->nverts), (unsigned long)sh->nfaces,
                  tg_shell_kind_name(sh->kind));
}

/* The assert guarding the safe range; lo_ok: thickness 0 allowed. */
static void put_assert(tg_out *o, const char *id, int lo_ok)
{
    tg_out_str(o, "    assert(is_num(scale) && scale > 0,\n");
    tg_out_printf(o, "           str(\"toric_%s: scale = \", scale, \" must be a positive number\"))\n", id);
    tg_out_printf(o, "    assert(is_num(thickness) && thickness %s 0 && thickness < toric_%s_max_thickness(scale),\n",
                  lo_ok ? ">=" : ">", id);
    tg_out_printf(o, "           str(\"toric_%s: thickness = \", thickness, \" is outside the safe range %s\",\n"
                     "               toric_%s_max_thickness(scale), \" at scale = \", scale,\n"
                     "               \" (the offset would reach the smallest radius of curvature)\"))\n",
                  id, lo_ok ? "0 <= thickness < " : "0 < thickness < ", id);
}

/* The limit constant and function. */
static void put_limit(tg_out *o, const char *id, double lim, double s)
{
    tg_out_printf(o, "\n// Safe thickness at scale 1 (exclusive); multiply by scale.\n"
                     "toric_%s_max_thickness = ", id);
    tg_out_double(o, lim);
    tg_out_printf(o, ";\n\nfunction toric_%s_max_thickness(scale = ", id);
    tg_out_double(o, s);
    tg_out_printf(o, ") = scale * toric_%s_max_thickness;\n", id);
}

/* "(scale = S, thickness = T" of a signature, left open for more. */
static void put_defaults(tg_out *o, double s, double t)
{
    tg_out_str(o, "(scale = ");
    tg_out_double(o, s);
    tg_out_str(o, ", thickness = ");
    tg_out_double(o, t);
}

/* The lowest base point (smallest z, first index on ties) and its unit
 * outward normal at scale 1: where a drain hole goes. */
static void put_drain_site(tg_buf *b, const char *id, const tg_mesh *m, const tg_shell *sh)
{
    uint32_t lo = 0;
    for (uint32_t v = 1; v < m->nverts; v++)
        if (m->pos[3 * (size_t)v + 2] < m->pos[3 * (size_t)lo + 2])
            lo = v;
    const double *a = &sh->dir[3 * ((size_t)sh->nverts + lo)];
    double n[3] = {-a[0], -a[1], -a[2]};    /* (v,-) is -n for a hollow shell */
    tg_buf_str(b, "\n// Drain hole site: the lowest point of the surface and its outward normal.\n");
    put_name(b, id, "drain_point = ");
    put_vec3(b, &m->pos[3 * (size_t)lo]);
    tg_buf_str(b, ";\n");
    put_name(b, id, "drain_normal = ");
    put_vec3(b, n);
    tg_buf_str(b, ";\n");
}

/* The drain of a hollow shell: a cylinder of diameter drain along the
 * inward normal at the lowest point, from drain below the outer surface to
 * drain/2 past the inner wall (which covers the wall's rise across the
 * hole wherever its radius of curvature is at least drain/4). */
static void put_drain_module(tg_out *o, const char *id)
{
    tg_out_printf(o, "\nmodule _toric_%s_drain(scale, thickness, drain) {\n"
                     "    a = -_toric_%s_drain_normal;\n"
                     "    translate(scale * _toric_%s_drain_point)\n"
                     "        rotate([0, acos(a[2]), atan2(a[1], a[0])])\n"
                     "            translate([0, 0, -drain])\n"
                     "                cylinder(d = drain, h = thickness + 1.5 * drain, $fn = 48);\n}\n",
                  id, id, id);
}

/* The module: the polyhedron, with a drain hole cut for hollow shells; an
 * open surface refuses thickness 0 (its bare sheet is no solid). */
static void put_module(tg_out *o, const char *id, const tg_shell *sh, double s, double t,
                       int print)
{
    int hollow = sh->kind == TG_SHELL_HOLLOW;
    tg_out_printf(o, "\nmodule toric_%s", id);
    put_defaults(o, s, t);
    tg_out_printf(o, "%s) {\n", hollow ? ", drain = 0" : "");
    if (print && sh->kind == TG_SHELL_DISPLAY)
        tg_out_printf(o, "    if (is_num(thickness) && thickness > 0)\n"
                         "        toric_%s_print(scale, thickness);\n    else {\n", id);
    else if (print)
        tg_out_printf(o, "    if (is_num(thickness) && thickness > 0 && !(thickness < toric_%s_max_thickness(scale)))\n"
                         "        toric_%s_print(scale, thickness);\n    else {\n", id, id);
    if (sh->kind == TG_SHELL_SLAB || sh->kind == TG_SHELL_ONESIDED)
        tg_out_printf(o, "    assert(thickness != 0,\n"
                         "           str(\"toric_%s: thickness = 0 is the bare sheet, which is not a solid: \",\n"
                         "               \"toric_%s_vnf(scale, 0) returns its VNF (for BOSL2's vnf_* tools); \",\n"
                         "               \"a solid needs 0 < thickness < toric_%s_max_thickness(scale)\"));\n",
                      id, id, id);
    if (hollow)
        tg_out_printf(o, "    assert(is_num(drain) && drain >= 0 && (drain == 0 || thickness > 0),\n"
                         "           str(\"toric_%s: drain = \", drain, \" must be 0 (none) or a hole \",\n"
                         "               \"diameter > 0 through a hollow shell (thickness > 0)\"));\n", id);
    tg_out_printf(o, "    vnf = toric_%s_vnf(scale, thickness);\n", id);
    if (sh->kind == TG_SHELL_DISPLAY)
        tg_out_printf(o, "    echo(\"toric_%s: for display only, not printable as a solid: the surface %s\");\n",
                      id, sh->why ? sh->why : "crosses itself");
    if (hollow)
        tg_out_printf(o, "    if (drain > 0)\n"
                         "        difference() {\n"
                         "            polyhedron(points = vnf[0], faces = vnf[1], convexity = 10);\n"
                         "            _toric_%s_drain(scale, thickness, drain);\n"
                         "        }\n"
                         "    else\n    ", id);
    tg_out_str(o, "    polyhedron(points = vnf[0], faces = vnf[1], convexity = 10);\n");
    tg_out_str(o, print ? "    }\n}\n" : "}\n");
    if (hollow)
        put_drain_module(o, id);
}

/* The module and the vnf function: the points are computed by vector
 * arithmetic on whole lists (one C++ loop in OpenSCAD each), which is what
 * keeps the module as fast as a literal.  Thickness 0 is the bare surface
 * for every kind (the solid it bounds for a closed one). */
static void put_code(tg_out *o, const char *id, const tg_shell *sh,
                     double lim, double s, double t, int print)
{
    put_limit(o, id, lim, s);
    put_module(o, id, sh, s, t, print);
    tg_out_printf(o, "\nfunction toric_%s_vnf", id);
    put_defaults(o, s, t);
    tg_out_str(o, ") =\n");
    put_assert(o, id, 1);
    tg_out_printf(o, "    let (b = scale * _toric_%s_points())\n", id);
    switch (sh->kind) {
    case TG_SHELL_HOLLOW:
        tg_out_printf(o, "    thickness == 0 ? [b, _toric_%s_faces_outer()]\n"
                         "    : [concat(b, b - thickness * _toric_%s_normals()),\n"
                         "       concat(_toric_%s_faces_outer(), _toric_%s_faces_inner())];\n",
                      id, id, id, id);
        break;
    case TG_SHELL_DISPLAY:
        tg_out_printf(o, "    let (u = (thickness / 2) * _toric_%s_normals())\n"
                         "    thickness == 0 ? [b, _toric_%s_faces_surface()]\n"
                         "    : [concat(b + u, b - u), _toric_%s_faces()];\n", id, id, id);
        break;
    default:
        /* the bare sheet: the (v,+) sheet's faces on the base points */
        tg_out_printf(o, "    let (u = (thickness / 2) * _toric_%s_normals(), f = _toric_%s_faces())\n"
                         "    thickness == 0 ? [b, [for (i = [0 : %lu]) [for (k = f[i]) k %% %lu]]]\n"
                         "    : [concat(b + u, b - u), f];\n",
                      id, id, (unsigned long)sh->nsurf - 1, (unsigned long)sh->nverts);
        break;
    }
}

/* Unit offset normal per vertex, recovered from the shell's (v,-) offset
 * (which is -w u with w = 1/2, or 1 for a hollow shell). */
static void put_normals(tg_buf *b, const char *id, const tg_shell *sh)
{
    double w = sh->kind == TG_SHELL_HOLLOW ? 1 : 0.5;
    put_function(b, id, "normals");
    for (uint32_t v = 0; v < sh->nverts; v++) {
        const double *a = &sh->dir[3 * ((size_t)sh->nverts + v)];
        double u[3] = {-a[0] / w, -a[1] / w, -a[2] / w};
        put_vec3(b, u);
        tg_buf_bytes(b, v + 1 < sh->nverts ? ",\n" : "\n", v + 1 < sh->nverts ? 2 : 1);
    }
    tg_buf_str(b, "];\n");
}

/* A --thickness given to `toricgen scad` becomes the module's default, so
 * it must be safe (lim: the limit at the module's scale). */
static int check_range(const tg_write_options *opt, tg_shell_kind kind, double lim, tg_diag *d)
{
    double t = opt->thickness;
    int lo_ok = kind == TG_SHELL_HOLLOW || kind == TG_SHELL_DISPLAY;
    if (!opt->has_thickness)
        return 0;
    if (isfinite(t) && (t > 0 || (lo_ok && t == 0)) && t < lim)
        return 0;
    char a[32], b[32];
    tg_diag_plain(d, "--thickness %s is outside the safe range %s%s for this scale",
                  tg_fmt_double(a, t), lo_ok ? "0 <= thickness < " : "0 < thickness < ",
                  tg_fmt_double(b, lim));
    return -1;
}

/* The data functions of one level: points, normals, the drain site of a
 * hollow shell and the face lists. */
static void put_data(tg_buf *b, const char *id, const tg_mesh *m, const tg_shell *sh)
{
    put_vectors(b, id, "points", m->pos, m->nverts);
    put_normals(b, id, sh);
    if (sh->kind == TG_SHELL_HOLLOW) {
        put_drain_site(b, id, m, sh);
        put_faces(b, id, "faces_outer", sh->tri, 0, sh->nsurf, 0);
        put_faces(b, id, "faces_inner", sh->tri, sh->nsurf, sh->nsheet, 0);
    } else {
        if (sh->kind == TG_SHELL_DISPLAY)
            put_faces(b, id, "faces_surface", sh->tri, 0, sh->nsurf, sh->nverts);
        put_faces(b, id, "faces", sh->tri, 0, sh->nfaces, 0);
    }
}

/* The coarse level: the same functions and module named toric_NAME_coarse,
 * from the coarse mesh, with its own safe limit; its default thickness is
 * the fine one's when that is safe for it too. */
static void put_coarse(tg_out *o, tg_buf *b, const char *id, const tg_scad_coarse *c,
                       double sc, double h)
{
    char cid[TG_NAME_LEN + 8];
    const tg_shell *sh = c->shell;
    double lim = c->th->limit;
    tg_write_options none = tg_write_defaults();
    snprintf(cid, sizeof cid, "%s_coarse", id);
    if (!(h < sc * lim))
        h = default_thickness(&none, sh->kind, sc * lim);
    tg_out_printf(o, "\n// ---- Coarse level of detail: toric_%s_coarse, toric_%s_coarse_vnf ----\n"
                     "// The same surface from a mesh of chord error %g of its size: %lu vertices,\n"
                     "// %lu triangles (%lu thickened), for tools that are slow on many faces,\n"
                     "// such as BOSL2's vnf_validate (quadratic in the face count).\n",
                  id, id, TG_SCAD_COARSE_TOLERANCE, (unsigned long)c->mesh->nverts,
                  (unsigned long)sh->nsurf, (unsigned long)sh->nfaces);
    put_code(o, cid, sh, lim, sc, h, 0);
    tg_buf_init(b, o);
    put_data(b, cid, c->mesh, sh);
    tg_buf_flush(b);
}

/* ---- the printable union (pieces.h) -------------------------------------- */

/* The largest thickness the printable union takes, at scale 1. */
static double print_limit(const tg_pieces *pc)
{
    return pc->level[pc->nlevels - 1].limit;
}

/* The thickness at which the thickened surface changes topology, at
 * scale 1 (HUGE_VAL when it never does or was not computed). */
static double topology_limit(const tg_scad_print *p)
{
    return p->thickening ? p->thickening->limit : HUGE_VAL;
}

/* x as OpenSCAD reads it: "1 / 0" (its infinity) for HUGE_VAL. */
static const char *scad_number(char buf[32], double x)
{
    return isinf(x) ? "1 / 0" : tg_fmt_double(buf, x);
}

/* One level: [limit, [reach per ball], [piece faces, ...], first,
 * ball_max], each piece's faces clockwise from outside into concat(b + u,
 * b - u, rim wall points); first: the thickness from which its balls
 * change the topology; ball_max: the ball radius from which they do. */
static void put_level(tg_buf *b, const tg_piece_level *l, uint32_t nballs, double first,
                      double ball_max, int last)
{
    tg_buf_str(b, "[");
    tg_buf_double(b, l->limit);
    tg_buf_str(b, ", [");
    for (uint32_t i = 0; i < nballs; i++) {
        tg_buf_double(b, l->reach[i]);
        tg_buf_str(b, i + 1 < nballs ? ", " : "");
    }
    tg_buf_str(b, "], [\n");
    for (uint32_t k = 0; k < l->npieces; k++) {
        tg_buf_str(b, "[");
        for (uint32_t f = l->first[k]; f < l->first[k + 1]; f++) {
            const uint32_t *t = &l->tri[3 * (size_t)f];
            tg_buf_bytes(b, "[", 1);
            tg_buf_u32(b, t[0]);
            tg_buf_bytes(b, ",", 1);
            tg_buf_u32(b, t[2]);
            tg_buf_bytes(b, ",", 1);
            tg_buf_u32(b, t[1]);
            tg_buf_str(b, f + 1 < l->first[k + 1] ? "]," : "]");
            if ((f - l->first[k]) % 8 == 7)
                tg_buf_bytes(b, "\n", 1);
        }
        tg_buf_str(b, k + 1 < l->npieces ? "],\n" : "]\n");
    }
    tg_buf_str(b, "], ");
    tg_buf_double(b, first);
    char num[32];
    tg_buf_str(b, ", ");
    tg_buf_str(b, scad_number(num, ball_max));
    tg_buf_str(b, last ? "]\n" : "],\n");
}

/* The vertex normals of the print mesh (zero where singular: those
 * vertices are in no piece); the points of the walls on open rims as
 * points and lifts (pieces.h). */
static void put_print_data(tg_buf *b, const char *id, const tg_mesh *m, const tg_pieces *pc,
                           const double *first, const double *ball_max)
{
    put_vectors(b, id, "print_points", m->pos, m->nverts);
    put_vectors(b, id, "print_normals", m->vnormal, m->nverts);
    put_vectors(b, id, "print_rim_points", pc->rim_base, pc->nrimpts);
    put_vectors(b, id, "print_rim_lifts", pc->rim_lift, pc->nrimpts);
    put_vectors(b, id, "print_centres", pc->centre, pc->nballs);
    put_function(b, id, "print_levels");
    for (int i = 0; i < pc->nlevels; i++)
        put_level(b, &pc->level[i], pc->nballs, first ? first[i] : pc->level[i].limit,
                  ball_max ? ball_max[i] : HUGE_VAL, i + 1 == pc->nlevels);
    tg_buf_str(b, "];\n");
}

static void put_print_header(tg_out *o, const char *id, const tg_mesh *m, const tg_pieces *pc,
                             const tg_thickening *t, const double *ball_max)
{
    tg_out_printf(o, "\n// ---- Printable solid: toric_%s_print(scale, thickness, ball) ----\n"
                     "// No offset of the whole surface is a solid here, so the printable solid is a\n"
                     "// union(): a mesh of the surface (%lu triangles, chord error %.2g of its size)\n"
                     "// cut into pieces whose own slabs (sheets at +-thickness/2, walls on their\n"
                     "// rims) are each a valid solid, crossing sheets in different pieces,\n"
                     "// and a ball at each singular point (%lu) holding every point within\n"
                     "// thickness/2 of the faces cut away around it (those whose slab would not\n"
                     "// be valid at the level's thickness).  Levels trade ball size for\n"
                     "// thickness; the first whose limit exceeds the thickness is used:\n",
                  id, (unsigned long)m->nfaces, m->tolerance, (unsigned long)pc->nballs);
    for (int i = 0; i < pc->nlevels; i++) {
        const tg_piece_level *l = &pc->level[i];
        double r = 0;
        for (uint32_t k = 0; k < pc->nballs; k++)
            r = fmax(r, l->reach[k]);
        tg_out_printf(o, "//   level %d: thickness < %.4g x scale, %lu pieces, ball >= %.4g x scale + thickness/2",
                      i, l->limit, (unsigned long)l->npieces, r);
        if (ball_max && !isinf(ball_max[i]))
            tg_out_printf(o, ", < %.4g x scale", ball_max[i]);
        tg_out_str(o, "\n");
    }
    if (t && !isinf(t->limit))
        tg_out_printf(o, "// The points within thickness/2 of the surface have %lu shell(s), Euler\n"
                         "// characteristic %ld, below thickness %.4g x scale, where %s; the module\n"
                         "// stays below that (toric_%s_thickening_limit), so that the solid is a\n"
                         "// thickened copy of the surface.\n",
                      (unsigned long)t->shells, t->euler, t->limit, t->change, id);
    tg_out_str(o, "// ball = 0 takes the smallest; a larger ball must still hold the cut, and stay\n"
                  "// below the radius from which it fills a cavity or closes a hole of the\n"
                  "// thickened surface (toric_NAME_print_max_ball; swept at the level's thickest).\n"
                  "// CGAL (OpenSCAD 2021) is slow on unions of many faces; OpenSCAD 2025's\n"
                  "// Manifold backend renders them in seconds.\n");
}

/* toric_NAME_thickening_limit: the constant at scale 1 and the function. */
static void put_topology_limit(tg_out *o, const char *id, double lim, const char *change,
                               double s)
{
    tg_out_printf(o, "\n// The thickness at scale 1 at which the points within thickness/2 of the\n"
                     "// surface change topology (1 / 0: never).\ntoric_%s_thickening_limit = ", id);
    char num[32];
    tg_out_str(o, scad_number(num, lim));
    tg_out_printf(o, ";\n\nfunction toric_%s_thickening_limit(scale = ", id);
    tg_out_double(o, s);
    tg_out_printf(o, ") = scale * toric_%s_thickening_limit;\n", id);
    tg_out_printf(o, "\n_toric_%s_thickening_change = \"%s\";\n", id, change ? change : "never");
}

static void put_print_code(tg_out *o, const char *id, const tg_scad_print *p, double s, double t)
{
    const tg_pieces *pc = p->pieces;
    double lim = print_limit(pc);
    put_topology_limit(o, id, topology_limit(p), p->thickening ? p->thickening->change : NULL, s);
    tg_out_printf(o, "\ntoric_%s_print_max_thickness = ", id);
    tg_out_double(o, lim);
    tg_out_printf(o, ";\n\nfunction toric_%s_print_max_thickness(scale = ", id);
    tg_out_double(o, s);
    tg_out_printf(o, ") = scale * toric_%s_print_max_thickness;\n", id);
    tg_out_printf(o, "\n// The level used: the first whose limit exceeds the thickness.\n"
                     "function toric_%s_print_level", id);
    put_defaults(o, s, t);
    tg_out_printf(o, ") =\n    let (l = _toric_%s_print_levels())\n"
                     "    [for (i = [0 : len(l) - 1]) if (thickness < scale * l[i][0]) i][0];\n", id);
    tg_out_printf(o, "\n// The smallest ball radius at the singular points (0 when there are none).\n"
                     "function toric_%s_print_min_ball", id);
    put_defaults(o, s, t);
    tg_out_printf(o, ") =\n    let (l = _toric_%s_print_levels()[toric_%s_print_level(scale, thickness)])\n"
                     "    len(l[1]) == 0 ? 0 : scale * max(l[1]) + thickness / 2;\n", id, id);
    tg_out_printf(o, "\n// The largest ball radius that keeps the topology of the thickened surface\n"
                     "// (1 / 0: any; a larger one fills a cavity or closes a hole of it).\n"
                     "function toric_%s_print_max_ball", id);
    put_defaults(o, s, t);
    tg_out_printf(o, ") =\n    scale * _toric_%s_print_levels()[toric_%s_print_level(scale, thickness)][4];\n",
                  id, id);
    tg_out_printf(o, "\nmodule toric_%s_print", id);
    put_defaults(o, s, t);
    put_with_id(o, ", ball = 0, merge = false) {\n"
                   "    assert(is_num(scale) && scale > 0,\n"
                   "           str(\"toric_@_print: scale = \", scale, \" must be a positive number\"));\n"
                   "    assert(is_num(thickness) && thickness > 0 && thickness < toric_@_print_max_thickness(scale),\n"
                   "           str(\"toric_@_print: thickness = \", thickness, \" is outside the range 0 < thickness < \",\n"
                   "               toric_@_print_max_thickness(scale), \" at scale = \", scale,\n"
                   "               \" (beyond it a piece's offset would reach its smallest radius of curvature)\"));\n"
                   "    assert(merge || thickness < toric_@_thickening_limit(scale),\n"
                   "           str(\"toric_@_print: thickness = \", thickness, \" is not below \",\n"
                   "               toric_@_thickening_limit(scale), \" at scale = \", scale,\n"
                   "               \", where the points within thickness/2 of the surface change topology (\",\n"
                   "               _toric_@_thickening_change, \"): the solid would not be a thickened\",\n"
                   "               \" copy of it; a thinner wall, or toric_@_print(..., merge = true) to make it\",\n"
                   "               \" anyway\"));\n"
                   "    min_ball = toric_@_print_min_ball(scale, thickness);\n"
                   "    assert(is_num(ball) && (ball == 0 || ball >= min_ball),\n"
                   "           str(\"toric_@_print: ball = \", ball, \" must be 0 (the smallest) or at least \",\n"
                   "               min_ball, \" to hold the faces cut around the singular points\"));\n"
                   "    l = _toric_@_print_levels()[toric_@_print_level(scale, thickness)];\n"
                   "    r = ball > 0 ? ball : min_ball;\n"
                   "    // l[3]: from this thickness on the level's smallest balls fill a\n"
                   "    // cavity or close a hole of the thickened surface\n"
                   "    assert(merge || thickness < scale * l[3],\n"
                   "           str(\"toric_@_print: thickness = \", thickness, \" at scale = \", scale,\n"
                   "               \": the balls at the singular points (radius \", r, \") change the solid's\",\n"
                   "               \" topology from thickness \", scale * l[3], \" on (they fill a cavity or close\",\n"
                   "               \" a hole of the thickened surface); a thinner wall, or\",\n"
                   "               \" toric_@_print(..., merge = true) to make it anyway\"));\n"
                   "    // l[4]: from this radius on, larger balls than the smallest do\n"
                   "    assert(merge || ball == 0 || ball < scale * l[4],\n"
                   "           str(\"toric_@_print: ball = \", ball, \" at scale = \", scale, \" and thickness = \",\n"
                   "               thickness, \" is not below \", scale * l[4], \" (toric_@_print_max_ball), from\",\n"
                   "               \" which the balls change the solid's topology (they fill a cavity or close\",\n"
                   "               \" a hole of the thickened surface); a smaller ball, or\",\n"
                   "               \" toric_@_print(..., merge = true) to make it anyway\"));\n"
                   "    b = scale * _toric_@_print_points();\n"
                   "    u = (thickness / 2) * _toric_@_print_normals();\n"
                   "    // then the points inside the walls on open rims: on each wall, a little\n"
                   "    // off the rim (so that a cut along a flat rim's plane misses them)\n"
                   "    p = concat(b + u, b - u, scale * _toric_@_print_rim_points() +\n"
                   "               (thickness / 2) * _toric_@_print_rim_lifts());\n"
                   "    union() {\n"
                   "        for (f = l[2])\n"
                   "            polyhedron(points = p, faces = f, convexity = 10);\n"
                   "        // a 32-gon sphere lies inside its radius: grown to hold r\n"
                   "        for (c = _toric_@_print_centres())\n"
                   "            translate(scale * c)\n"
                   "                sphere(r = r / (cos(180 / 32) * cos(180 / 32)), $fn = 32);\n"
                   "    }\n}\n", id);
}

static void put_print(tg_out *o, tg_buf *b, const char *id, const tg_scad_print *p, double s,
                      double t)
{
    put_print_header(o, id, p->mesh, p->pieces, p->thickening, p->ball_max);
    put_print_code(o, id, p, s, t);
    tg_buf_init(b, o);
    put_print_data(b, id, p->mesh, p->pieces, p->ball_limit, p->ball_max);
    tg_buf_flush(b);
}

/* The print module's default thickness: the library's when that is a
 * valid one for it, else 1.2 mm or less when that would pass half its
 * limit or the thickening limit. */
static double print_thickness(const tg_scad_print *p, double sc, double h)
{
    double lim = sc * fmin(print_limit(p->pieces), topology_limit(p)), t = nice_below(0.5 * lim);
    if (h > 0 && h < lim)
        return h;
    return t < 1.2 ? t : 1.2;
}

int tg_write_scad(tg_out *o, const tg_surface *s, const tg_mesh *m,
                  const tg_topology *t, const tg_shell *sh,
                  const tg_thickness *th, const tg_scad_coarse *coarse,
                  const tg_scad_print *asked, const tg_write_options *opt, tg_diag *d)
{
    const tg_scad_print *print = asked && asked->pieces ? asked : NULL;
    scad_parts parts = {s, t, sh, th, coarse, print, opt->spec_path};
    char id[TG_NAME_LEN];
    double lim = th->limit, sc, h;

    sc = default_scale(t, opt);
    h = default_thickness(opt, sh->kind, sc * lim);
    if (print && !opt->has_thickness && sh->kind != TG_SHELL_DISPLAY)
        h = print_thickness(print, sc, 0);  /* the shell's own limit is tiny */
    if (check_range(opt, sh->kind, sc * fmax(lim, print ? print_limit(print->pieces) : 0), d) != 0)
        return -1;
    tg_ident(id, sizeof id, "", s->name);
    put_header(o, &parts, id, sc, h);
    if (asked && !print) {
        tg_out_str(o, "// No printable union in this library: ");
        put_plain(o, asked->why ? asked->why : "it could not be made");
        tg_out_printf(o, ".\n// `toricgen stl %s --thickness H` writes the offset solid instead (every point\n"
                         "// within H/2 of the surface), `toricgen scad --solid offset` a library of it.\n",
                      base_name(opt->spec_path));
    }
    put_code(o, id, sh, lim, sc, h, print != NULL);
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    put_data(b, id, m, sh);
    tg_buf_flush(b);
    if (coarse)
        put_coarse(o, b, id, coarse, sc, h);
    if (print)
        put_print(o, b, id, print, sc, print_thickness(print, sc, h));
    free(b);
    if (o->failed) {
        tg_diag_plain(d, "scad: write failed");
        return -1;
    }
    return 0;
}

int tg_write_scad_offset(tg_out *o, const tg_surface *s, const tg_mesh *solid,
                         const tg_write_options *opt, tg_diag *d)
{
    char id[TG_NAME_LEN];
    tg_ident(id, sizeof id, "", s->name);
    tg_out_str(o, "// toricgen: ");
    put_plain(o, s->title[0] ? s->title : s->name);
    tg_out_str(o, "\n// The offset solid: every point within half the thickness of the surface\n"
                  "// (round rims, filled singular points, one body where sheets cross), made\n"
                  "// by 'toricgen scad --solid offset' at the thickness and scale below, in mm.\n"
                  "// A closed 2-manifold for difference(), slicers and BOSL2; to change the\n"
                  "// thickness or scale, run toricgen again (README.md, \"Offset solids\").\n//\n");
    tg_out_printf(o, "//   toric_%s_offset();                // the solid, %u faces\n"
                     "//   vnf = toric_%s_offset_vnf();      // [points, faces], BOSL2's VNF\n\n",
                  id, solid->nfaces, id);
    tg_out_printf(o, "toric_%s_offset_thickness = ", id);
    tg_out_double(o, opt->thickness);
    tg_out_printf(o, ";\ntoric_%s_offset_scale = ", id);
    tg_out_double(o, opt->scale);
    tg_out_printf(o, ";\n\nfunction toric_%s_offset_vnf() = [_toric_%s_offset_points(), "
                     "_toric_%s_offset_faces()];\n\nmodule toric_%s_offset() polyhedron("
                     "points = _toric_%s_offset_points(), faces = _toric_%s_offset_faces(), "
                     "convexity = 10);\n",
                  id, id, id, id, id, id);
    tg_buf *b = malloc(sizeof *b);
    if (!b) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_buf_init(b, o);
    put_vectors(b, id, "offset_points", solid->pos, solid->nverts);
    put_faces(b, id, "offset_faces", solid->tri, 0, solid->nfaces, 0);
    tg_buf_flush(b);
    free(b);
    if (o->failed) {
        tg_diag_plain(d, "scad: write failed");
        return -1;
    }
    return 0;
}
