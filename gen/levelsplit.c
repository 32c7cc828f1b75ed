/* levelsplit.c - see levelsplit.h. */
#include "levelsplit.h"

#include "bigmem.h"
#include "conepoint.h"
#include "geom.h"
#include "levelplanes.h"
#include "u64map.h"

#include <math.h>
#include <string.h>

/* A new vertex must lie this share of the level from it. */
#define LEVEL_SHARE 0.02

/* An edge whose middle, or the longest edge of a face whose centroid, is
 * off the level by more than this share of it is split, in at most
 * CHORD_ROUNDS rounds, each of which halves the edges it splits. */
#define CHORD_SHARE 0.015
enum { CHORD_ROUNDS = 3 };

/* New vertices closer than this share of a cell may be merged. */
#define MERGE_SHARE 0.25

static const double *P(const tg_soup *s, uint32_t v)
{
    return &s->pos[3 * (size_t)v];
}

static void midpoint(const tg_soup *s, uint32_t a, uint32_t b, double m[3])
{
    for (int k = 0; k < 3; k++)
        m[k] = (P(s, a)[k] + P(s, b)[k]) / 2;
}

static uint64_t edge_key(uint32_t a, uint32_t b)
{
    return a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
}

typedef struct {
    tg_soup *s;
    const tg_field *f;
    double level;
    tg_u64map edges;        /* edge -> index in split */
    uint32_t *split;        /* its new vertex, or UINT32_MAX */
    uint32_t *merged;       /* per new vertex (from first): the one it was
                               merged into, or itself */
    uint32_t nsplit, capsplit, first;
    uint32_t recent;        /* the first vertex of the round before (chord
                               rounds look only at edges from there on) */
    const tg_level_avoid *avoid;
} splitter;

int tg_level_avoided(const tg_level_avoid *a, const double x[3])
{
    for (uint32_t i = 0; a && i < a->n; i++)
        if (dist3(x, &a->at[3 * (size_t)i]) < a->radius)
            return 1;
    return 0;
}

static uint32_t merged_root(const splitter *sp, uint32_t v)
{
    while (sp->merged[v - sp->first] != v)
        v = sp->merged[v - sp->first];
    return v;
}

/* The new vertex of edge (a, b), or UINT32_MAX. */
static uint32_t split_of(const splitter *sp, uint32_t a, uint32_t b)
{
    uint32_t i = tg_u64map_get(&sp->edges, edge_key(a, b));
    return i == UINT32_MAX || sp->split[i] == UINT32_MAX ? UINT32_MAX
                                                           : merged_root(sp, sp->split[i]);
}

/* Splits edge (a, b) at x (foot q; apex: on a crease).  Returns 0, or -1
 * when memory runs out. */
static int add_split(splitter *sp, uint32_t a, uint32_t b, const double x[3], const double q[3],
                     int apex)
{
    if (sp->nsplit == sp->capsplit) {
        uint32_t cap = sp->capsplit ? 2 * sp->capsplit : 1024;
        uint32_t *p = tg_big_realloc(sp->split, (size_t)cap * sizeof *p);
        if (p)
            sp->split = p;
        uint32_t *r = p ? tg_big_realloc(sp->merged, (size_t)cap * sizeof *r) : NULL;
        if (!r)
            return -1;
        sp->merged = r;
        sp->capsplit = cap;
    }
    uint32_t v = tg_soup_add_vertex(sp->s, x, q, apex);
    if (v == UINT32_MAX || tg_u64map_put(&sp->edges, edge_key(a, b), sp->nsplit) == UINT32_MAX)
        return -1;
    sp->merged[v - sp->first] = v;
    sp->split[sp->nsplit++] = v;
    return 0;
}

/* Splits edge (a, b) at its crease point when it crosses a crease and the
 * point passes the checks on the level and the distance. */
