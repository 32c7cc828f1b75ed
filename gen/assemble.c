/* assemble.c - the working triangulation as a tg_mesh (see assemble.h). */
#include "bigmem.h"
#include "assemble.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "geom.h"

typedef struct {
    const tg_wmesh *w;
    const tg_domain *dm;
    const tg_surface *s;
    tg_mesh *m;
    uint32_t cap_attrs;
    int sigma[4];           /* orientation of each chart: +1 or -1 */
    uint32_t *grida;        /* grid domains: attribute of integer corner point
                               (i, j), unwrapped; UINT32_MAX none */
    /* other corner points -> attribute, open addressing; only these
     * corners keep their point (the grid's are most, and need none) */
    size_t hcap;
    uint32_t *hslot;        /* key + 1, 0 empty */
    tg_dpt *hkey;           /* the corner point of key k */
    uint32_t *hattr;        /* ... and its attribute */
    uint32_t nkeys, cap_keys;
    uint32_t patched;       /* attributes patch_missing_normals replaced */
} builder;

/* ---- orientation of the charts of a whole surface ------------------------- */

/* Copies glued along an edge lie on the same side of it in the domain, so
 * they must run opposite ways: sigma(c ^ partner) = -sigma(c).  That is
 * sigma(c) = (-1)^chi(c) for a linear chi with chi(partner) = 1 on every
 * glued edge; where no chi does, the surface is one-sided (RP^2, the Klein
 * bottle) and the charts keep their own orientation. */
static void orient_charts(builder *b)
{
    static const int chi[3][4] = {{0, 1, 0, 1}, {0, 0, 1, 1}, {0, 1, 1, 0}};
    for (int c = 0; c < 4; c++)
        b->sigma[c] = 1;
    if (!b->dm->polygon)
        return;
    for (int k = 0; k < 3; k++) {
        int ok = 1;
        for (int e = 0; e < b->s->poly.n && ok; e++) {
            int p = b->dm->partner[e];
            for (int c = 0; c < 4; c++)
                if ((b->dm->charts >> c & 1) && (b->dm->charts >> (c ^ p) & 1) && !chi[k][p])
                    ok = 0;
        }
        if (ok) {
            for (int c = 0; c < 4; c++)
                b->sigma[c] = chi[k][c] ? -1 : 1;
            return;
        }
    }
}

/* ---- storage ----------------------------------------------------------------- */

static int alloc_mesh(builder *b)
{
    const tg_wmesh *w = b->w;
    tg_mesh *m = tg_mesh_new(w->nv, 0, w->nf);
    if (!m)
        return -1;
    b->m = m;
    b->hcap = 1024;
    if (b->dm->polygon)
        while (b->hcap < 4 * (size_t)w->nv)
            b->hcap *= 2;
    b->hslot = tg_big_alloc(b->hcap * sizeof *b->hslot);
    if (!b->hslot)
        return -1;
    if (!b->dm->polygon) {
        size_t n = (size_t)(b->dm->n[0] + 1) * (size_t)(b->dm->n[1] + 1);
        if (!(b->grida = tg_big_alloc(n * sizeof *b->grida)))
            return -1;
        memset(b->grida, 0xff, n * sizeof *b->grida);
    }
    return 0;
}

static uint32_t add_attr(builder *b, const double uv[2], const double n[3])
{
    tg_mesh *m = b->m;
    uint32_t k = m->nattrs;
    if (k == b->cap_attrs) {
        uint32_t cap = b->cap_attrs ? 2 * b->cap_attrs : 1024;
        double *uvs = tg_big_realloc(m->uv, 2 * (size_t)cap * sizeof *uvs);
        if (uvs)
            m->uv = uvs;
        double *ns = tg_big_realloc(m->normal, 3 * (size_t)cap * sizeof *ns);
        if (ns)
            m->normal = ns;
        if (!uvs || !ns)
            return UINT32_MAX;
        b->cap_attrs = cap;
    }
    memcpy(m->uv + 2 * (size_t)k, uv, 2 * sizeof *uv);
    memcpy(m->normal + 3 * (size_t)k, n, 3 * sizeof *n);
    m->nattrs++;
    return k;
}

/* Records that corner point p has attribute a: key nkeys, for slot i. */
static int add_key(builder *b, const tg_dpt *p, uint32_t a, size_t i)
{
    if (b->nkeys == b->cap_keys) {
        uint32_t cap = b->cap_keys ? 2 * b->cap_keys : 1024;
        tg_dpt *keys = tg_big_realloc(b->hkey, (size_t)cap * sizeof *keys);
        if (keys)
            b->hkey = keys;
        uint32_t *attrs = tg_big_realloc(b->hattr, (size_t)cap * sizeof *attrs);
        if (attrs)
            b->hattr = attrs;
        if (!keys || !attrs)
            return -1;
        b->cap_keys = cap;
    }
    b->hkey[b->nkeys] = *p;
    b->hattr[b->nkeys] = a;
    b->hslot[i] = ++b->nkeys;
    return 0;
}

