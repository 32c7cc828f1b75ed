/* shell.c - thickened solids from a surface mesh (limits: thickness.c).
 *
 * Everything follows from the face list and the per-corner normals: no
 * point is ever welded or compared by position.  Its arrays, several
 * times the mesh's size, are tg_big_alloc'ed: huge pages, so filling them
 * does not fault once per 4 KiB. */
#include "shell.h"

#include "bigmem.h"
#include "diag.h"
#include "geom.h"
#include "stats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- kinds --------------------------------------------------------------- */

static tg_shell_kind kind_of(const tg_topology *t)
{
    if (!t->manifold_fans)
        return TG_SHELL_DISPLAY;
    if (t->closed)
        return t->orientable ? TG_SHELL_HOLLOW : TG_SHELL_DISPLAY;
    return t->orientable ? TG_SHELL_SLAB : TG_SHELL_ONESIDED;
}

/* Why kind_of says display; NULL when it does not. */
static const char *why_display(const tg_topology *t)
{
    if (!t->manifold_edges)
        return "crosses itself along an edge shared by more than two faces";
    if (!t->manifold_fans)
        return "touches itself at a point (two sheets meet at one vertex)";
    if (t->closed && !t->orientable)
        return "is closed and one-sided, so it crosses itself";
    return NULL;
}

const char *tg_shell_kind_name(tg_shell_kind k)
{
    switch (k) {
    case TG_SHELL_SLAB: return "slab";
    case TG_SHELL_ONESIDED: return "one-sided";
    case TG_SHELL_HOLLOW: return "hollow";
    case TG_SHELL_DISPLAY: return "display";
    }
    return "display";
}

/* ---- offset directions and corner sides -------------------------------- */

/* Reference normal of every vertex: the vertex normal, turned to the side
 * where most of its corner normals are (its sign is arbitrary where the
 * corners split evenly, on the Moebius core), or where the vertex is
 * singular (zero vnormal) the mean of its corner normals, which points
 * along the axis of a cone point.  ref gets 3 per vertex. */
static void reference_normals(const tg_mesh *m, double *ref)
{
    memset(ref, 0, (size_t)m->nverts * 3 * sizeof *ref);
    for (size_t c = 0; c < (size_t)m->nfaces * 3; c++) {
        const double *n = &m->normal[3 * (size_t)m->tri_attr[c]];
        double *r = &ref[3 * (size_t)m->tri[c]];
        r[0] += n[0];
        r[1] += n[1];
        r[2] += n[2];
    }
    for (uint32_t v = 0; v < m->nverts; v++) {
        double *r = &ref[3 * (size_t)v];
        const double *vn = &m->vnormal[3 * (size_t)v];
        if (dot3(vn, vn) > 0.25) {
            double sign = dot3(vn, r) < 0 ? -1 : 1;
            for (int i = 0; i < 3; i++)
                r[i] = sign * vn[i];
        } else if (!normalize3(r))
            r[0] = r[1] = r[2] = 0;     /* fixed below from a corner */
    }
    for (size_t c = 0; c < (size_t)m->nfaces * 3; c++) {
        double *r = &ref[3 * (size_t)m->tri[c]];
        if (r[0] == 0 && r[1] == 0 && r[2] == 0)
            memcpy(r, &m->normal[3 * (size_t)m->tri_attr[c]], 3 * sizeof *r);
    }
}

/* Side of corner c: +1 when its normal agrees with the vertex reference. */
static int corner_side(const tg_mesh *m, const double *ref, size_t c)
{
    const double *n = &m->normal[3 * (size_t)m->tri_attr[c]];
    return dot3(n, &ref[3 * (size_t)m->tri[c]]) >= 0 ? 1 : -1;
}

/* Unit offset direction u of each vertex: the reference normal where the
 * vertex has a normal; at a singular vertex the mean of its corner normals,
 * each taken on its own side (for a cone apex: the axis). */
static void offset_dirs(const tg_mesh *m, const double *ref, double *u)
{
    memset(u, 0, (size_t)m->nverts * 3 * sizeof *u);
    for (size_t c = 0; c < (size_t)m->nfaces * 3; c++) {
        const double *n = &m->normal[3 * (size_t)m->tri_attr[c]];
        double s = corner_side(m, ref, c);
        double *d = &u[3 * (size_t)m->tri[c]];
        d[0] += s * n[0];
        d[1] += s * n[1];
        d[2] += s * n[2];
    }
    for (uint32_t v = 0; v < m->nverts; v++) {
        double *d = &u[3 * (size_t)v];
        const double *vn = &m->vnormal[3 * (size_t)v];
        if (dot3(vn, vn) > 0.25 || !normalize3(d))
            memcpy(d, &ref[3 * (size_t)v], 3 * sizeof *d);
    }
}

/* ---- the shell ---------------------------------------------------------- */

