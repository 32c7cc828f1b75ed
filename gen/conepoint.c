/* conepoint.c - see conepoint.h. */
#include "conepoint.h"

#include "bigmem.h"
#include "geom.h"
#include "levelplanes.h"
#include "u64map.h"

#include <math.h>
#include <string.h>

/* A face whose centroid is off the level by more than this share of it
 * may bridge a cone point (levelsplit.c splits edges from the same
 * share). */
#define OFF_SHARE 0.015

/* The tip must lie this share of the level from it. */
#define LEVEL_SHARE 0.02

/* The three normals of a face at a cone point span space: their triple
 * product is at least this (at a crease, two of them nearly agree). */
#define MIN_SPREAD 0.02

/* refine() takes the tangent planes this share of the way from the tip to
 * the corners. */
#define REFINE_SHARE 0.25

/* A tip under a face whose weight on one corner is below this lies over
 * the opposite edge: that edge is split (split_edge). */
#define EDGE_SHARE 0.1

/* Bounds: faces taken together for one tip, corners whose planes find it,
 * tips, and flips around one tip. */
enum { MAX_MEMBERS = 32, MAX_CORNERS = 3 * MAX_MEMBERS, MAX_TIPS = 4096, MAX_FLIPS = 256 };

typedef struct {
    double at[3];           /* the first member's meeting point; once put,
                               the vertex's */
    uint32_t face[MAX_MEMBERS];
    int n, put;
} tip;

typedef struct {
    tg_soup *s;
    const tg_field *f;
    double level;
    tg_u64map edges;        /* directed edge (a << 32 | b) -> its face */
    uint32_t fan[MAX_FLIPS + 3]; /* the faces around the new vertex */
    int nfan;
} coner;

static const double *P(const tg_soup *s, uint32_t v)
{
    return &s->pos[3 * (size_t)v];
}

static void centroid(const tg_soup *s, const uint32_t t[3], double c[3])
{
    for (int k = 0; k < 3; k++)
        c[k] = (P(s, t[0])[k] + P(s, t[1])[k] + P(s, t[2])[k]) / 3;
}

/* How far face t's centroid is off the level, as a share of it. */
static double off_level(const tg_soup *s, const tg_field *f, double level, const uint32_t t[3])
{
    double c[3], foot[3];
    centroid(s, t, c);
    return fabs(tg_field_nearest(f, c, foot, NULL) - level) / level;
}

/* Where the tangent planes of face t's corners meet, when t may bridge a
 * cone point (see conepoint.h): 1 and the point in c. */
static int candidate(const tg_soup *s, const tg_field *f, double level,
                     const tg_level_avoid *avoid, const uint32_t t[3], double c[3])
{
    double g[3][3], n[3], mid[3];
    for (int k = 0; k < 3; k++) {
        if (s->apex[t[k]] || !tg_level_jumps(s, t[k], t[(k + 1) % 3], f->spacing))
            return 0;
        tg_level_normal(s, t[k], g[k]);
    }
    cross3(g[1], g[2], n);
    centroid(s, t, mid);
    return fabs(dot3(g[0], n)) >= MIN_SPREAD && off_level(s, f, level, t) > OFF_SHARE &&
           tg_level_planes_meet(s, t, 3, c) && dist3(c, mid) <= 2 * f->spacing &&
           !tg_level_avoided(avoid, c);
}

/* The candidate faces of s, gathered into tips (a face joins the first
 * tip whose point is within a cell of its own); their number. */
static int gather(const tg_soup *s, const tg_field *f, double level, const tg_level_avoid *avoid,
                  tip *tips)
{
    int n = 0;
    for (uint32_t i = 0; i < s->nfaces; i++) {
        double c[3];
        if (!candidate(s, f, level, avoid, &s->tri[3 * (size_t)i], c))
            continue;
        int j = 0;
        while (j < n && !(dist3(tips[j].at, c) < f->spacing))
            j++;
        if (j == n) {
            if (n == MAX_TIPS)
                continue;
            memcpy(tips[n].at, c, sizeof c);
            tips[n].put = 0;
            tips[n++].n = 0;
        }
        if (tips[j].n < MAX_MEMBERS)
            tips[j].face[tips[j].n++] = i;
    }
    return n;
}

