/* toricgen.h - toric surfaces as a C library.
 *
 * Toric surfaces (R. Krasauskas, "Shape of toric surfaces", SCCG 2001) are
 * rational surfaces with Bezier-like control points over a lattice polygon;
 * with a non-standard real structure they get mixed trigonometric-polynomial
 * parametrizations (spheres, tori, Dupin cyclides, Moebius strips, ...).
 * This library turns a spec (README.md, "Spec files") into
 *
 *     spec text -> surface -> mesh -> adjacency -> topology -> shell, limits
 *                                                              -> writers
 *
 * and writes OpenSCAD libraries, POV-Ray mesh2 includes and scenes, OBJ,
 * binary STL and the `info` report.  Each stage is one function on plain
 * data; a tg_job runs them for you, each at most once, and hands writers
 * exactly the parts they read.
 *
 *     tg_diag d = {0};
 *     tg_job *job = tg_job_from_file("scenes/torus.toric", NULL, 0, &d);
 *     tg_mesh_options mo = {.res = {0, 0}};            // the spec's defaults
 *     if (!job || tg_job_mesh(job, &mo, &d) != 0) { puts(d.msg); ... }
 *     const tg_topology *t = tg_job_topology(job);  // euler, area, volume
 *     tg_file f;  tg_out o;
 *     tg_write_options wo = tg_write_defaults();
 *     if (tg_file_begin(&f, "torus.scad", &o, &d) == 0)
 *         tg_file_end(&f, &o, tg_job_write(job, TG_FORMAT_SCAD, &wo, &o, &d), &d);
 *     tg_job_free(job);
 *
 * Conventions, for every function below:
 *   - Errors: a function that can fail takes a tg_diag, records the first
 *     error in it ("file:line:col: message", ready to print) and returns -1
 *     or NULL, leaving its outputs empty.  Start with a zeroed tg_diag.
 *   - Ownership: what *_build, *_new and tg_job_from_* return belongs to the
 *     caller and is released by the matching *_free, which accepts NULL.
 *     What a tg_job accessor returns belongs to the job and lives until
 *     tg_job_free.
 *   - Nothing prints, exits, reads the locale or keeps global state (the
 *     stage counters of tg_stage_counts are the one exception: diagnostic
 *     counts, atomic).  The same input gives byte-identical output.
 *   - Writers write bytes only to a tg_out sink, so a file, a pipe or a
 *     memory buffer are the same to them (stb_image_write style).
 */
#ifndef TORICGEN_H
#define TORICGEN_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- errors ------------------------------------------------------------- */

typedef struct {
    int line, col;          /* 1-based; 0 when there is no position */
} tg_loc;

typedef struct {
    char file[256];         /* spec path, or "-D NAME=..." for command-line values */
    char msg[1024];         /* "file:line:col: message", ready to print */
    int set;                /* nonzero once an error was recorded */
} tg_diag;

/* ---- output sinks ------------------------------------------------------- */

/* Receives len bytes; returns 0 on success.  A failure is sticky: the sink
 * ignores further bytes and the writer reports it. */
typedef int (*tg_write_fn)(void *ctx, const void *data, size_t len);

typedef struct {
    tg_write_fn write;
    void *ctx;
    int failed;             /* set by the first failed write */
} tg_out;

/* A growable memory buffer: tg_out o = {tg_membuf_write, &buf, 0}.  data is
 * NUL-terminated after every write. */
typedef struct {
    char *data;
    size_t len, cap;
} tg_membuf;
int tg_membuf_write(void *ctx, const void *data, size_t len);
void tg_membuf_free(tg_membuf *b);