static size_t slot_of(const builder *b, const tg_dpt *p)
{
    double u0 = p->u[0] + 0.0, u1 = p->u[1] + 0.0;
    size_t i = tg_dpt_hash(p) & (b->hcap - 1);
    while (b->hslot[i]) {
        const tg_dpt *k = &b->hkey[b->hslot[i] - 1];
        if (k->chart == p->chart && k->u[0] == u0 && k->u[1] == u1)
            break;
        i = (i + 1) & (b->hcap - 1);
    }
    return i;
}

static int rehash(builder *b)
{
    size_t cap = 2 * b->hcap;
    uint32_t *slot = tg_big_alloc(cap * sizeof *slot);
    if (!slot)
        return -1;
    tg_big_free(b->hslot);
    b->hslot = slot;
    b->hcap = cap;
    for (uint32_t k = 0; k < b->nkeys; k++)
        b->hslot[slot_of(b, &b->hkey[k])] = k + 1;
    return 0;
}

/* ---- attributes ----------------------------------------------------------------- */

static void to_uv(const tg_surface *s, const double q[2], double uv[2])
{
    for (int k = 0; k < 2; k++)
        uv[k] = (q[k] - s->param[k].lo) / (s->param[k].hi - s->param[k].lo);
}

/* The grid table's entry for an integer corner point, or NULL. */
static uint32_t *grid_attr(const builder *b, const tg_dpt *c)
{
    double x = c->u[0], y = c->u[1];
    if (!b->grida || x != floor(x) || y != floor(y) || x < 0 || y < 0 || x > b->dm->n[0] ||
        y > b->dm->n[1])
        return NULL;
    return &b->grida[(size_t)x * (size_t)(b->dm->n[1] + 1) + (size_t)y];
}

/* The attribute of an ordinary corner: one per corner point (in its face's
 * frame), shared by the faces that see the vertex from that side. */
static uint32_t corner_attr(builder *b, const tg_dpt *c)
{
    uint32_t *ga = grid_attr(b, c);
    if (ga && *ga != UINT32_MAX)
        return *ga;
    size_t i = ga ? 0 : slot_of(b, c);
    if (!ga && b->hslot[i])
        return b->hattr[b->hslot[i] - 1];
    double q[2], uv[2], n[3];
    tg_domain_param(b->dm, c, q);
    to_uv(b->s, q, uv);
    long node = tg_wmesh_node(b->w, c);
    if (node >= 0 && b->w->gkind[node] == 1) {
        /* a grid node in this face's frame: the grid has its normal at
         * these parameters already (grids have one chart, sigma 1) */
        memcpy(n, &b->w->gnrm[3 * (size_t)node], sizeof n);
    } else {
        tg_surface_normal_c(b->s, q, c->chart, n);
        for (int k = 0; k < 3; k++)
            n[k] *= b->sigma[c->chart];
    }
    uint32_t a = add_attr(b, uv, n);
    if (a == UINT32_MAX || ga) {
        if (ga)
            *ga = a;
        return a;
    }
    if (add_key(b, c, a, i) || (2 * (size_t)b->nkeys > b->hcap && rehash(b)))
        return UINT32_MAX;
    return a;
}

/* The attribute of a corner on a collapsed row: its face's own limit
 * normal, approached from the side the face lies on. */
static uint32_t collapsed_attr(builder *b, const tg_dpt *c, const tg_dpt *other)
{
    double q[2], uv[2], n[3];
    tg_domain_param(b->dm, c, q);
    to_uv(b->s, q, uv);
    tg_surface_normal_limit(b->s, q, other->u[0] > c->u[0] ? 1 : -1, n);
    return add_attr(b, uv, n);
}

static int make_faces(builder *b)
{
    const tg_wmesh *w = b->w;
    tg_mesh *m = b->m;
    for (uint32_t f = 0; f < w->nf; f++) {
        tg_dpt c[3];
        tg_wmesh_corners(w, f, c);
        int rev = b->sigma[c[0].chart] < 0;
        m->fchart[f] = (uint8_t)c[0].chart;
        for (int k = 0; k < 3; k++) {
            int src = rev && k ? 3 - k : k;   /* reversed: corners 0, 2, 1 */
            uint32_t v = w->tri[3 * (size_t)f + src];
            uint32_t a = w->coll[v] ? collapsed_attr(b, &c[src], &c[(src + 1) % 3])
                                    : corner_attr(b, &c[src]);
            if (a == UINT32_MAX)
                return -1;
            m->tri[3 * (size_t)f + k] = v;
            m->tri_attr[3 * (size_t)f + k] = a;
        }
    }
    return 0;
}