/* Moves c, where the corners' tangent planes meet, to where the tangent
 * planes a quarter of the way from c to each corner meet: the corners lie
 * up to a cell from the tip, and their planes miss it by about cell^2 over
 * twice the offset's radius of curvature, which the closer planes cut by
 * sixteen.  The closer points are put on the level from their feet.  0
 * when the closer planes do not meet. */
static int refine(const tg_soup *s, const tg_field *f, double level, const uint32_t *v, int n,
                  double c[3])
{
    double x[MAX_CORNERS][3], g[MAX_CORNERS][3];
    for (int i = 0; i < n; i++) {
        double p[3], q[3];
        for (int k = 0; k < 3; k++)
            p[k] = c[k] + REFINE_SHARE * (P(s, v[i])[k] - c[k]);
        tg_field_nearest(f, p, q, NULL);
        sub3(p, q, g[i]);
        if (!normalize3(g[i]))
            return 0;
        for (int k = 0; k < 3; k++)
            x[i][k] = q[k] + level * g[i][k];
    }
    return tg_planes_meet((const double (*)[3])x, (const double (*)[3])g, n, c);
}

/* The tip's point from the planes of all its faces' corners, on the level
 * (foot in foot), and the mean of their normals, the cone's axis, in
 * axis; 0 when there is none near its first point. */
static int tip_point(const tg_soup *s, const tg_field *f, double level, const tip *tp,
                     double c[3], double foot[3], double axis[3])
{
    uint32_t v[MAX_CORNERS];
    int n = 0;
    for (int i = 0; i < tp->n; i++)
        for (int k = 0; k < 3; k++) {
            uint32_t x = s->tri[3 * (size_t)tp->face[i] + k];
            int j = 0;
            while (j < n && v[j] != x)
                j++;
            if (j == n)
                v[n++] = x;
        }
    return tg_level_mean_normal(s, v, n, axis) && tg_level_planes_meet(s, v, n, c) &&
           dist3(c, tp->at) < f->spacing && refine(s, f, level, v, n, c) &&
           dist3(c, tp->at) < f->spacing && tg_level_onto(s, f, level, LEVEL_SHARE, v, n, c, foot);
}

/* How far along the ray from c in direction u face t lies, when the ray
 * meets it, and the corner of t with the least weight where it does (in
 * *weak, that weight in *least); INFINITY when it does not. */
static double ray_hits(const tg_soup *s, const uint32_t t[3], const double c[3],
                       const double u[3], int *weak, double *least)
{
    double e1[3], e2[3], p[3], w[3], q[3];
    *weak = 0;
    *least = 1;
    sub3(P(s, t[1]), P(s, t[0]), e1);
    sub3(P(s, t[2]), P(s, t[0]), e2);
    cross3(u, e2, p);
    double det = dot3(e1, p);
    if (!(fabs(det) > 0))
        return INFINITY;
    sub3(c, P(s, t[0]), w);
    double a = dot3(w, p) / det;
    cross3(w, e1, q);
    double b = dot3(u, q) / det, along = dot3(e2, q) / det;
    double bary[3] = {1 - a - b, a, b};
    *weak = bary[1] < bary[0] ? 1 : 0;
    *weak = bary[2] < bary[*weak] ? 2 : *weak;
    *least = bary[*weak];
    return a >= 0 && b >= 0 && a + b <= 1 && along >= 0 ? along : INFINITY;
}

static uint64_t dkey(uint32_t a, uint32_t b)
{
    return (uint64_t)a << 32 | b;
}

static uint32_t *T(const coner *cn, uint32_t face)
{
    return &cn->s->tri[3 * (size_t)face];
}

/* Records face `face`'s three directed edges; -1 when memory runs out. */
static int note_face(coner *cn, uint32_t face)
{
    const uint32_t *t = T(cn, face);
    for (int k = 0; k < 3; k++)
        if (tg_u64map_set(&cn->edges, dkey(t[k], t[(k + 1) % 3]), face))
            return -1;
    return 0;
}

/* The face beyond face `face`'s edge (p, q), which has it as (q, p), and
 * that face's third corner in *r; UINT32_MAX when there is none (or the
 * map's face has changed since). */