void tg_shell_free(tg_shell *sh)
{
    tg_big_free(sh->dir);
    tg_big_free(sh->tri);
    memset(sh, 0, sizeof *sh);
}

static uint32_t point_of(const tg_shell *sh, uint32_t v, int side)
{
    return side > 0 ? v : sh->nverts + v;
}

/* Upper and lower sheet faces.  sides: per corner, +-1.  flip: the mesh
 * faces run clockwise around the outward normal (HOLLOW only). */
static void emit_sheets(tg_shell *sh, const tg_mesh *m, const signed char *sides,
                        int flip)
{
    uint32_t nf = m->nfaces;
    for (uint32_t f = 0; f < nf; f++) {
        uint32_t *up = &sh->tri[3 * (size_t)f];
        uint32_t *lo = &sh->tri[3 * ((size_t)nf + f)];
        for (uint32_t k = 0; k < 3; k++) {
            size_t c = 3 * (size_t)f + k;
            uint32_t kk = flip ? 2 - k : k;
            up[kk] = point_of(sh, m->tri[c], sides[c]);
            lo[2 - kk] = point_of(sh, m->tri[c], -sides[c]);
        }
    }
    sh->nsurf = nf;
    sh->nsheet = 2 * nf;
    sh->nfaces = 2 * nf;
}

/* A wall of two triangles along every boundary edge a -> b (the direction
 * its face runs): the quad (a+, a-, b-, b+) closes the upper sheet's edge
 * a+ -> b+ and the lower sheet's b- -> a-.  Walls come in face order. */
static void emit_walls(tg_shell *sh, const tg_mesh *m, const signed char *sides,
                       const tg_adjacency *adj)
{
    for (uint32_t e = 0; e < adj->nedges; e++) {
        if (tg_edge_faces(adj, e) != 1)
            continue;
        const tg_edge_use *u = &adj->use[adj->first[e]];
        size_t ca = 3 * (size_t)u->face + u->corner;
        size_t cb = 3 * (size_t)u->face + (u->corner + 1) % 3;
        uint32_t a = m->tri[ca], b = m->tri[cb];
        uint32_t au = point_of(sh, a, sides[ca]), al = point_of(sh, a, -sides[ca]);
        uint32_t bu = point_of(sh, b, sides[cb]), bl = point_of(sh, b, -sides[cb]);
        uint32_t *w = &sh->tri[3 * (size_t)sh->nfaces];
        /* parked at the position of the face's own edge; sorted below */
        w[0] = au, w[1] = al, w[2] = bl;
        w[3] = au, w[4] = bl, w[5] = bu;
        sh->nfaces += 2;
    }
}

/* Walls were found in edge order; put them in face order so the output
 * follows the mesh (deterministic either way, but local). */
typedef struct {
    uint32_t key, t[6];
} wall_rec;

static int cmp_wall(const void *pa, const void *pb)
{
    const wall_rec *a = pa, *b = pb;
    return a->key < b->key ? -1 : a->key > b->key;
}

static int sort_walls(tg_shell *sh, const uint32_t *keys)
{
    uint32_t nw = (sh->nfaces - sh->nsheet) / 2;
    wall_rec *w = malloc((nw ? nw : 1) * sizeof *w);
    if (!w)
        return -1;
    for (uint32_t i = 0; i < nw; i++) {
        w[i].key = keys[i];
        memcpy(w[i].t, &sh->tri[3 * ((size_t)sh->nsheet + 2 * i)], sizeof w[i].t);
    }
    qsort(w, nw, sizeof *w, cmp_wall);
    for (uint32_t i = 0; i < nw; i++)
        memcpy(&sh->tri[3 * ((size_t)sh->nsheet + 2 * i)], w[i].t, sizeof w[i].t);
    free(w);
    return 0;
}

/* Face-order key (3 * face + corner) of each boundary edge, in edge order. */
static uint32_t *wall_keys(const tg_adjacency *adj, uint32_t *count)
{
    uint32_t *k = tg_big_alloc(((size_t)adj->nedges + 1) * sizeof *k), nk = 0;
    if (!k)
        return NULL;
    for (uint32_t e = 0; e < adj->nedges; e++)
        if (tg_edge_faces(adj, e) == 1) {
            const tg_edge_use *u = &adj->use[adj->first[e]];
            k[nk++] = 3 * u->face + u->corner;
        }
    *count = nk;
    return k;
}

static int check_faces(const tg_mesh *m, tg_diag *d)
{
    if (m->nverts == 0 || m->nfaces == 0) {
        tg_diag_plain(d, "shell: empty mesh");
        return -1;
    }
    if (m->nverts > UINT32_MAX / 2 - 1 || m->nfaces > UINT32_MAX / 8) {
        tg_diag_plain(d, "shell: mesh too large");
        return -1;
    }
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const uint32_t *t = &m->tri[3 * (size_t)f];
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || t[0] >= m->nverts ||
            t[1] >= m->nverts || t[2] >= m->nverts) {
            tg_diag_plain(d, "shell: mesh face %lu is degenerate", (unsigned long)f);
            return -1;
        }
    }
    return 0;
}

