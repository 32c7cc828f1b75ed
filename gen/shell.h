/* shell.h - printable solids from a surface mesh: thickened sheets, walls,
 * hollow shells, and the thickness that keeps them valid.
 *
 * A shell has exactly two points per mesh vertex v: (v,+) and (v,-), placed
 * at pos[v] + thickness * dir.  Which of the two a face corner uses is the
 * sign of the corner's attribute normal against the vertex's reference
 * normal, so the one-sided Moebius strip glues its two offset sheets along
 * the core by construction: a corner on the far side of the core picks the
 * other point.  Faces are the generator's, never found by welding.
 *
 *   open surface (orientable or not): sheets at +-thickness/2, joined by a
 *     wall along every boundary edge; boundary of the solid = double cover;
 *   closed orientable surface: outer sheet on the surface, inner sheet
 *     offset inward by thickness; thickness 0 is the solid itself;
 *   self-crossing or self-touching surface (closed one-sided, non-manifold
 *     vertex or edge), or one with a cusp (corner normals all around a
 *     point, so no offset direction there): built like an open one, for
 *     display only. */
#ifndef TG_SHELL_H
#define TG_SHELL_H

#include <stdint.h>

#include "job.h"
#include "mesh.h"
#include "topology.h"

typedef enum {
    TG_SHELL_SLAB,      /* open, two-sided: two sheets and walls */
    TG_SHELL_ONESIDED,  /* open, one-sided (Moebius): one glued sheet, walls */
    TG_SHELL_HOLLOW,    /* closed orientable: solid, or outer + inner wall */
    TG_SHELL_DISPLAY,   /* crosses or touches itself: not a printable solid */
} tg_shell_kind;

typedef struct {
    tg_shell_kind kind;
    uint32_t nverts;        /* mesh vertices; points = 2 * nverts */
    double *dir;            /* 3 per point: offset per unit of thickness.
                               point v is (v,+), point nverts + v is (v,-) */
    uint32_t nfaces;        /* triangles, counter-clockwise seen from outside */
    uint32_t *tri;          /* 3 point indices per face */
    uint32_t nsurf;         /* tri[0 .. 3*nsurf): sheet of the (v,+) points.
                               For HOLLOW these are the solid at thickness 0
                               and use points < nverts only */
    uint32_t nsheet;        /* faces of both sheets; walls follow */
    const char *why;        /* DISPLAY: why no solid, e.g. "crosses itself";
                               NULL otherwise */
} tg_shell;

/* Builds the shell of mesh m, whose topology t was computed by
 * tg_mesh_topology.  Needs every face non-degenerate (three distinct
 * vertices) and a boundary made of simple loops.  Returns 0, or -1 with d
 * set.  Free with tg_shell_free. */
int tg_shell_build(const tg_mesh *m, const tg_topology *t, tg_shell *sh,
                   tg_diag *d);
void tg_shell_free(tg_shell *sh);

/* Position of shell point i for the given scale and (scaled) thickness. */
void tg_shell_point(const tg_shell *sh, const tg_mesh *m, uint32_t i,
                    double scale, double thickness, double p[3]);

/* Smallest positive total thickness (at scale 1) at which some sheet face
 * of the shell turns over; HUGE_VAL if none does.  A mesh-level check of
 * local validity, independent of curvature. */
double tg_shell_flip_limit(const tg_shell *sh, const tg_mesh *m);

/* The thickness limits of a job's surface and mesh, at scale 1 (total
 * thickness, exclusive: the solid is valid for 0 < thickness < limit, and
 * 0 <= thickness for HOLLOW). */
typedef struct {
    tg_shell_kind kind;
    /* From exact principal curvatures: each offset may not reach the
     * smallest radius of curvature on the side it goes to (sheets at +-h/2:
     * h < 2 / max|k|; an inward wall at h: h < 1 / max k, k > 0 where the
     * surface bends away from the outward normal).  The maximum is searched
     * on the mesh vertices and refined on the exact surface, except with
     * singular vertices (cone apex, horn points; curvature is unbounded
     * near them), where only the non-singular mesh vertices count. */
    double curvature;
    /* First thickness at which a sheet face of this mesh turns over
     * (tg_shell_flip_limit): coarse faces in strongly bent places turn over
     * a little before the exact limit. */
    double flip;
    double limit;           /* the smaller of the two: what is safe */
    const char *why;        /* DISPLAY: why no solid (tg_shell.why) */
    int mesh_dependent;     /* singular vertices: curvature is mesh-sampled */
} tg_thickness;

/* Fills *th.  Returns 0, or -1 (th->limit = 0) when the job has no mesh or
 * its shell cannot be built. */
int tg_thickness_limits(const tg_job *job, tg_thickness *th);

/* th.limit of tg_thickness_limits; kind and mesh_dependent may be NULL. */
double tg_max_thickness(const tg_job *job, tg_shell_kind *kind,
                        int *mesh_dependent);

/* "slab", "one-sided", "hollow" or "display". */
const char *tg_shell_kind_name(tg_shell_kind k);

/* Kind from topology and the mesh's vertex fans alone (cheap; does not see
 * cusps, which tg_shell_build finds from the corner normals). */
tg_shell_kind tg_shell_classify(const tg_mesh *m, const tg_topology *t);

#endif