/* Safe file output.  tg_file_begin(f, PATH, o, d) points o at PATH;
 * tg_file_end(f, o, rc, d) finishes it: success only when rc is 0 and every
 * write and the close succeeded.  Both return 0, or -1 with d set; a write
 * error is reported as "cannot write PATH: reason" (e.g. "No space left on
 * device").  d must live from tg_file_begin to tg_file_end.  What PATH is
 * decides how it is written:
 *   - a regular file, or nothing yet: the bytes go to a temporary
 *     ".NAME.XXXXXX" made by mkstemp in the same directory (same file
 *     system, so the rename is atomic; O_EXCL, so a symbolic link planted
 *     at that name is never followed), renamed over PATH on success and
 *     removed otherwise: PATH is either the old file or the complete new
 *     one, never half-written.  A replaced file keeps its permission bits
 *     (not setuid/setgid/sticky, owner or group: the new file is the
 *     writer's); a new file gets 0666 & ~umask, like any other program's;
 *   - a symbolic link (or a chain of them): written through, as above, to
 *     its final target, with the temporary next to the target; the link
 *     stays a link.  A dangling link is written through too: its target is
 *     created, as OpenSCAD's and POV-Ray's own exports and a shell's '>'
 *     do (its directory must exist);
 *   - a character or block device or a FIFO, or a link to one (such as
 *     /dev/stdout on a pipe): opened as it is (no O_CREAT, no O_TRUNC) and
 *     written directly, never replaced; a FIFO waits for its reader, a
 *     socket fails.  There is no temporary, so a failure midway leaves
 *     what was written;
 *   - a directory: the error "PATH is a directory".
 * tg_file_temp_path(f) is the temporary's path while one exists (from
 * tg_file_begin to tg_file_end), else NULL.  It only reads f, so a signal
 * handler may call it and unlink() the result before _exit(): zero f
 * before tg_file_begin if the handler can run earlier.  tg_file_begin
 * blocks SIGINT, SIGTERM and SIGHUP (in the calling thread) while it
 * creates the temporary and records its name, so such a handler sees
 * either no temporary or the whole name of one this process made. */
typedef struct {
    FILE *f;                /* the temporary, or the device or FIFO */
    tg_diag *d;             /* where write errors are reported */
    int err;                /* errno of the first failed write or close, or 0 */
    char path[4096];        /* PATH as given, for messages */
    char target[4096];      /* the file written: PATH or its links' final target */
    char tmp[4096];         /* the temporary; "" when there is none */
} tg_file;
int tg_file_begin(tg_file *f, const char *path, tg_out *o, tg_diag *d);
int tg_file_end(tg_file *f, tg_out *o, int rc, tg_diag *d);
const char *tg_file_temp_path(const tg_file *f);

/* ---- specs and surfaces ------------------------------------------------- */

/* A -D override: "NAME=EXPR" replaces the spec's 'param NAME'. */
typedef struct {
    const char *text;
} tg_define;

/* The toric surface of a spec: polygon, real structure, terms.  Opaque;
 * read it through the functions below or a job. */
typedef struct tg_surface tg_surface;

const char *tg_surface_name(const tg_surface *s);
const char *tg_surface_title(const tg_surface *s);
int tg_surface_vol2(const tg_surface *s);

/* Parameter k (0 or 1) of the domain: its name ("t", "phi", "x", ...), its
 * range and whether hi is glued to lo.  Returns 0, or -1 for a bad k. */
int tg_surface_domain(const tg_surface *s, int k, const char **name,
                      double *lo, double *hi, int *periodic);

/* The affine point at domain point q and its partial derivatives (pu, pv
 * may be NULL).  Returns 0 when the point is at infinity, 1 otherwise. */
int tg_surface_point(const tg_surface *s, const double q[2], double p[3],
                     double pu[3], double pv[3]);

/* Unit normal from exact derivatives; returns 0 (n zeroed) where it does
 * not exist (pole, apex, pinch point). */
int tg_surface_normal(const tg_surface *s, const double q[2], double n[3]);

/* The parametrization in the paper's notation, NUL-terminated, truncated
 * to size. */
void tg_surface_describe(const tg_surface *s, char *buf, size_t size);

/* ---- meshes ------------------------------------------------------------- */

enum {
    TG_VERT_SINGULAR = 1,   /* no tangent plane: corners carry own normals */
    TG_VERT_COLLAPSED = 2,  /* image of a whole domain edge (pole, apex) */
};

/* A triangle mesh whose topology is known by construction: every surface
 * point is one vertex (seams, poles, the Moebius core are glued by the
 * builder, never by welding close points; crossing sheets stay apart).
 * Shading data are per-corner "attributes" (uv + unit normal), like OBJ's
 * v/vt/vn.  Triangles run counter-clockwise around their corner normals;
 * closed orientable surfaces face outward.  All arrays are owned by the
 * mesh. */
typedef struct {
    uint32_t nverts;
    double *pos;            /* 3 per vertex, the paper's coordinates */
    double *vnormal;        /* 3 per vertex: unit normal, zero where singular;
                               its sign is arbitrary on one-sided surfaces */
    double *vparam;         /* 2 per vertex: one domain point (q0, q1) of it */
    uint8_t *vflags;        /* TG_VERT_* */
    uint8_t *vchart;        /* sign copy of vparam on a whole real toric
                               surface (docs/math.md), 0 otherwise */

    uint32_t nattrs;
    double *uv;             /* 2 per attribute, in [0,1]^2 over the domain */
    double *normal;         /* 3 per attribute, unit */

    uint32_t nfaces;
    uint32_t *tri;          /* 3 vertex indices per face */
    uint32_t *tri_attr;     /* 3 attribute indices per face */
    uint8_t *fchart;        /* sign copy each face lies in (its corners'
                               vparam are that copy's), 0 otherwise */
    /* (all arrays are the library's: made by tg_mesh_build or tg_mesh_new,
     * released by tg_mesh_free, not by free) */

    int res[2];             /* uniform grid: segments per parameter; 0 0 adaptive */
    int projective;         /* the surface meets infinity: pos holds stand-ins
                               (the unit homogeneous point's x1 x2 x3), the
                               mesh is for its topology only */
    double tolerance;       /* adaptive: the chord-error tolerance it was refined
                               to, relative to the bounding-box diagonal */
} tg_mesh;

