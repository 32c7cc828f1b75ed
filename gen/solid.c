/* solid.c - the offset solid of any surface: a fine mesh of it, its
 * distance field, marching tetrahedra at half the thickness, and
 * simplification (toricgen.h, "offset solids"). */
#include "levelsplit.h"
#include "crossing.h"
#include "decimate.h"
#include "bigmem.h"
#include "diag.h"
#include "distfield.h"
#include "geom.h"
#include "marching.h"
#include "stats.h"
#include "unionfind.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Grid spacing per thickness: the marching triangles then stay within
 * about 1 % of h of the offset where it is round (open rims, radius h/2). */
enum { CELLS_PER_THICKNESS = 5 };

/* The fine mesh's chord error, the simplifier's and the largest distance
 * of an edge's midpoint from the offset, per accuracy. */
#define SOURCE_SHARE 0.1
#define SIMPLIFY_SHARE 0.25

/* Tries of splitting the boundary's edges onto the offset (levelsplit.h)
 * that leave out the places where the attempt before made faces cross (by
 * AVOID_CELLS grid cells around them, at most MAX_AVOID places). */
enum { SPLIT_TRIES = 3, MAX_AVOID = 4096, AVOID_CELLS = 1 };

/* Decimations tried again when the one before made faces cross, each with
 * the vertices near the crossing faces fixed (within 2, 4, 8 grid cells
 * of their bounding boxes), for at most MAX_FIX_FACES crossing faces. */
enum { FIX_ROUNDS = 3, MAX_FIX_FACES = 256 };

/* The largest size (bounding-box diagonal) per thickness: the marching
 * triangles grow as (size / thickness)^2, some 300 k at 25 and past
 * TG_MAX_FACES beyond about 200, which the fine mesh and the grid would
 * take long to learn. */
#define MAX_SIZE_PER_THICKNESS 200

/* Refuses a thickness too small for the surface's size, measured on a
 * coarse mesh. */
static int check_size(const tg_surface *s, const tg_solid_options *o, tg_diag *d)
{
    tg_mesh_options mo = {.tolerance = 1e-2};
    tg_mesh *m = tg_mesh_build(s, &mo, d);
    if (!m)
        return -1;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++) {
        lo[i % 3] = fmin(lo[i % 3], m->pos[i]);
        hi[i % 3] = fmax(hi[i % 3], m->pos[i]);
    }
    int projective = m->projective;
    tg_mesh_free(m);
    double e[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    double size = o->scale * sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if (projective) {
        tg_diag_plain(d, "%s meets infinity: it has no bounded solid", tg_surface_name(s));
        return -1;
    }
    if (!(o->thickness * MAX_SIZE_PER_THICKNESS >= size)) {
        tg_diag_plain(d, "thickness %g is too small for the surface's size %g: the offset "
                         "solid needs a thickness of at least size/%d = %g",
                      o->thickness, size, MAX_SIZE_PER_THICKNESS, size / MAX_SIZE_PER_THICKNESS);
        return -1;
    }
    return 0;
}

/* A mesh of s with chord error err (paper units), scaled. */
static tg_mesh *source_mesh(const tg_surface *s, double scale, double err, tg_diag *d)
{
    tg_mesh_options mo = {.tolerance_abs = err, .isotropic = 1};
    tg_mesh *m = tg_mesh_build(s, &mo, d);
    for (size_t i = 0; m && i < 3 * (size_t)m->nverts; i++)
        m->pos[i] *= scale;
    return m;
}

/* Connected components of the faces of m across their edges. */
static uint32_t count_shells(const tg_mesh *m, const tg_adjacency *a)
{
    uint32_t *up = malloc((size_t)m->nfaces * sizeof *up), n = m->nfaces;
    if (!up)
        return 0;
    tg_uf_init(up, m->nfaces);
    for (uint32_t e = 0; e < a->nedges; e++)
        for (uint32_t u = a->first[e] + 1; u < a->first[e + 1]; u++)
            n -= (uint32_t)tg_uf_join(up, a->use[a->first[e]].face, a->use[u].face);
    free(up);
    return n;
}