static int propose_crease(splitter *sp, uint32_t a, uint32_t b)
{
    tg_soup *s = sp->s;
    double c[3], foot[3], mid[3];
    uint32_t v[2] = {a, b};
    if (s->apex[a] || s->apex[b] || !tg_level_jumps(s, a, b, sp->f->spacing) ||
        !tg_level_planes_meet(s, v, 2, c))
        return 0;
    midpoint(s, a, b, mid);
    if (tg_level_avoided(sp->avoid, mid) || !(dist3(c, mid) <= 2 * dist3(P(s, a), P(s, b))) ||
        !tg_level_onto(s, sp->f, sp->level, LEVEL_SHARE, v, 2, c, foot))
        return 0;
    return add_split(sp, a, b, c, foot, 1);
}

/* Splits edge (a, b) at x, its middle mid moved onto the level along the
 * distance's gradient (mid's distance is d, its foot q), if that lands
 * within LEVEL_SHARE of the level and near the edge (not on another
 * sheet). */
static int split_onto_level(splitter *sp, uint32_t a, uint32_t b, const double mid[3], double d,
                            const double q[3])
{
    double g[3], x[3], foot[3];
    sub3(mid, q, g);
    if (!normalize3(g))
        return 0;
    for (int k = 0; k < 3; k++)
        x[k] = mid[k] + (sp->level - d) * g[k];
    if (!(fabs(tg_field_nearest(sp->f, x, foot, NULL) - sp->level) <= LEVEL_SHARE * sp->level) ||
        !(dist3(x, mid) <= dist3(P(sp->s, a), P(sp->s, b)) / 2))
        return 0;
    return add_split(sp, a, b, x, foot, 0);
}

/* Whether the faces around the points v[0 .. n) can stand CHORD_SHARE / 2
 * of the level off it: an arc of length l that turns by angle t stands
 * l t / 8 off its chord, the middle of a face up to l t / 6. */
static int may_bend(const splitter *sp, const uint32_t *v, int n, double per)
{
    double len = 0, turn = 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double gi[3], gj[3];
            tg_level_normal(sp->s, v[i], gi);
            tg_level_normal(sp->s, v[j], gj);
            len = fmax(len, dist3(P(sp->s, v[i]), P(sp->s, v[j])));
            turn = fmax(turn, dist3(gi, gj));
        }
    return len * turn * per > CHORD_SHARE * sp->level / 2;
}

/* Splits edge (a, b) where its middle is off the level by more than
 * CHORD_SHARE of it. */
static int propose_chord(splitter *sp, uint32_t a, uint32_t b)
{
    double mid[3], foot[3];
    uint32_t v[2] = {a, b};
    if ((a < sp->recent && b < sp->recent) || !may_bend(sp, v, 2, 1.0 / 8))
        return 0;   /* looked at in the round before, or flat */
    midpoint(sp->s, a, b, mid);
    if (tg_level_avoided(sp->avoid, mid))
        return 0;
    double d = tg_field_nearest(sp->f, mid, foot, NULL);
    if (!(fabs(d - sp->level) > CHORD_SHARE * sp->level))
        return 0;
    return split_onto_level(sp, a, b, mid, d, foot);
}

/* Splits the longest edge of face t where its middle (the centroid) is
 * off the level by more than CHORD_SHARE of it and none of its edges is
 * split yet (a face bent across its long side, whose edges are not). */
static int propose_centroid(splitter *sp, const uint32_t t[3])
{
    double c[3] = {0, 0, 0}, foot[3], mid[3];
    int longest = 0;
    if ((t[0] < sp->recent && t[1] < sp->recent && t[2] < sp->recent) ||
        !may_bend(sp, t, 3, 1.0 / 6))
        return 0;
    for (int k = 0; k < 3; k++) {
        if (split_of(sp, t[k], t[(k + 1) % 3]) != UINT32_MAX)
            return 0;
        if (dist3(P(sp->s, t[k]), P(sp->s, t[(k + 1) % 3])) >
            dist3(P(sp->s, t[longest]), P(sp->s, t[(longest + 1) % 3])))
            longest = k;
        for (int i = 0; i < 3; i++)
            c[i] += P(sp->s, t[k])[i] / 3;
    }
    if (tg_level_avoided(sp->avoid, c) ||
        !(fabs(tg_field_nearest(sp->f, c, foot, NULL) - sp->level) > CHORD_SHARE * sp->level))
        return 0;
    uint32_t a = t[longest], b = t[(longest + 1) % 3];
    midpoint(sp->s, a, b, mid);
    double d = tg_field_nearest(sp->f, mid, foot, NULL);
    return split_onto_level(sp, a, b, mid, d, foot);
}