enum { TG_MAX_RES = 2048 };   /* grid segments per parameter */

/* How to mesh.
 *   res[0] = N > 0: a uniform grid (rows placed by arc length, or evenly in
 *     the parameters with spacing TG_SPACING_PARAM), N segments for the
 *     first parameter and the spec's ratio for the second, or exactly
 *     res[0] x res[1] when both are set;
 *   otherwise adaptive: refined until the chord error (the distance between
 *     triangles and the surface) is at most `tolerance` times the diagonal
 *     of the bounding box, or at most `tolerance_abs` in the paper's units
 *     when that is set; all zero: the spec's tolerance (default 1e-4).
 *   uv_exact: the adaptive mesh's error is the whole distance between a
 *     point of a triangle and the surface point of its interpolated
 *     parameters, not only the part along the normal, so that a texture
 *     mapped by uv (iso-parameter lines) lands where it belongs: 1.2 to 2
 *     times the triangles, 15 times on a flat plane.  `toricgen scene`
 *     sets it.
 *   isotropic: the adaptive mesh splits its faces on their longest edges
 *     only, so they stay about as wide as long.  By default a face is split
 *     on the edge that is largest in the metric of the chord error, which
 *     makes faces long where the surface is straight and short across its
 *     bends (0.4 to 0.9 times the triangles); offsets and distance fields,
 *     which look at the mesh from off the surface, set it.  An isotropic
 *     mesh also measures its error next to singular points by the normal
 *     part alone, as everywhere else. */
typedef struct {
    int res[2];
    double tolerance;
    double tolerance_abs;
    int uv_exact;
    int isotropic;
    int spacing;            /* uniform grids: TG_SPACING_ARC (0) or TG_SPACING_PARAM;
                               PARAM is refused for adaptive meshes and for the
                               standard structure's polygon domain, whose rings
                               are even in the polygon's coordinates anyway */
    uint32_t max_faces;     /* adaptive: refused beyond this many triangles
                               (0: TG_MAX_FACES) */
} tg_mesh_options;

enum { TG_SPACING_ARC = 0, TG_SPACING_PARAM = 1 };

enum { TG_MAX_FACES = 1 << 24 };    /* triangles an adaptive mesh may have */

/* Meshes the surface.  Returns NULL with d set on bad options, when the
 * domain reaches infinity (x0 = 0) or a curve of it is degenerate, when a
 * tolerance needs more than TG_MAX_FACES triangles, or when memory runs
 * out.  Free with tg_mesh_free. */
tg_mesh *tg_mesh_build(const tg_surface *s, const tg_mesh_options *opt,
                       tg_diag *d);
void tg_mesh_free(tg_mesh *m);

/* An empty mesh with room for the given counts (all arrays zeroed), for
 * meshes made by hand; its arrays come from the library's allocator, so
 * release it with tg_mesh_free only. */
tg_mesh *tg_mesh_new(uint32_t nverts, uint32_t nattrs, uint32_t nfaces);



/* ---- edge adjacency, computed once and queried by every consumer -------- */

/* One use of an edge by a face: corner k of face f is the edge from
 * tri[3f+k] to tri[3f+(k+1)%3]; lo < hi are its vertices. */
typedef struct {
    uint32_t lo, hi, face, corner;
} tg_edge_use;

typedef struct {
    uint32_t nuses;         /* 3 * nfaces */
    tg_edge_use *use;       /* sorted by (lo, hi, face, corner) */
    uint32_t nedges;        /* distinct (lo, hi) pairs */
    uint32_t *first;        /* nedges + 1: the uses of edge e are
                               use[first[e]] .. use[first[e+1] - 1] */
} tg_adjacency;

/* Built in time linear in the mesh size.  NULL when memory runs out.
 * Precondition: every tri index < m->nverts. */
tg_adjacency *tg_adjacency_build(const tg_mesh *m);
void tg_adjacency_free(tg_adjacency *a);