static uint32_t face_beyond(const coner *cn, uint32_t face, uint32_t p, uint32_t q, uint32_t *r)
{
    uint32_t other = tg_u64map_get(&cn->edges, dkey(q, p));
    if (other == UINT32_MAX || other == face)
        return UINT32_MAX;
    const uint32_t *u = T(cn, other);
    int j = u[0] == q ? 0 : u[1] == q ? 1 : u[2] == q ? 2 : -1;
    if (j < 0 || u[(j + 1) % 3] != p)
        return UINT32_MAX;
    *r = u[(j + 2) % 3];
    return other;
}

/* Whether the faces a, b, c turn the way the offset does (was: the face
 * they come from). */
static int all_out(const tg_soup *s, const uint32_t (*t)[3], int n, const uint32_t was[3])
{
    for (int i = 0; i < n; i++)
        if (!tg_level_face_out(s, t[i], was))
            return 0;
    return 1;
}

/* Puts faces out[0 .. n) in place of faces in[0 .. nin) and after the
 * others, as the fan around the new vertex; 1, or -1 when memory runs
 * out. */
static int install(coner *cn, const uint32_t *in, int nin, const uint32_t (*out)[3], int n)
{
    cn->nfan = 0;
    for (int i = 0; i < n; i++) {
        uint32_t g = i < nin ? in[i] : tg_soup_add_face(cn->s, out[i]);
        if (g == UINT32_MAX)
            return -1;
        if (i < nin)
            memcpy(T(cn, g), out[i], sizeof out[i]);
        cn->fan[cn->nfan++] = g;
    }
    for (int i = 0; i < n; i++)
        if (note_face(cn, cn->fan[i]))
            return -1;
    return 1;
}

/* Splits face `face` in three at the new vertex x; 1 when it does (the
 * three faces turn the right way), 0 when not, -1 when memory runs out. */
static int split_at(coner *cn, uint32_t face, uint32_t x)
{
    uint32_t t[3], out[3][3];
    memcpy(t, T(cn, face), sizeof t);
    for (int k = 0; k < 3; k++) {
        out[k][0] = t[k];
        out[k][1] = t[(k + 1) % 3];
        out[k][2] = x;
    }
    if (!all_out(cn->s, out, 3, t))
        return 0;
    return install(cn, &face, 1, out, 3);
}

/* Splits the edge of face `face` from its corner k to the next, and the
 * face beyond it, at the new vertex x, which lies over that edge rather
 * than inside the face (splitting the face in three would make a sliver
 * across the edge); 1 when it does (the four faces turn the right way), 0
 * when not, -1 when memory runs out. */
static int split_edge(coner *cn, uint32_t face, int k, uint32_t x)
{
    uint32_t t[3];
    memcpy(t, T(cn, face), sizeof t);
    uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3], w;
    uint32_t other = face_beyond(cn, face, a, b, &w);
    if (other == UINT32_MAX)
        return 0;
    const uint32_t *u = T(cn, other);
    uint32_t out[4][3] = {{a, x, c}, {b, x, w}, {x, b, c}, {x, a, w}}, in[2] = {face, other};
    if (!all_out(cn->s, out, 1, t) || !all_out(cn->s, out + 2, 1, t) ||
        !all_out(cn->s, out + 1, 1, u) || !all_out(cn->s, out + 3, 1, u))
        return 0;
    return install(cn, in, 2, out, 4);
}

/* Whether r is a corner of a face around the new vertex (an edge to it
 * exists already). */
static int in_fan(const coner *cn, uint32_t r)
{
    for (int i = 0; i < cn->nfan; i++) {
        const uint32_t *t = T(cn, cn->fan[i]);
        if (t[0] == r || t[1] == r || t[2] == r)
            return 1;
    }
    return 0;
}

/* Flips the edge of fan face `face` (x, p, q) opposite x, to x and the far
 * corner r of the face beyond, when both new faces turn the right way and
 * lie nearer the level than the two old ones; 1 when it flips, -1 when
 * memory runs out. */
