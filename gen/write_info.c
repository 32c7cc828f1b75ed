/* write_info.c - the `info` report: one "key: value" line per fact. */
#include <stdio.h>
#include <math.h>
#include <stdlib.h>

#include "out.h"
#include "toric.h"

static void key_double(tg_out *o, const char *key, double x)
{
    tg_out_printf(o, "%s: ", key);
    tg_out_double(o, x);
    tg_out_str(o, "\n");
}

static void singular_vertices(tg_out *o, const tg_surface *s)
{
    int any = 0;
    tg_out_str(o, "singular_vertices:");
    for (int i = 0; i < s->poly.n; i++)
        if (s->vinfo[i].theta_vol2 != 1) {
            tg_out_printf(o, " (%d,%d):%d", s->vinfo[i].m.x, s->vinfo[i].m.y, s->vinfo[i].theta_vol2);
            any = 1;
        }
    tg_out_str(o, any ? "\n" : " none\n");
}

static void normals(tg_out *o, const tg_surface *s)
{
    tg_out_str(o, "normals:");
    for (int i = 0; i < s->nnormals; i++)
        tg_out_printf(o, " (%d,%d):%s", s->nu[i].x, s->nu[i].y,
                      s->standard ? "real" : tg_role_name(s->nu_role[i]));
    tg_out_str(o, "\n");
}

/* The sign copies of a whole real toric surface: " all" or " signs (+,+) ...". */
static void copies(tg_out *o, int charts)
{
    if (charts == 15) {
        tg_out_str(o, " all");
        return;
    }
    tg_out_str(o, " signs");
    for (int c = 0; c < 4; c++)
        if (charts >> c & 1)
            tg_out_printf(o, " %s", tg_copy_name(c));
}

static void domain(tg_out *o, const tg_surface *s)
{
    tg_out_str(o, "domain:");
    for (int k = 0; k < 2; k++) {
        const tg_param *p = &s->param[k];
        if (p->kind == TG_PARAM_PROJ) {
            tg_out_printf(o, " %s all", p->name);
            continue;
        }
        if (p->kind == TG_PARAM_LATTICE) {
            tg_out_str(o, k ? "" : " polygon");
            if (!k && s->charts > 1)
                copies(o, s->charts);
            continue;
        }
        tg_out_printf(o, " %s [", p->name);
        tg_out_double(o, p->lo);
        tg_out_str(o, ", ");
        tg_out_double(o, p->hi);
        tg_out_str(o, p->periodic ? ") periodic" : "]");
    }
    tg_out_str(o, "\n");
}

static void topology(tg_out *o, const tg_topology *t)
{
    tg_out_printf(o, "vertices: %u\nfaces: %u\nedges: %u\n", t->vertices, t->faces, t->edges);
    tg_out_printf(o, "euler: %ld\n", t->euler);
    tg_out_printf(o, "boundary_components: %d\n", t->boundary_components);
    tg_out_printf(o, "orientable: %s\n", t->orientable ? "yes" : "no");
    tg_out_printf(o, "closed: %s\n", t->closed ? "yes" : "no");
    tg_out_printf(o, "manifold_edges: %s\n", t->manifold_edges ? "yes" : "no");
}

static int write_failed(tg_diag *d)
{
    tg_diag_plain(d, "info: write failed");
    return -1;
}

/* The thickened surface's lines (tg_thickening). */
static void thickening(tg_out *o, const tg_thickening *t, double sc)
{
    tg_out_printf(o, "thickening_betti: %u %u %u\n", t->parts, t->holes, t->cavities);
    tg_out_printf(o, "thickening_shells: %u\nthickening_euler: %ld\n", t->shells, t->euler);
    if (isinf(t->limit)) {
        tg_out_str(o, "thickening_limit: none (the topology never changes)\n");
    } else {
        key_double(o, "thickening_limit", t->limit * sc);
        tg_out_printf(o, "thickening_change: %s\n", t->change);
        tg_out_printf(o, "thickening_betti_after: %u %u %u\n", t->after[0], t->after[1],
                      t->after[2]);
    }
    key_double(o, "thickening_cell", t->cell * sc);
    if (!t->resolved)
        tg_out_str(o, "thickening_note: the change is within 3 grid cells of the surface: "
                      "sheets nearly touch, and the limit is no more than an estimate\n");
}