/* Number of faces using edge e. */
static inline uint32_t tg_edge_faces(const tg_adjacency *a, uint32_t e)
{
    return a->first[e + 1] - a->first[e];
}

/* Whether edge use u runs from lo to hi in its face. */
static inline int tg_edge_forward(const tg_mesh *m, const tg_edge_use *u)
{
    return m->tri[3 * u->face + u->corner] == u->lo;
}

/* ---- topology and measures ---------------------------------------------- */

typedef struct {
    uint32_t vertices, edges, faces;
    long euler;
    int boundary_components;    /* -1: the boundary is not simple loops */
    int orientable;             /* faces can be oriented consistently */
    int oriented;               /* ... and already are */
    int closed;                 /* no boundary edge */
    int manifold_edges;         /* every edge in one or two faces */
    int manifold_fans;          /* ... and the faces at each vertex form one fan */
    uint32_t degenerate_faces;  /* repeated index or zero area */
    uint32_t unused_vertices;
    uint32_t singular_vertices; /* vertices flagged TG_VERT_SINGULAR */
    double area;
    double volume;              /* signed; meaningful when closed & oriented */
    double bbox[6];             /* min x y z, max x y z */
} tg_topology;

/* Computed from the face list and a, not from the builder's claims: reads
 * m->pos, m->tri and (when not NULL) m->vflags only, so a hand-made mesh
 * needs no more.  Returns 0, or -1 when memory runs out. */
int tg_topology_compute(const tg_mesh *m, const tg_adjacency *a,
                        tg_topology *t);

/* Boundary curves as closed vertex loops, each following its edges in the
 * direction their faces give them: loop k is (*loops)[(*starts)[k]] ..
 * (*loops)[(*starts)[k+1] - 1].  Returns the number of loops, or -1 when
 * the boundary is not a union of simple loops or memory runs out.  Free
 * both arrays with free(). */
int tg_boundary_loops(const tg_mesh *m, const tg_adjacency *a,
                      uint32_t **loops, uint32_t **starts);

/* The measured chord error: the largest distance between a triangle of m
 * and the surface s, divided by the diagonal of m's bounding box, sampled
 * where the refinement samples it: at the 18 points of each triangle's
 * barycentric lattice of step 1/5 that are not corners and its centroid,
 * and on the triangles that come within 5 % of m's tolerance (on a grid,
 * of the largest so far) at the 45 more of step 1/10.  Each sample is the
 * surface point at the same domain point, measured along its normal, and
 * where that point lies far to the side also at steps towards the foot
 * point (tg_point_deviation); on a boundary edge, by the adjacency a, also
 * its distance to the edge's line.  A point on an edge is measured from
 * each of its faces.  m must be a mesh of s made by tg_mesh_build; a may be
 * NULL (no boundary).  -1 when memory runs out. */
double tg_mesh_chord_error(const tg_surface *s, const tg_mesh *m, const tg_adjacency *a);

/* ---- printable shells --------------------------------------------------- */

typedef enum {
    TG_SHELL_SLAB,          /* open, two-sided: two sheets and walls */
    TG_SHELL_ONESIDED,      /* open, one-sided (Moebius): one glued sheet, walls */
    TG_SHELL_HOLLOW,        /* closed orientable: solid, or outer + inner wall */
    TG_SHELL_DISPLAY,       /* crosses or touches itself: not a printable solid */
} tg_shell_kind;

/* Two points per mesh vertex v, (v,+) = v and (v,-) = nverts + v, at
 * scale * pos[v] + thickness * dir[point]; faces counter-clockwise seen
 * from outside.  Which point a face corner uses is the sign of its normal
 * against the vertex's, so the Moebius strip's two offset sheets are one
 * surface by construction.  tri[0 .. 3*nsurf) is the sheet of the (v,+)
 * points (for HOLLOW: the solid at thickness 0), tri[.. 3*nsheet) both
 * sheets, the rest the walls. */
typedef struct {
    tg_shell_kind kind;
    uint32_t nverts;
    double *dir;            /* 3 per point: offset per unit of thickness */
    uint32_t nfaces, nsurf, nsheet;
    uint32_t *tri;          /* 3 point indices per face */
    const char *why;        /* DISPLAY: why it is no solid; NULL otherwise */
} tg_shell;

/* Builds the shell.  Needs non-degenerate faces and t, a computed from m.
 * Returns 0, or -1 with d set.  Free with tg_shell_free. */
int tg_shell_build(const tg_mesh *m, const tg_adjacency *a,
                   const tg_topology *t, tg_shell *sh, tg_diag *d);
void tg_shell_free(tg_shell *sh);

/* Position of shell point i. */
void tg_shell_point(const tg_shell *sh, const tg_mesh *m, uint32_t i,
                    double scale, double thickness, double p[3]);