static int flip_opposite(coner *cn, uint32_t face, uint32_t x)
{
    uint32_t *t = T(cn, face), a[3], r;
    int k = t[0] == x ? 0 : t[1] == x ? 1 : 2;
    uint32_t p = t[(k + 1) % 3], q = t[(k + 2) % 3];
    uint32_t other = face_beyond(cn, face, p, q, &r);
    if (other == UINT32_MAX || r == x || in_fan(cn, r))
        return 0;
    uint32_t *u = T(cn, other), out[2][3] = {{x, p, r}, {x, r, q}};
    memcpy(a, t, sizeof a);
    if (!all_out(cn->s, out, 2, a) || !all_out(cn->s, out + 1, 1, u))
        return 0;
    const tg_field *f = cn->f;
    double before = fmax(off_level(cn->s, f, cn->level, t), off_level(cn->s, f, cn->level, u));
    double after = fmax(off_level(cn->s, f, cn->level, out[0]),
                        off_level(cn->s, f, cn->level, out[1]));
    if (!(after < before))
        return 0;
    memcpy(t, out[0], sizeof out[0]);
    memcpy(u, out[1], sizeof out[1]);
    cn->fan[cn->nfan++] = other;
    return note_face(cn, face) || note_face(cn, other) ? -1 : 1;
}

/* Flips the edges around new vertex x to it while that helps (at most
 * MAX_FLIPS); -1 when memory runs out. */
static int flip_around(coner *cn, uint32_t x)
{
    for (int changed = 1, flips = 0; changed && flips < MAX_FLIPS;) {
        changed = 0;
        for (int i = 0; i < cn->nfan && flips < MAX_FLIPS; i++) {
            int rc = flip_opposite(cn, cn->fan[i], x);
            if (rc < 0)
                return -1;
            flips += rc;
            changed |= rc;
        }
    }
    return 0;
}

/* The faces around vertex v, one of whose faces is `face`, into cn->fan
 * (in turn, by the edges' faces); their number, 0 when they are more than
 * the fan holds or do not close around v. */
static int fan_of(coner *cn, uint32_t v, uint32_t face)
{
    cn->nfan = 0;
    for (uint32_t g = face; cn->nfan < MAX_FLIPS;) {
        const uint32_t *t = T(cn, g);
        int k = t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
        if (k < 0)
            return cn->nfan = 0;
        cn->fan[cn->nfan++] = g;
        g = tg_u64map_get(&cn->edges, dkey(t[(k + 1) % 3], v));
        if (g == face)
            return cn->nfan;
        if (g == UINT32_MAX)
            return cn->nfan = 0;
    }
    return cn->nfan = 0;
}

/* The largest share of the level by which a fan face's centroid is off. */
static double fan_off(const coner *cn)
{
    double off = 0;
    for (int i = 0; i < cn->nfan; i++)
        off = fmax(off, off_level(cn->s, cn->f, cn->level, T(cn, cn->fan[i])));
    return off;
}

/* Moves the corner of tip tp's faces nearest to c onto c (foot: its foot),
 * when it is within a cell of c, every face around it then turns the right way and the faces lie
 * nearer the level: a narrow pit, whose tip lies under a corner rather
 * than a face.  The vertex moved, with the faces around it in cn->fan;
 * UINT32_MAX when none is. */
static uint32_t snap_to(coner *cn, const tip *tp, const double c[3], const double foot[3])
{
    tg_soup *s = cn->s;
    uint32_t w = UINT32_MAX, face = 0;
    for (int i = 0; i < tp->n; i++)
        for (int k = 0; k < 3; k++) {
            uint32_t v = T(cn, tp->face[i])[k];
            if (!s->apex[v] && (w == UINT32_MAX || dist3(P(s, v), c) < dist3(P(s, w), c))) {
                w = v;
                face = tp->face[i];
            }
        }
    if (w == UINT32_MAX || !(dist3(P(s, w), c) <= cn->f->spacing) || !fan_of(cn, w, face))
        return UINT32_MAX;
    double was[3], was_foot[3], before = fan_off(cn);
    memcpy(was, P(s, w), sizeof was);
    memcpy(was_foot, &s->foot[3 * (size_t)w], sizeof was_foot);
    memcpy(&s->pos[3 * (size_t)w], c, sizeof was);
    memcpy(&s->foot[3 * (size_t)w], foot, sizeof was_foot);
    s->apex[w] = 1;
    int ok = fan_off(cn) < before;
    for (int i = 0; i < cn->nfan && ok; i++)
        ok = tg_level_face_out(s, T(cn, cn->fan[i]), T(cn, cn->fan[i]));
    if (!ok) {
        memcpy(&s->pos[3 * (size_t)w], was, sizeof was);
        memcpy(&s->foot[3 * (size_t)w], was_foot, sizeof was_foot);
        s->apex[w] = 0;
        return UINT32_MAX;
    }
    return w;
}