/* Whether m is a closed oriented 2-manifold without degenerate faces;
 * its shells and Euler characteristic go to st. */
static int check_solid(const tg_mesh *m, tg_solid_stats *st)
{
    tg_adjacency *a = tg_adjacency_build(m);
    tg_topology t;
    int ok = a && tg_topology_compute(m, a, &t) == 0 && t.closed && t.manifold_fans &&
             t.oriented && t.degenerate_faces == 0 && t.unused_vertices == 0 && t.volume > 0;
    if (ok) {
        st->euler = t.euler;
        st->shells = count_shells(m, a);
        ok = st->shells > 0;
    }
    tg_adjacency_free(a);
    return ok;
}

/* The marching result as a mesh, keeping the faces keep (3 indices each,
 * nkeep faces) and only the vertices they use. */
static tg_mesh *soup_mesh(const tg_soup *sp, const uint32_t *keep, uint32_t nkeep)
{
    uint32_t *map = malloc((size_t)sp->nverts * sizeof *map), nv = 0;
    if (!map)
        return NULL;
    for (uint32_t v = 0; v < sp->nverts; v++)
        map[v] = UINT32_MAX;
    for (size_t c = 0; c < 3 * (size_t)nkeep; c++)
        if (map[keep[c]] == UINT32_MAX)
            map[keep[c]] = nv++;
    tg_mesh *m = tg_mesh_new(nv, 0, nkeep);
    if (m) {
        for (uint32_t v = 0; v < sp->nverts; v++)
            if (map[v] != UINT32_MAX)
                memcpy(&m->pos[3 * (size_t)map[v]], &sp->pos[3 * (size_t)v], 3 * sizeof(double));
        for (size_t c = 0; c < 3 * (size_t)nkeep; c++)
            m->tri[c] = map[keep[c]];
    }
    free(map);
    return m;
}

/* The faces of sp decimated within err (scaled units), the vertices with
 * fixed[v] (NULL: none) in no collapse, as a mesh of the vertices they
 * use; *kept (free it) the faces' vertices in sp, 3 per face of the mesh.
 * NULL when memory runs out. */
static tg_mesh *decimated(const tg_soup *sp, double err, const uint8_t *fixed, uint32_t **kept)
{
    uint32_t *keep = malloc(3 * ((size_t)sp->nfaces + 1) * sizeof *keep);
    *kept = keep;
    if (!keep)
        return NULL;
    if (sp->nfaces)
        memcpy(keep, sp->tri, 3 * (size_t)sp->nfaces * sizeof *keep);
    uint32_t n = tg_decimate(sp->pos, sp->nverts, keep, sp->nfaces, err, fixed);
    return n == UINT32_MAX ? NULL : soup_mesh(sp, keep, n);
}

/* Crossing faces of m with its points as STL writes them (float32, whose
 * rounding can matter where two sheets nearly touch): with mark (nfaces
 * entries) every pair, both faces marked, else up to the first; not 0 when
 * memory runs out, so that the caller stays on the safe side. */
static uint64_t crossings_as_written(const tg_mesh *m, double cell, uint8_t *mark)
{
    double *p = malloc(3 * ((size_t)m->nverts + 1) * sizeof *p);
    if (!p)
        return UINT64_MAX;
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++)
        p[i] = (float)m->pos[i];
    uint64_t n = tg_mark_crossings(p, m->tri, m->nfaces, cell, mark ? 0 : 1, mark);
    free(p);
    return n;
}

/* The crossings of m as crossings_as_written counts them, every crossing
 * face marked in *mark (made here, nfaces entries; free it). */
static uint64_t marked_crossings(const tg_mesh *m, double cell, uint8_t **mark)
{
    *mark = calloc((size_t)m->nfaces + 1, 1);
    return *mark ? crossings_as_written(m, cell, *mark) : UINT64_MAX;
}