/* Side of every corner; *minus counts the corners on the - side (none on
 * a two-sided surface, where the reference follows the corners). */
static signed char *make_sides(const tg_mesh *m, const double *ref, size_t *minus)
{
    size_t n = (size_t)m->nfaces * 3;
    signed char *s = tg_big_alloc(n);
    *minus = 0;
    if (!s)
        return NULL;
    for (size_t c = 0; c < n; c++) {
        s[c] = (signed char)corner_side(m, ref, c);
        *minus += s[c] < 0;
    }
    return s;
}

/* Offsets per unit thickness: +-1/2 for sheets either side of the surface;
 * 0 outside and -1 (inward) for a hollow shell. */
static void fill_dirs(tg_shell *sh, const double *u, int flip)
{
    double wp = 0.5, wm = 0.5;
    if (sh->kind == TG_SHELL_HOLLOW)
        wp = 0, wm = 1;
    if (flip)
        wp = -wp, wm = -wm;
    for (uint32_t v = 0; v < sh->nverts; v++)
        for (int i = 0; i < 3; i++) {
            sh->dir[3 * (size_t)v + (size_t)i] = wp * u[3 * (size_t)v + (size_t)i];
            sh->dir[3 * ((size_t)sh->nverts + v) + (size_t)i] =
                -wm * u[3 * (size_t)v + (size_t)i];
        }
}

int tg_shell_build(const tg_mesh *m, const tg_adjacency *adj, const tg_topology *t,
                   tg_shell *sh, tg_diag *d)
{
    double *ref = NULL, *u = NULL;
    signed char *sides = NULL;
    uint32_t *keys = NULL, nkeys = 0;
    size_t minus = 0;
    int rc = -1, flip;

    memset(sh, 0, sizeof *sh);
    tg_stage_ran(TG_STAGE_SHELL);
    if (check_faces(m, d) != 0)
        return -1;
    ref = tg_big_alloc((size_t)m->nverts * 3 * sizeof *ref);
    u = tg_big_alloc((size_t)m->nverts * 3 * sizeof *u);
    if (!ref || !u)
        goto oom;
    sh->kind = kind_of(t);
    sh->why = why_display(t);
    sh->nverts = m->nverts;
    if ((sh->kind == TG_SHELL_SLAB || sh->kind == TG_SHELL_HOLLOW) && !t->oriented) {
        tg_diag_plain(d, "shell: the mesh of a two-sided surface is not "
                         "consistently oriented");
        goto out;
    }
    /* a closed surface whose normals point inward: turn it outside out */
    flip = sh->kind == TG_SHELL_HOLLOW && t->volume < 0;
    reference_normals(m, ref);
    offset_dirs(m, ref, u);
    sides = make_sides(m, ref, &minus);
    if (minus && (sh->kind == TG_SHELL_SLAB || sh->kind == TG_SHELL_HOLLOW)) {
        /* corner normals all around a point (the cusp of the cubic of
         * revolution): no single offset direction there */
        sh->kind = TG_SHELL_DISPLAY;
        sh->why = "has a singular point (cusp or horn) whose normals point every "
                  "way: no offset is defined there";
        flip = 0;
    }
    /* ref, then u, released as soon as they are used: the shell's own
     * arrays are the peak of a solid's memory */
    tg_big_free(ref);
    ref = NULL;
    keys = wall_keys(adj, &nkeys);
    sh->dir = tg_big_alloc((size_t)sh->nverts * 6 * sizeof *sh->dir);
    if (!sides || !keys || !sh->dir)
        goto oom;
    fill_dirs(sh, u, flip);
    tg_big_free(u);
    u = NULL;
    sh->tri = tg_big_alloc(((size_t)m->nfaces * 2 + (size_t)nkeys * 2) * 3 * sizeof *sh->tri);
    if (!sh->tri)
        goto oom;
    emit_sheets(sh, m, sides, flip);
    if (sh->kind != TG_SHELL_HOLLOW) {
        emit_walls(sh, m, sides, adj);
        if (sort_walls(sh, keys) != 0)
            goto oom;
    }
    rc = 0;
    goto out;
oom:
    tg_diag_plain(d, "shell: out of memory");
out:
    if (rc != 0)
        tg_shell_free(sh);
    tg_big_free(ref);
    tg_big_free(u);
    tg_big_free(sides);
    tg_big_free(keys);
    return rc;
}

void tg_shell_point(const tg_shell *sh, const tg_mesh *m, uint32_t i,
                    double scale, double thickness, double p[3])
{
    const double *b = &m->pos[3 * (size_t)(i % sh->nverts)];
    const double *a = &sh->dir[3 * (size_t)i];
    for (int k = 0; k < 3; k++)
        p[k] = scale * b[k] + thickness * a[k];
}