/* The faces of face t with crease vertices x[k] on its edges (t[k],
 * t[k + 1]) (UINT32_MAX: not split) into out; their number.  With two
 * edges split, the quad left is cut along its shorter diagonal, or the
 * other one when other is set. */
static int split_face(const tg_soup *s, const uint32_t t[3], const uint32_t x[3], int other,
                      uint32_t out[4][3])
{
    int n = (x[0] != UINT32_MAX) + (x[1] != UINT32_MAX) + (x[2] != UINT32_MAX), r = 0;
    /* rotate: one split on edge 0; two with edge 2 whole */
    if (n == 1)
        while (x[r] == UINT32_MAX)
            r++;
    if (n == 2)
        while (x[(r + 2) % 3] != UINT32_MAX)
            r++;
    uint32_t v0 = t[r], v1 = t[(r + 1) % 3], v2 = t[(r + 2) % 3];
    uint32_t x0 = x[r], x1 = x[(r + 1) % 3], x2 = x[(r + 2) % 3];
#define FACE(i, a, b, c) (out[i][0] = (a), out[i][1] = (b), out[i][2] = (c))
    switch (n) {
    case 0:
        FACE(0, v0, v1, v2);
        return 1;
    case 1:
        FACE(0, v0, x0, v2);
        FACE(1, x0, v1, v2);
        return 2;
    case 2:
        FACE(0, x0, v1, x1);
        if ((dist3(P(s, x0), P(s, v2)) < dist3(P(s, v0), P(s, x1))) != other) {
            FACE(1, v0, x0, v2);
            FACE(2, x0, x1, v2);
        } else {
            FACE(1, v0, x0, x1);
            FACE(2, v0, x1, v2);
        }
        return 3;
    default:
        FACE(0, v0, x0, x2);
        FACE(1, x0, v1, x1);
        FACE(2, x2, x1, v2);
        FACE(3, x0, x1, x2);
        return 4;
    }
#undef FACE
}

static void face_splits(const splitter *sp, const uint32_t t[3], uint32_t x[3])
{
    for (int k = 0; k < 3; k++)
        x[k] = split_of(sp, t[k], t[(k + 1) % 3]);
}

/* The split faces of face t into out, as split_face with the diagonal
 * that turns every face the right way; their number, or 0 when neither
 * does. */
static int good_split(const splitter *sp, const uint32_t t[3], uint32_t out[4][3])
{
    uint32_t x[3];
    face_splits(sp, t, x);
    for (int other = 0; other < 2; other++) {
        int n = split_face(sp->s, t, x, other, out), ok = 1, kept = 0;
        for (int i = 0; i < n && ok; i++) {
            const uint32_t *o = out[i];
            if (o[0] == o[1] || o[1] == o[2] || o[2] == o[0])
                continue;   /* between two merged crease vertices */
            ok = n == 1 || tg_level_face_out(sp->s, o, t);
            memmove(out[kept++], o, sizeof out[0]);
        }
        if (ok && kept)
            return kept;
    }
    return 0;
}

/* Merges two crease vertices of face t that lie within MERGE_SHARE of a
 * cell (a sliver between them turns either way), the later into the
 * earlier; 1 when it merged two. */
static int merge_close(splitter *sp, const uint32_t t[3])
{
    uint32_t x[3];
    face_splits(sp, t, x);
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) {
            uint32_t a = x[i] < x[j] ? x[i] : x[j], b = x[i] ^ x[j] ^ a;
            if (x[i] == UINT32_MAX || x[j] == UINT32_MAX || a == b ||
                !(dist3(P(sp->s, a), P(sp->s, b)) < MERGE_SHARE * sp->f->spacing))
                continue;
            sp->merged[b - sp->first] = a;
            return 1;
        }
    return 0;
}

/* Undoes the first split of face t without which it has a good split; 1
 * when there is one. */