/* "slab", "one-sided", "hollow" or "display". */
const char *tg_shell_kind_name(tg_shell_kind k);

/* How thick a shell may be, at scale 1, exclusive: valid for
 * 0 < thickness < limit (0 <= thickness for HOLLOW). */
typedef struct {
    tg_shell_kind kind;
    double curvature;       /* offsets may not reach the smallest principal
                               radius on their side (exact surface) */
    double flip;            /* first thickness at which a sheet face of this
                               mesh turns over */
    double limit;           /* the smaller: what is safe */
    const char *why;        /* DISPLAY: tg_shell.why */
    int mesh_dependent;     /* singular vertices: curvature sampled on the mesh */
} tg_thickness;

/* Fills *th from the exact surface and the mesh.  Returns 0. */
int tg_thickness_limits(const tg_surface *s, const tg_mesh *m,
                        const tg_topology *t, const tg_shell *sh,
                        tg_thickness *th);

/* ---- offset solids: every surface, thickened ----------------------------- */

/* The points within thickness/2 of the scaled surface: its "thickened
 * surface", with round rims on open edges, filled corners at singular
 * points and one body where sheets cross. */
typedef struct {
    double thickness;       /* h > 0, in scaled units */
    double scale;           /* > 0 */
    double accuracy;        /* how far the boundary may be from the exact
                               offset (the points at h/2), relative to h;
                               0: TG_SOLID_ACCURACY */
} tg_solid_options;
#define TG_SOLID_ACCURACY 0.02

/* Shell counts of a solid's boundary (every shell is a closed surface). */
typedef struct {
    uint32_t shells;        /* connected components of the boundary */
    long euler;             /* of the whole boundary */
    uint32_t triangles_sampled; /* before simplification */
} tg_solid_stats;

/* Builds the boundary of that solid as one closed, oriented 2-manifold
 * mesh, faces counter-clockwise from outside, pos in scaled units (the
 * writers' scale is then 1); only pos and tri are filled.  How: a mesh of
 * the surface at chord error accuracy/10 of h, its distance on a narrow
 * band of a grid of spacing h/5, marching tetrahedra at h/2 with
 * crossings placed by exact distances, then decimated (half-edge
 * collapses by quadric error, docs in gen/decimate.h) within accuracy/4 of
 * h, keeping it closed and manifold; its vertices all lie on the offset.  Shells beyond the outer one
 * bound cavities (a closed surface's inside).  stats may be NULL.  NULL
 * with d set on bad options, when the surface meets infinity, when the
 * grid or mesh would be too large for the thickness, or when memory runs
 * out.  Free with tg_mesh_free. */
tg_mesh *tg_solid_build(const tg_surface *s, const tg_solid_options *opt,
                        tg_solid_stats *stats, tg_diag *d);

/* The thickened surface - the points within h/2 of the surface at scale
 * 1 - as h grows: its topology while h is small, and the first h at which
 * that changes (a cavity fills, a hole closes, sheets far apart on the
 * surface merge).  Below the limit the offset solid is a faithful
 * thickened copy of the surface; above it, it is not.  Measured on a grid
 * of about 2 M points over the bounding box (cell: `cell`), so the limit
 * is known to about two cells, and changes closer to the surface than
 * about 3 cells (sheets that nearly touch) are not told from sampling
 * noise: then `resolved` is 0.  Docs: gen/thickening.c. */
typedef struct {
    uint32_t parts, holes, cavities;    /* the solid's Betti numbers b0, b1, b2 */
    uint32_t shells;        /* of its boundary: parts + cavities */
    long euler;             /* of its boundary: 2 (b0 - b1 + b2) */
    double limit;           /* the first thickness at which they change;
                               HUGE_VAL when they never do */
    uint32_t after[3];      /* b0, b1, b2 just past the limit */
    const char *change;     /* what happens there, in words */
    int resolved;           /* limit at least 3 cells of thickness/2 */
    double cell;            /* the grid's spacing */
} tg_thickening;

/* Balls at singular points, as the printable unions add them (README,
 * "Printable unions"): level l (of nlevels) is used for thicknesses h in
 * [lo[l], hi[l]), with balls of radius reach[l] + h/2 at the nballs
 * centres (3 each, scale 1).  first[l] gets the smallest such h below the
 * surface's own limit at which the union of the thickened surface and the
 * balls has other Betti numbers than the thickened surface (a ball fills
 * a cavity or closes a hole), hi[l] when there is none.  ball_max (may be
 * NULL) gets, per level, the ball radius from which balls change them,
 * swept once at the thickest h any level is used at (the smaller of hi[l]
 * and first[l]), where the thickened surface leaves the balls the least
 * room; HUGE_VAL when no ball does.  Below a level's smallest ball
 * (reach[l] + h/2), only that one is safe. */