/* Fixes the vertices of sp within reach of the bounding box of a face of
 * out that crosses another (out's faces are kept's, in order; *fixed,
 * allocated at the first call, has nverts entries).  Returns 0, or -1
 * when memory runs out or more than MAX_FIX_FACES faces cross. */
static int fix_near_crossings(const tg_soup *sp, const tg_mesh *out, const uint32_t *kept,
                              double h, double reach, uint8_t **fixed)
{
    uint8_t *mark = calloc((size_t)out->nfaces + 1, 1);
    double (*box)[6] = malloc(MAX_FIX_FACES * sizeof *box);
    if (!*fixed)
        *fixed = calloc((size_t)sp->nverts + 1, 1);
    uint32_t nbox = 0;
    int rc = !mark || !box || !*fixed || crossings_as_written(out, h, mark) == UINT64_MAX ? -1 : 0;
    for (uint32_t f = 0; !rc && f < out->nfaces; f++) {
        if (!mark[f])
            continue;
        if (nbox == MAX_FIX_FACES) {
            rc = -1;
            break;
        }
        double *b = box[nbox++];
        for (int i = 0; i < 3; i++)
            b[i] = HUGE_VAL, b[3 + i] = -HUGE_VAL;
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++) {
                double x = sp->pos[3 * (size_t)kept[3 * (size_t)f + k] + i];
                b[i] = fmin(b[i], x - reach);
                b[3 + i] = fmax(b[3 + i], x + reach);
            }
    }
    for (uint32_t v = 0; !rc && v < sp->nverts; v++)
        for (uint32_t j = 0; j < nbox && !(*fixed)[v]; j++) {
            const double *x = &sp->pos[3 * (size_t)v], *b = box[j];
            (*fixed)[v] = x[0] >= b[0] && x[1] >= b[1] && x[2] >= b[2] && x[0] <= b[3] &&
                          x[1] <= b[4] && x[2] <= b[5];
        }
    free(mark);
    free(box);
    return rc;
}

/* Drops the shells of sp that enclose less than min_vol (either sign):
 * specks of a sampled boundary where the level set has a feature smaller
 * than the grid (the tip of a cavity that narrows to a cusp can come out
 * as a separate bubble), which a finer grid would not show.  Returns the
 * number dropped, or -1 when memory runs out. */
static int drop_specks(tg_soup *sp, double min_vol)
{
    uint32_t *up = malloc(((size_t)sp->nverts + 1) * sizeof *up);
    double *vol = calloc((size_t)sp->nverts + 1, sizeof *vol);
    int dropped = 0;
    if (!up || !vol) {
        free(up);
        free(vol);
        return -1;
    }
    tg_uf_init(up, sp->nverts);
    for (uint32_t f = 0; f < sp->nfaces; f++) {
        const uint32_t *t = &sp->tri[3 * (size_t)f];
        tg_uf_join(up, t[0], t[1]);
        tg_uf_join(up, t[0], t[2]);
    }
    for (uint32_t f = 0; f < sp->nfaces; f++) {
        const uint32_t *t = &sp->tri[3 * (size_t)f];
        vol[tg_uf_root(up, t[0])] += tri_volume(&sp->pos[3 * (size_t)t[0]], &sp->pos[3 * (size_t)t[1]],
                                          &sp->pos[3 * (size_t)t[2]]);
    }
    uint32_t n = 0;
    for (uint32_t f = 0; f < sp->nfaces; f++) {
        const uint32_t *t = &sp->tri[3 * (size_t)f];
        uint32_t r = tg_uf_root(up, t[0]);
        if (fabs(vol[r]) < min_vol) {
            dropped += vol[r] != 0;
            vol[r] = 0;     /* counted once */
            continue;
        }
        memmove(&sp->tri[3 * (size_t)n++], t, 3 * sizeof *t);
    }
    sp->nfaces = n;
    free(up);
    free(vol);
    return dropped;
}