/* ---- vertices --------------------------------------------------------------------- */

static void make_vertices(builder *b)
{
    const tg_wmesh *w = b->w;
    tg_mesh *m = b->m;
    memcpy(m->pos, w->pos, 3 * (size_t)w->nv * sizeof *m->pos);
    for (uint32_t v = 0; v < w->nv; v++) {
        double *q = &m->vparam[2 * (size_t)v], *n = &m->vnormal[3 * (size_t)v];
        tg_domain_param(b->dm, &w->vpt[v], q);
        m->vchart[v] = (uint8_t)w->vpt[v].chart;
        if (w->coll[v]) {
            m->vflags[v] = TG_VERT_COLLAPSED;
            continue;
        }
        long node = tg_wmesh_node(w, &w->vpt[v]);
        if (node >= 0 ? w->gkind[node] != 1 : !tg_surface_normal_c(b->s, q, w->vpt[v].chart, n))
            m->vflags[v] = TG_VERT_SINGULAR;
        else if (node >= 0)
            memcpy(n, &w->gnrm[3 * (size_t)node], 3 * sizeof *n);
        for (int k = 0; k < 3; k++)
            n[k] *= b->sigma[w->vpt[v].chart];
    }
}

/* A collapsed vertex whose faces' limit normals agree is a smooth point
 * (a pole): they all get the common normal.  Otherwise it is singular (an
 * apex, a horn point) and each face keeps its own. */
static int settle_poles(builder *b)
{
    tg_mesh *m = b->m;
    /* most surfaces have no collapsed row: then the three passes over
     * every corner below would find nothing */
    uint32_t first = 0;
    while (first < m->nverts && !(m->vflags[first] & TG_VERT_COLLAPSED))
        first++;
    if (first == m->nverts)
        return 0;
    double *sum = tg_big_alloc((3 * (size_t)m->nverts + 3) * sizeof *sum);
    double *dev = tg_big_alloc(((size_t)m->nverts + 1) * sizeof *dev);
    if (!sum || !dev) {
        tg_big_free(sum);
        tg_big_free(dev);
        return -1;
    }
    for (int pass = 0; pass < 3; pass++)
        for (size_t c = 0; c < 3 * (size_t)m->nfaces; c++) {
            uint32_t v = m->tri[c];
            if (!(m->vflags[v] & TG_VERT_COLLAPSED))
                continue;
            double *n = &m->normal[3 * (size_t)m->tri_attr[c]], *s = &sum[3 * (size_t)v];
            double len = norm3(s);
            if (pass == 0) {
                s[0] += n[0], s[1] += n[1], s[2] += n[2];
            } else if (pass == 1) {
                for (int k = 0; k < 3; k++)
                    dev[v] = fmax(dev[v], fabs(n[k] - (len > 0 ? s[k] / len : 0)));
            } else if (len > 0 && dev[v] < 1e-7) {
                for (int k = 0; k < 3; k++)
                    n[k] = m->vnormal[3 * (size_t)v + k] = s[k] / len;
            }
        }
    for (uint32_t v = 0; v < m->nverts; v++)
        if ((m->vflags[v] & TG_VERT_COLLAPSED) && !(norm3(&sum[3 * (size_t)v]) > 0 && dev[v] < 1e-7))
            m->vflags[v] |= TG_VERT_SINGULAR;
    tg_big_free(sum);
    tg_big_free(dev);
    return 0;
}

/* Corners whose attribute has no normal (a singular point off the
 * collapsed rows: a pinch point) get the normal of their own face. */
static int patch_missing_normals(builder *b)
{
    tg_mesh *m = b->m;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const double *p0 = m->pos + 3 * (size_t)m->tri[3 * f], *p1 = m->pos + 3 * (size_t)m->tri[3 * f + 1],
                     *p2 = m->pos + 3 * (size_t)m->tri[3 * f + 2];
        for (int c = 0; c < 3; c++) {
            uint32_t a = m->tri_attr[3 * f + c];
            const double *n = m->normal + 3 * (size_t)a;
            if (n[0] || n[1] || n[2])
                continue;
            double fn[3], uv[2] = {m->uv[2 * (size_t)a], m->uv[2 * (size_t)a + 1]};
            tri_normal(p0, p1, p2, fn);
            uint32_t na = add_attr(b, uv, fn);   /* may move m->uv: uv is a copy */
            if (na == UINT32_MAX)
                return -1;
            m->tri_attr[3 * f + c] = na;
            m->vflags[m->tri[3 * f + c]] |= TG_VERT_SINGULAR;
            b->patched++;
        }
    }
    return 0;
}