int tg_write_info(tg_out *o, const tg_surface *s, const tg_mesh *m,
                  const tg_topology *t, const tg_thickness *th,
                  const tg_info_extra *x, tg_diag *d)
{
    char *par = malloc(65536);
    if (!par) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    tg_surface_describe(s, par, 65536);
    tg_out_printf(o, "name: %s\n", s->name);
    if (s->title[0])
        tg_out_printf(o, "title: %s\n", s->title);
    tg_out_printf(o, "structure: %s\n", s->standard ? "standard" : "involution");
    tg_out_printf(o, "lattice_points: %d\n", s->nlattice);
    tg_out_printf(o, "vol2: %d\n", s->vol2);
    if (x && x->implicit_degree > 0)
        tg_out_printf(o, "implicit_degree: %d\n", x->implicit_degree);
    else if (x && x->implicit_degree == 0)
        tg_out_str(o, "implicit_degree: none (the image is not a surface)\n");
    else if (x)
        tg_out_str(o, "implicit_degree: not computed (Vol2 above 16; Theorem 2.5 bounds it by Vol2)\n");
    singular_vertices(o, s);
    normals(o, s);
    domain(o, s);
    tg_out_printf(o, "covering: %d\n", s->covering);
    if (s->covering_note[0])
        tg_out_printf(o, "covering_note: %s\n", s->covering_note);
    tg_out_printf(o, "parametrization: %s\n", par);
    free(par);
    if (m->projective) {
        char where[128];
        tg_point_text(s, s->infinity_q, s->infinity_copy, where, sizeof where);
        tg_out_printf(o, "bounded: no (x0 = 0 at %s: the whole surface meets the plane at "
                      "infinity; its topology follows)\n", where);
        tg_out_printf(o, "resolution: %dx%d\n", m->res[0], m->res[1]);
        topology(o, t);
        if (x && x->thickening_asked)
            tg_out_str(o, "thickening_limit: none (the surface meets infinity: no bounded "
                          "thickening)\n");
        return o->failed ? write_failed(d) : 0;
    }
    tg_out_str(o, "bounded: yes\n");
    if (m->res[0]) {
        tg_out_printf(o, "resolution: %dx%d\n", m->res[0], m->res[1]);
    } else {
        tg_out_str(o, "resolution: adaptive\n");
        key_double(o, "tolerance", m->tolerance);
    }
    if (x && x->max_chord_error >= 0)
        key_double(o, "max_chord_error", x->max_chord_error);
    topology(o, t);
    tg_out_printf(o, "degenerate_faces: %u\n", t->degenerate_faces);
    tg_out_printf(o, "singular_mesh_vertices: %u\n", t->singular_vertices);
    double sc = x && x->scale > 0 ? x->scale : 1;
    if (sc != 1)
        key_double(o, "scale", sc);
    key_double(o, "area", t->area * sc * sc);
    if (t->closed && t->orientable)
        key_double(o, "volume", t->volume * sc * sc * sc);
    tg_out_str(o, "bbox:");
    for (int k = 0; k < 6; k++) {
        tg_out_str(o, " ");
        tg_out_double(o, t->bbox[k] * sc);
    }
    tg_out_str(o, "\n");
    tg_out_printf(o, "shell: %s\n", tg_shell_kind_name(th->kind));
    key_double(o, "max_thickness", th->limit * sc);
    if (th->mesh_dependent)
        tg_out_str(o, "max_thickness_note: singular vertices; the limit depends on the mesh\n");
    if (x && x->thickening)
        thickening(o, x->thickening, sc);
    return o->failed ? write_failed(d) : 0;
}