/* The centroids of the faces of m marked, appended to *at (*n of them,
 * room for MAX_AVOID): 0, or -1 when there are more or memory runs out. */
static int crossing_places(const tg_mesh *m, const uint8_t *mark, double **at, uint32_t *n)
{
    if (!*at && !(*at = malloc(3 * MAX_AVOID * sizeof **at)))
        return -1;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        if (!mark[f])
            continue;
        if (*n == MAX_AVOID)
            return -1;
        const uint32_t *t = &m->tri[3 * (size_t)f];
        for (int k = 0; k < 3; k++)
            (*at)[3 * (size_t)*n + k] = (m->pos[3 * (size_t)t[0] + k] +
                                         m->pos[3 * (size_t)t[1] + k] +
                                         m->pos[3 * (size_t)t[2] + k]) / 3;
        (*n)++;
    }
    return 0;
}

/* The boundary that soup (the level set at h/2) gives: decimated within
 * err when that keeps its shells and Euler characteristic and makes no
 * faces cross (a collapse can bring a face through a nearby sheet, a thin
 * wall where a cavity nearly closes), else undecimated when no faces of
 * it cross (or trusted: marching makes none).  NULL when neither, with
 * the places where faces cross added to *avoid (-1 in *crossed when they
 * are too many), or (d set, *crossed 0) when memory runs out. */
static tg_mesh *finished(tg_soup *soup, double h, double err, int trusted, tg_solid_stats *st,
                         double **avoid, uint32_t *navoid, int *crossed, tg_diag *d)
{
    double g = h / CELLS_PER_THICKNESS;
    tg_solid_stats raw = {0};
    tg_mesh *whole = drop_specks(soup, g * g * g) < 0 ? NULL
                     : soup_mesh(soup, soup->tri, soup->nfaces);
    *crossed = 0;
    if (!whole) {
        tg_diag_plain(d, "out of memory");
        return NULL;
    }
    if (!check_solid(whole, &raw)) {
        /* marching tetrahedra make a closed manifold by construction */
        *crossed = trusted ? 0 : -1;
        if (trusted)
            tg_diag_plain(d, "internal error: the sampled boundary is not a closed oriented "
                             "manifold");
        tg_mesh_free(whole);
        return NULL;
    }
    raw.triangles_sampled = soup->nfaces;
    *st = raw;
    /* a collapse that brings a face through a nearby sheet is avoided by
     * decimating again with the vertices around such faces fixed; that
     * cannot help where the undecimated boundary crosses already (its
     * edge splits made the faces cross), so that is counted first, once:
     * each decimation is a pass over the whole boundary */
    uint8_t *fixed = NULL, *mark = NULL;
    uint32_t *kept = NULL;
    uint64_t n = 0;
    int counted = trusted;
    tg_mesh *out = decimated(soup, err, NULL, &kept);
    for (int round = 0; out; round++) {
        int same = check_solid(out, st) && st->shells == raw.shells && st->euler == raw.euler;
        if (same && crossings_as_written(out, h, NULL) == 0) {
            free(kept);
            free(fixed);
            free(mark);
            tg_mesh_free(whole);
            return out;
        }
        if (same && !counted) {
            counted = 1;
            n = marked_crossings(whole, h, &mark);
        }
        if (!same || n != 0 || round == FIX_ROUNDS ||
            fix_near_crossings(soup, out, kept, h, (2 << round) * g, &fixed))
            break;
        tg_mesh_free(out);
        free(kept);
        out = decimated(soup, err, fixed, &kept);
    }
    tg_mesh_free(out);
    free(kept);
    free(fixed);
    *st = raw;
    if (trusted)
        return whole;
    if (!counted)
        n = marked_crossings(whole, h, &mark);
    if (n == 0) {
        free(mark);
        return whole;
    }
    *crossed = n == UINT64_MAX || crossing_places(whole, mark, avoid, navoid) ? -1 : 1;
    free(mark);
    tg_mesh_free(whole);
    return NULL;
}