static int undo_one(splitter *sp, const uint32_t t[3])
{
    for (int k = 0; k < 3; k++) {
        uint32_t i = tg_u64map_get(&sp->edges, edge_key(t[k], t[(k + 1) % 3])), out[4][3];
        if (i == UINT32_MAX || sp->split[i] == UINT32_MAX)
            continue;
        uint32_t v = sp->split[i];
        sp->split[i] = UINT32_MAX;
        if (good_split(sp, t, out))
            return 1;
        sp->split[i] = v;
    }
    return 0;
}

/* Settles the splits: where no split of a face turns all its faces the
 * right way, merges its close crease vertices, or else undoes one of its
 * splits, or all; until every face has a good split. */
static void settle(splitter *sp)
{
    for (int changed = 1; changed;) {
        changed = 0;
        for (uint32_t f = 0; f < sp->s->nfaces; f++) {
            const uint32_t *t = &sp->s->tri[3 * (size_t)f];
            uint32_t out[4][3];
            if (good_split(sp, t, out))
                continue;
            changed = 1;
            if (!merge_close(sp, t) && !undo_one(sp, t))
                for (int k = 0; k < 3; k++) {
                    uint32_t i = tg_u64map_get(&sp->edges, edge_key(t[k], t[(k + 1) % 3]));
                    if (i != UINT32_MAX)
                        sp->split[i] = UINT32_MAX;
                }
        }
    }
}

/* Replaces the faces of s by their split faces; -1 when memory runs out. */
static int apply(splitter *sp)
{
    tg_soup *s = sp->s;
    uint32_t n = 0, nf = s->nfaces;
    uint32_t *tri = tg_big_alloc(3 * 4 * ((size_t)nf + 1) * sizeof *tri);
    if (!tri)
        return -1;
    for (uint32_t f = 0; f < nf; f++) {
        uint32_t out[4][3];
        int k = good_split(sp, &s->tri[3 * (size_t)f], out);
        memcpy(&tri[3 * (size_t)n], out, (size_t)k * sizeof out[0]);
        n += (uint32_t)k;
    }
    tg_big_free(s->tri);
    s->tri = tri;
    s->nfaces = s->capfaces = n;
    return 0;
}

/* One round of splits of the edges of s, across creases or where their
 * middles are off the level (only edges with an end from vertex recent
 * on); the number of edges split, or -1 when memory runs out (s as it
 * was, apart from capacity). */
static long split_round(tg_soup *s, const tg_field *f, double level, int chord,
                        uint32_t recent, const tg_level_avoid *avoid)
{
    splitter sp = {.s = s, .f = f, .level = level, .first = s->nverts, .recent = recent,
                   .avoid = avoid};
    long rc = -1;
    if (tg_u64map_init(&sp.edges, 1024))
        return -1;
    for (size_t i = 0; i < 3 * (size_t)s->nfaces; i++) {
        uint32_t a = s->tri[i], b = s->tri[i / 3 * 3 + (i + 1) % 3];
        if (a < b && (chord ? propose_chord : propose_crease)(&sp, a, b))
            goto out;
    }
    for (uint32_t i = 0; chord && i < s->nfaces; i++)
        if (propose_centroid(&sp, &s->tri[3 * (size_t)i]))
            goto out;
    settle(&sp);
    rc = 0;
    for (uint32_t i = 0; i < sp.nsplit; i++)
        rc += sp.split[i] != UINT32_MAX;
    if (rc && apply(&sp))
        rc = -1;
out:
    if (rc <= 0)
        s->nverts = sp.first;
    tg_u64map_free(&sp.edges);
    tg_big_free(sp.split);
    tg_big_free(sp.merged);
    return rc;
}

long tg_level_split(tg_soup *s, const tg_field *f, double level, const tg_level_avoid *avoid)
{
    long total = tg_cone_points(s, f, level, avoid);
    if (total >= 0) {
        long n = split_round(s, f, level, 0, 0, avoid);
        total = n < 0 ? n : total + n;
    }
    uint32_t recent = 0;
    for (int r = 0; r < CHORD_ROUNDS && total >= 0; r++) {
        uint32_t first = s->nverts;
        long n = split_round(s, f, level, 1, recent, avoid);
        recent = first;
        if (n <= 0) {
            total = n < 0 ? n : total;
            break;
        }
        total += n;
    }
    return total;
}