typedef struct {
    const double *centre;
    uint32_t nballs;
    int nlevels;
    const double *reach, *lo, *hi;
    double *first;
    double *ball_max;
} tg_thickening_balls;

/* Fills *t for s, and balls->first when balls is not NULL (one more sweep
 * per level; balls->ball_max, when not NULL, one more in all), on a grid
 * of about `points` points (0: TG_THICKENING_POINTS; at least 1000; the
 * cell grows as the cube root of fewer).  Returns 0, or -1 with d set when
 * the surface meets infinity or memory runs out.  About a second per sweep
 * of 2 M points. */
#define TG_THICKENING_POINTS 2000000
int tg_thickening_compute(const tg_surface *s, const tg_thickening_balls *balls,
                          uint32_t points, tg_thickening *t, tg_diag *d);

/* ---- writers ------------------------------------------------------------ */

/* Options of the writers; tg_write_defaults() gives scale 1, no thickness,
 * the "studio" template in "templates". */
typedef struct {
    double scale;           /* multiplies the paper's coordinates */
    int has_scale;          /* scale was chosen (scad picks one otherwise) */
    double thickness;       /* shell thickness in scaled units (scad, stl, pov) */
    int has_thickness;
    const char *template_name;  /* scene: TEMPLATE_DIR/NAME.pov */
    const char *template_dir;
    const char *spec_path;  /* named in generated headers (file name only);
                               tg_job_write: NULL means the job's spec */
    int solid;              /* TG_SOLID_*: which solid stl and pov --thickness make */
    double print_tolerance; /* scad: the printable union's chord error, relative
                               to the size (0: TG_SCAD_PRINT_TOLERANCE) */
    int thickening;         /* info: also the thickened surface's topology and
                               limit (tg_thickening_compute, about a second) */
    int merge;              /* offset solids: built above the thickening limit
                               too (then cavities fill or sheets merge);
                               0: refused there */
    uint32_t thickening_points; /* the thickening's grid (0: TG_THICKENING_POINTS) */
} tg_write_options;

/* The printable solid at a thickness h:
 *   TG_SOLID_SHELL   the surface offset by normals (0 and -h inward on a
 *                    closed surface, +-h/2 on an open one, flat walls on
 *                    its rims): valid below the thickness limit only;
 *   TG_SOLID_OFFSET  the points within h/2 of the surface (tg_solid_build):
 *                    any surface, any h, round rims;
 *   TG_SOLID_AUTO    the shell where it is valid, else the offset solid
 *                    when the surface crosses or touches itself or has a
 *                    singular point whose shell limit depends on the mesh;
 *                    a smooth surface beyond its limit is refused. */
enum { TG_SOLID_AUTO = 0, TG_SOLID_SHELL = 1, TG_SOLID_OFFSET = 2 };
tg_write_options tg_write_defaults(void);

/* Wavefront OBJ: v (times scale), vt, vn, f v/vt/vn. */
int tg_write_obj(tg_out *o, const tg_surface *s, const tg_mesh *m, double scale, tg_diag *d);

/* Binary STL of the mesh triangles as they are. */
int tg_write_stl_surface(tg_out *o, const tg_surface *s, const tg_mesh *m,
                         const tg_topology *t, double scale, tg_diag *d);

/* Binary STL of the printable solid of sh at opt->scale and
 * opt->thickness; refuses display-only shells and thicknesses outside
 * [0 or >0, th->limit * scale). */
int tg_write_stl_solid(tg_out *o, const tg_surface *s, const tg_mesh *m,
                       const tg_shell *sh, const tg_thickness *th,
                       const tg_write_options *opt, tg_diag *d);

/* Binary STL of an offset solid (tg_solid_build: pos already scaled). */
int tg_write_stl_offset(tg_out *o, const tg_surface *s, const tg_mesh *solid,
                        double thickness, tg_diag *d);

/* What `info` reports besides the surface, mesh, topology and limits. */
typedef struct {
    double max_chord_error;     /* tg_mesh_chord_error; < 0: not measured */
    int implicit_degree;        /* 0: not a surface; < 0: not computed */
    double scale;               /* lengths, areas, volumes reported at this scale */
    const tg_thickening *thickening;    /* NULL: not reported */
    int thickening_asked;       /* a projective mesh says it has none */
} tg_info_extra;

/* The `info` report: one "key: value" line per fact.  A projective mesh
 * (the surface meets infinity) gets its topology only, and th may be NULL. */