/* Drops attributes no corner uses (those patch_missing_normals replaced),
 * keeping the order of the others. */
static int compact_attrs(tg_mesh *m)
{
    uint32_t *map = tg_big_alloc((m->nattrs ? m->nattrs : 1) * sizeof *map), k = 0;
    if (!map)
        return -1;
    for (uint32_t a = 0; a < m->nattrs; a++)
        map[a] = UINT32_MAX;
    for (size_t c = 0; c < 3 * (size_t)m->nfaces; c++)
        map[m->tri_attr[c]] = 0;
    for (uint32_t a = 0; a < m->nattrs; a++) {
        if (map[a] == UINT32_MAX)
            continue;
        map[a] = k;
        memmove(m->uv + 2 * (size_t)k, m->uv + 2 * (size_t)a, 2 * sizeof(double));
        memmove(m->normal + 3 * (size_t)k, m->normal + 3 * (size_t)a, 3 * sizeof(double));
        k++;
    }
    for (size_t c = 0; c < 3 * (size_t)m->nfaces; c++)
        m->tri_attr[c] = map[m->tri_attr[c]];
    m->nattrs = k;
    tg_big_free(map);
    return 0;
}

/* ---- outward ----------------------------------------------------------------------- */

static int closed_by_construction(const builder *b)
{
    const tg_domain *dm = b->dm;
    if (dm->polygon) {
        for (int e = 0; e < b->s->poly.n; e++)
            for (int c = 0; c < 4; c++)
                if ((dm->charts >> c & 1) && !(dm->charts >> (c ^ dm->partner[e]) & 1))
                    return 0;
        return 1;
    }
    int ends = dm->periodic[0] ||
               (dm->row[0] != TG_EDGE_PLAIN && dm->row[dm->n[0]] != TG_EDGE_PLAIN);
    return dm->periodic[1] && ends;
}

/* Reverses every face and normal: the parametrization may run either way,
 * and closed surfaces must face outward. */
static void flip(tg_mesh *m)
{
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t t = m->tri[3 * f + 1];
        m->tri[3 * f + 1] = m->tri[3 * f + 2];
        m->tri[3 * f + 2] = t;
        t = m->tri_attr[3 * f + 1];
        m->tri_attr[3 * f + 1] = m->tri_attr[3 * f + 2];
        m->tri_attr[3 * f + 2] = t;
    }
    for (size_t a = 0; a < 3 * (size_t)m->nattrs; a++)
        m->normal[a] = -m->normal[a];
    for (size_t v = 0; v < 3 * (size_t)m->nverts; v++)
        m->vnormal[v] = -m->vnormal[v];
}

static void face_outward(const builder *b)
{
    const tg_mesh *m = b->m;
    if (!closed_by_construction(b))
        return;
    double vol = 0;
    for (uint32_t f = 0; f < m->nfaces; f++)
        vol += tri_volume(m->pos + 3 * (size_t)m->tri[3 * f], m->pos + 3 * (size_t)m->tri[3 * f + 1],
                          m->pos + 3 * (size_t)m->tri[3 * f + 2]);
    if (vol < 0)
        flip(b->m);
}

tg_mesh *tg_assemble(tg_wmesh *w, tg_diag *d)
{
    builder b;
    memset(&b, 0, sizeof b);
    b.w = w;
    b.dm = w->dm;
    b.s = w->s;
    orient_charts(&b);
    int rc = alloc_mesh(&b);
    if (!rc) {
        /* what the mesh holds is released from w at once: the faces are
         * made at the peak of a mesh's memory */
        make_vertices(&b);
        tg_wmesh_release_vertices(w);
        rc = make_faces(&b);
        tg_wmesh_free(w);
        /* every attribute has a corner until patch_missing_normals replaces
         * some: compaction only then */
        rc = rc || settle_poles(&b) || patch_missing_normals(&b) ||
             (b.patched && compact_attrs(b.m)) ? -1 : 0;
    }
    tg_big_free(b.hslot);
    tg_big_free(b.hkey);
    tg_big_free(b.hattr);
    tg_big_free(b.grida);
    if (rc) {
        tg_diag_plain(d, "out of memory");
        tg_mesh_free(b.m);
        return NULL;
    }
    face_outward(&b);
    return b.m;
}