/* put_tip's vertex at c (foot: its foot; axis: the cone's axis): into a
 * face, or over an edge of the face above it into the edge, or a corner
 * moved there. */
static int put_at(coner *cn, const tip *tp, const double c[3], const double foot[3],
                  const double axis[3])
{
    tg_soup *s = cn->s;
    uint32_t x = tg_soup_add_vertex(s, c, foot, 1);
    if (x == UINT32_MAX)
        return -1;
    int order[MAX_MEMBERS], above[MAX_MEMBERS], weak[MAX_MEMBERS], n = 0;
    double key[MAX_MEMBERS], least[MAX_MEMBERS];
    for (int i = 0; i < tp->n; i++) {
        const uint32_t *t = T(cn, tp->face[i]);
        double q[3], along = ray_hits(s, t, c, axis, &weak[i], &least[i]);
        above[i] = along < INFINITY;
        key[i] = above[i] ? along : tg_closest_on_tri(c, P(s, t[0]), P(s, t[1]), P(s, t[2]), q);
        int j = n++;
        while (j > 0 && (above[order[j - 1]] < above[i] ||
                         (above[order[j - 1]] == above[i] && key[order[j - 1]] > key[i]))) {
            order[j] = order[j - 1];
            j--;
        }
        order[j] = i;
    }
    for (int i = 0; i < n; i++) {
        int o = order[i], rc = split_at(cn, tp->face[o], x);
        if (!rc && above[o] && least[o] < EDGE_SHARE)
            rc = split_edge(cn, tp->face[o], (weak[o] + 1) % 3, x);
        if (rc)
            return rc < 0 ? -1 : flip_around(cn, x) ? -1 : 1;
    }
    s->nverts--;
    uint32_t w = snap_to(cn, tp, c, foot);
    return w == UINT32_MAX ? 0 : flip_around(cn, w) ? -1 : 1;
}

/* Puts the vertex of tip tips[i] into one of its faces that takes it:
 * the one above it along the cone's axis first, then the others from the
 * nearest; else moves a corner there (snap_to).  Not within two cells of
 * a tip put before (its faces' points scatter around it).  1 when it is
 * put, 0 when not, -1 when memory runs out. */
static int put_tip(coner *cn, tip *tips, int i)
{
    tg_soup *s = cn->s;
    tip *tp = &tips[i];
    double c[3], foot[3], axis[3];
    if (!tip_point(s, cn->f, cn->level, tp, c, foot, axis))
        return 0;
    for (int j = 0; j < i; j++)
        if (tips[j].put && dist3(tips[j].at, c) < 2 * cn->f->spacing)
            return 0;
    memcpy(tp->at, c, sizeof c);
    int rc = put_at(cn, tp, c, foot, axis);
    tp->put = rc > 0;
    return rc;
}

long tg_cone_points(tg_soup *s, const tg_field *f, double level, const tg_level_avoid *avoid)
{
    tip *tips = tg_big_alloc(MAX_TIPS * sizeof *tips);
    if (!tips)
        return -1;
    int n = gather(s, f, level, avoid, tips);
    coner cn = {.s = s, .f = f, .level = level};
    long put = 0;
    if (n && tg_u64map_init(&cn.edges, 3 * (size_t)s->nfaces) == 0) {
        for (uint32_t i = 0; i < s->nfaces && put >= 0; i++)
            put = note_face(&cn, i);
        for (int i = 0; i < n && put >= 0; i++) {
            int rc = put_tip(&cn, tips, i);
            put = rc < 0 ? -1 : put + rc;
        }
        tg_u64map_free(&cn.edges);
    } else if (n) {
        put = -1;
    }
    tg_big_free(tips);
    return put;
}