int tg_write_info(tg_out *o, const tg_surface *s, const tg_mesh *m,
                  const tg_topology *t, const tg_thickness *th,
                  const tg_info_extra *x, tg_diag *d);

/* A coarse mesh of the same surface, its shell and limits: the coarse
 * level of detail of an OpenSCAD library (tg_job_write builds it at chord
 * error TG_SCAD_COARSE_TOLERANCE of the size, at most TG_SCAD_COARSE_FACES
 * shell faces). */
typedef struct {
    const tg_mesh *mesh;
    const tg_shell *shell;
    const tg_thickness *th;
} tg_scad_coarse;
#define TG_SCAD_COARSE_TOLERANCE 1e-2
/* ... or, when its shell has more faces than this, the finest uniform grid
 * whose shell has no more (BOSL2's vnf_validate: about 17 s at 400). */
#define TG_SCAD_COARSE_FACES 400

/* The printable union of a surface without a single offset solid (one
 * that crosses or touches itself, or has singular points): a mesh of it at
 * chord error TG_SCAD_PRINT_TOLERANCE of the size cut into pieces whose
 * slabs are each a valid solid, and balls at the singular points
 * (gen/pieces.h, README.md "Printable unions in OpenSCAD"). */
typedef struct tg_pieces tg_pieces;
typedef struct {
    const tg_mesh *mesh;
    const tg_pieces *pieces;    /* NULL: none could be made, for the reason why */
    const char *why;
    const tg_thickening *thickening;    /* its limit caps the module's
                                           thickness; NULL: not computed */
    const double *ball_limit;   /* per level: where its balls change the
                                   topology (tg_thickening_balls.first);
                                   NULL: not computed */
    const double *ball_max;     /* per level: the ball radius from which larger
                                   balls change the topology
                                   (tg_thickening_balls.ball_max); NULL: not
                                   computed */
} tg_scad_print;
#define TG_SCAD_PRINT_TOLERANCE 3e-4
/* ... refused beyond this many triangles (the union would be slow in
 * OpenSCAD, and the pieces slow to cut) */
#define TG_SCAD_PRINT_MAX_FACES 100000

/* OpenSCAD library: module toric_NAME(scale, thickness[, drain]), function
 * toric_NAME_vnf (BOSL2 VNF), toric_NAME_max_thickness; with coarse (may
 * be NULL) the same named toric_NAME_coarse* from the coarse mesh; with
 * print (may be NULL) module toric_NAME_print(scale, thickness, ball),
 * which toric_NAME uses where its own shell is not valid. */
int tg_write_scad(tg_out *o, const tg_surface *s, const tg_mesh *m,
                  const tg_topology *t, const tg_shell *sh,
                  const tg_thickness *th, const tg_scad_coarse *coarse,
                  const tg_scad_print *print, const tg_write_options *opt, tg_diag *d);

/* OpenSCAD library of an offset solid (tg_solid_build at opt's thickness
 * and scale): module toric_NAME_offset(), function toric_NAME_offset_vnf()
 * and the constants toric_NAME_offset_thickness and _scale. */
int tg_write_scad_offset(tg_out *o, const tg_surface *s, const tg_mesh *solid,
                         const tg_write_options *opt, tg_diag *d);

/* POV-Ray include: #declare Toric_NAME = mesh2 { ... }, inside the guard
 * #ifndef (Toric_NAME_Inc) (read once; the including scene's #version is
 * kept in Toric_NAME_Inc and restored at the end). */
int tg_write_pov(tg_out *o, const tg_surface *s, const tg_mesh *m,
                 const tg_topology *t, const tg_write_options *opt,
                 tg_diag *d);

/* The same include plus the printable solid of tg_write_stl_solid as
 * #declare Toric_NAME_Solid = mesh2 { ... inside_vector ... } (closed,
 * flat-shaded); refuses what tg_write_stl_solid refuses. */
int tg_write_pov_solid(tg_out *o, const tg_surface *s, const tg_mesh *m,
                       const tg_topology *t, const tg_shell *sh,
                       const tg_thickness *th, const tg_write_options *opt,
                       tg_diag *d);

/* The same include plus an offset solid (tg_solid_build, at opt's scale
 * and thickness) as Toric_NAME_Solid. */
int tg_write_pov_offset(tg_out *o, const tg_surface *s, const tg_mesh *m,
                        const tg_topology *t, const tg_mesh *solid,
                        const tg_write_options *opt, tg_diag *d);

/* A complete POV-Ray scene from a template (README.md, "POV-Ray"). */
int tg_write_scene(tg_out *o, const tg_surface *s, const tg_mesh *m,
                   const tg_topology *t, const tg_write_options *opt,
                   tg_diag *d);