/* The boundary at distance h/2 of the field: marched, vertices put at
 * its cone points and its edges split onto the level (levelsplit.h), and
 * finished.  Where the splits made
 * faces cross, they are made again without the ones near those places,
 * up to SPLIT_TRIES times; then none are. */
static tg_mesh *boundary(const tg_field *f, double h, double acc, tg_solid_stats *st,
                         tg_diag *d)
{
    tg_soup soup;
    if (tg_march(f, h / 2, &soup, d))
        return NULL;
    size_t bytes = 3 * (size_t)soup.nfaces * sizeof *soup.tri;
    uint32_t *plain = malloc(bytes + 1), nf = soup.nfaces, nv = soup.nverts, navoid = 0;
    double *avoid = NULL, g = h / CELLS_PER_THICKNESS;
    tg_mesh *out = NULL;
    if (plain)
        memcpy(plain, soup.tri, bytes);
    for (int attempt = 0, crossed = 1; plain && crossed && attempt <= SPLIT_TRIES; attempt++) {
        if (attempt) {
            memcpy(soup.tri, plain, bytes);     /* the split faces outnumber these */
            soup.nfaces = nf;
            soup.nverts = nv;
        }
        tg_level_avoid av = {avoid, navoid, AVOID_CELLS * g};
        long split = attempt == SPLIT_TRIES || crossed < 0 ? 0
                     : tg_level_split(&soup, f, h / 2, &av);
        if (split < 0)
            break;
        out = finished(&soup, h, SIMPLIFY_SHARE * acc * h, split == 0, st, &avoid, &navoid,
                       &crossed, d);
        if (crossed < 0)
            attempt = SPLIT_TRIES - 1;  /* the last attempt: no splits */
    }
    if (!plain || (!out && !d->set))
        tg_diag_plain(d, "out of memory");
    free(plain);
    free(avoid);
    tg_soup_free(&soup);
    return out;
}

static int check_options(const tg_solid_options *o, tg_diag *d)
{
    if (!(o->thickness > 0 && isfinite(o->thickness))) {
        tg_diag_plain(d, "an offset solid needs a thickness > 0, not %g", o->thickness);
        return -1;
    }
    if (!(o->scale > 0 && isfinite(o->scale))) {
        tg_diag_plain(d, "the scale must be > 0, not %g", o->scale);
        return -1;
    }
    if (!(o->accuracy >= 0 && o->accuracy < 1)) {
        tg_diag_plain(d, "the offset solid's accuracy must be in (0, 1), not %g", o->accuracy);
        return -1;
    }
    return 0;
}

tg_mesh *tg_solid_build(const tg_surface *s, const tg_solid_options *opt,
                        tg_solid_stats *stats, tg_diag *d)
{
    if (check_options(opt, d) || check_size(s, opt, d))
        return NULL;
    tg_stage_ran(TG_STAGE_SOLID);
    double h = opt->thickness, acc = opt->accuracy > 0 ? opt->accuracy : TG_SOLID_ACCURACY;
    tg_solid_stats st = {0};
    tg_mesh *src = source_mesh(s, opt->scale, SOURCE_SHARE * acc * h / opt->scale, d);
    tg_adjacency *a = src ? tg_adjacency_build(src) : NULL;
    tg_field field = {0};
    tg_mesh *out = NULL;
    if (!src)
        return NULL;
    double g = h / CELLS_PER_THICKNESS;
    if (!a)
        tg_diag_plain(d, "out of memory");
    else if (tg_field_build(&field, src->pos, src->tri, src->nfaces, a, g, h / 2 + 2 * g, d) == 0)
        out = boundary(&field, h, acc, &st, d);
    tg_field_free(&field);
    tg_adjacency_free(a);
    tg_mesh_free(src);
    if (out && stats)
        *stats = st;
    return out;
}