/* ---- the paper's Fig. 1 --------------------------------------------------- */

/* Every lattice polygon with Vol2 <= max_vol2 (1 .. 24) up to affine
 * unimodular equivalence, one `key: value` paragraph each (normal form,
 * Vol2, lattice points, singular vertices, Bezier type, real structures);
 * README.md, "Lattice polygons". */
int tg_write_polygons(tg_out *o, int max_vol2, tg_diag *d);

/* ---- jobs: every stage once ---------------------------------------------- */

typedef struct tg_job tg_job;

/* Parses a spec (text of len bytes, or a file of at most 1 MiB) with -D
 * overrides and builds its surface.  NULL with d set on any error. */
tg_job *tg_job_from_text(const char *text, size_t len, const char *file,
                         const tg_define *defines, int ndefines, tg_diag *d);
tg_job *tg_job_from_file(const char *path, const tg_define *defines,
                         int ndefines, tg_diag *d);
void tg_job_free(tg_job *job);

const tg_surface *tg_job_surface(const tg_job *job);

/* The first warning about the spec ("file:line:col: warning: ..."), or NULL:
 * a formula that cancels to under 1e-7 of its terms, where the spec's
 * values sit next to a degenerate case and digits are lost. */
const char *tg_job_warning(const tg_job *job);

/* Meshes the job's surface and computes adjacency and topology.  Returns 0,
 * or -1 with d set; a job is meshed once (a second call is an error). */
int tg_job_mesh(tg_job *job, const tg_mesh_options *opt, tg_diag *d);

/* The exact implicit degree of the surface (computed once; 0: the image is
 * not a surface; -1: not computed, Vol2 above 16). */
int tg_job_implicit_degree(tg_job *job);

/* NULL before tg_job_mesh. */
const tg_mesh *tg_job_get_mesh(const tg_job *job);
const tg_adjacency *tg_job_adjacency(const tg_job *job);
const tg_topology *tg_job_topology(const tg_job *job);

/* The shell and its thickness limits, built on first use.  NULL with d set
 * when the job has no mesh or the shell cannot be built. */
const tg_shell *tg_job_shell(tg_job *job, tg_diag *d);
const tg_thickness *tg_job_thickness(tg_job *job, tg_diag *d);

/* The thickened surface's topology and limit (tg_thickening_compute on
 * about `points` grid points), computed on first use (with the printable
 * union's balls when the library needed them first).  NULL with d set when
 * it cannot be. */
const tg_thickening *tg_job_thickening(tg_job *job, uint32_t points, tg_diag *d);

/* The offset solid at opt's thickness and scale (tg_solid_build), built on
 * first use; refused above the thickening limit unless opt->merge (asked at another thickness or scale, it is built again and
 * the one returned before is freed); *stats (stats may be NULL) its shell
 * counts.  NULL with d set when it cannot be built. */
const tg_mesh *tg_job_offset_solid(tg_job *job, const tg_write_options *opt,
                                   const tg_solid_stats **stats, tg_diag *d);

typedef enum {
    TG_FORMAT_INFO,
    TG_FORMAT_OBJ,
    TG_FORMAT_STL,          /* the printable solid: a shell of has_thickness, or
                               the solid a closed surface bounds; refused for
                               surfaces that bound none */
    TG_FORMAT_STL_MESH,     /* the mesh triangles as they are, as binary STL */
    TG_FORMAT_SCAD,         /* with solid TG_SOLID_OFFSET: tg_write_scad_offset */
    TG_FORMAT_POV,          /* the include; with has_thickness also the solid
                               of TG_FORMAT_STL as Toric_NAME_Solid, refused
                               where that is */
    TG_FORMAT_SCENE,
} tg_format;

/* Writes one format of a meshed job, computing each part it needs once. */
int tg_job_write(tg_job *job, tg_format format, const tg_write_options *opt,
                 tg_out *o, tg_diag *d);

/* ---- stage counters ----------------------------------------------------- */

/* How often each stage ran in this process: a check that no command
 * computes anything twice. */
typedef enum {
    TG_STAGE_PARSE,
    TG_STAGE_SURFACE,
    TG_STAGE_MESH,
    TG_STAGE_ADJACENCY,
    TG_STAGE_TOPOLOGY,
    TG_STAGE_SHELL,
    TG_STAGE_THICKNESS,
    TG_STAGE_SOLID,
    TG_STAGE_COUNT
} tg_stage;
void tg_stage_counts(unsigned long counts[TG_STAGE_COUNT]);
const char *tg_stage_name(tg_stage s);

#ifdef __cplusplus
}
#endif

#endif
