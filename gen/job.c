/* job.c - one spec through the pipeline, each stage at most once.
 *
 * A job owns everything built from one spec: the parsed spec and its
 * surface (at load), the mesh with its adjacency and topology (tg_job_mesh),
 * and the shell and thickness limits (on first use).  tg_job_write hands
 * each writer only the parts it reads. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <math.h>

#include "degree.h"
#include "diag.h"
#include "pieces.h"
#include "mesh.h"
#include "shell.h"
#include "spec.h"
#include "toric.h"

struct tg_job {
    tg_spec spec;
    tg_surface surf;
    tg_mesh *mesh;
    tg_adjacency *adj;
    tg_topology topo;
    int shell_state;        /* 0 not tried, 1 built, -1 failed (shell_diag) */
    tg_shell shell;
    tg_diag shell_diag;
    int have_thickness;
    tg_thickness th;
    char warning[sizeof ((tg_spec *)0)->warning + 300];
    int degree_state;       /* 0 not computed, 1 computed */
    int degree;
    tg_mesh *offset;        /* the offset solid, at offset_opt */
    tg_solid_options offset_opt;
    tg_solid_stats offset_stats;
    int thickening_state;   /* 0 not computed, 1 computed, -1 failed (its diag) */
    tg_thickening thickening;
    tg_diag thickening_diag;
};

static tg_job *finish_load(tg_job *job, int rc, tg_diag *d)
{
    const tg_spec *sp = &job->spec;
    if (rc == 0 && sp->warning[0])
        snprintf(job->warning, sizeof job->warning, "%s:%d:%d: warning: %s", sp->file,
                 sp->warning_loc.line, sp->warning_loc.col, sp->warning);
    if (rc == 0 && tg_surface_build(&job->spec, &job->surf, d) == 0)
        return job;
    tg_job_free(job);
    return NULL;
}

tg_job *tg_job_from_text(const char *text, size_t len, const char *file,
                         const tg_define *defines, int ndefines, tg_diag *d)
{
    tg_job *job = calloc(1, sizeof *job);
    if (!job) {
        tg_diag_plain(d, "out of memory");
        return NULL;
    }
    return finish_load(job, tg_spec_parse(text, len, file, defines, ndefines, &job->spec, d), d);
}

tg_job *tg_job_from_file(const char *path, const tg_define *defines, int ndefines,
                         tg_diag *d)
{
    tg_job *job = calloc(1, sizeof *job);
    if (!job) {
        tg_diag_plain(d, "out of memory");
        return NULL;
    }
    return finish_load(job, tg_spec_load(path, defines, ndefines, &job->spec, d), d);
}

void tg_job_free(tg_job *job)
{
    if (!job)
        return;
    if (job->shell_state == 1)
        tg_shell_free(&job->shell);
    tg_adjacency_free(job->adj);
    tg_mesh_free(job->mesh);
    tg_mesh_free(job->offset);
    tg_surface_free(&job->surf);
    tg_spec_free(&job->spec);
    free(job);
}

const tg_surface *tg_job_surface(const tg_job *job) { return &job->surf; }

const char *tg_job_warning(const tg_job *job)
{
    return job->warning[0] ? job->warning : NULL;
}
const tg_mesh *tg_job_get_mesh(const tg_job *job) { return job->mesh; }
const tg_adjacency *tg_job_adjacency(const tg_job *job) { return job->adj; }
const tg_topology *tg_job_topology(const tg_job *job) { return job->mesh ? &job->topo : NULL; }

int tg_job_mesh(tg_job *job, const tg_mesh_options *opt, tg_diag *d)
{
    if (job->mesh) {
        tg_diag_plain(d, "the job is already meshed");
        return -1;
    }
    tg_mesh *m = tg_mesh_build(&job->surf, opt, d);
    if (!m)
        return -1;
    job->adj = tg_adjacency_build(m);
    if (!job->adj || tg_topology_compute(m, job->adj, &job->topo)) {
        tg_adjacency_free(job->adj);
        job->adj = NULL;
        tg_mesh_free(m);
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    job->mesh = m;
    return 0;
}

const tg_shell *tg_job_shell(tg_job *job, tg_diag *d)
{
    if (!job->mesh) {
        tg_diag_plain(d, "the job has no mesh");
        return NULL;
    }
    if (job->shell_state == 0)
        job->shell_state = tg_shell_build(job->mesh, job->adj, &job->topo, &job->shell,
                                          &job->shell_diag) == 0 ? 1 : -1;
    if (job->shell_state == 1)
        return &job->shell;
    /* shell_diag has no file name, so this is the bare message, which d
     * prefixes with its own */
    tg_diag_plain(d, "%s", job->shell_diag.msg);
    return NULL;
}

/* Limits of a shell that cannot be built: display only, thickness 0. */
const tg_thickness *tg_job_thickness(tg_job *job, tg_diag *d)
{
    if (!job->mesh) {
        tg_diag_plain(d, "the job has no mesh");
        return NULL;
    }
    if (!job->have_thickness) {
        tg_diag ignored = {0};
        const tg_shell *sh = tg_job_shell(job, &ignored);
        tg_thickness_limits(&job->surf, job->mesh, &job->topo, sh, &job->th);
        job->have_thickness = 1;
    }
    return &job->th;
}

enum { DEGREE_MAX_VOL2 = 16 };     /* about 0.2 s; the cost grows as Vol2^9 */

int tg_job_implicit_degree(tg_job *job)
{
    if (!job->degree_state) {
        if (tg_surface_implicit_degree(&job->surf, DEGREE_MAX_VOL2, &job->degree))
            job->degree = -1;
        job->degree_state = 1;
    }
    return job->degree;
}

tg_write_options tg_write_defaults(void)
{
    tg_write_options o;
    memset(&o, 0, sizeof o);
    o.scale = 1;
    o.template_name = "studio";
    o.template_dir = "templates";
    return o;
}

/* Whether opt asks for the offset solid (TG_SOLID_*). */
static int wants_offset(const tg_shell *sh, const tg_thickness *th, const tg_write_options *opt)
{
    if (opt->solid != TG_SOLID_AUTO)
        return opt->solid == TG_SOLID_OFFSET;
    if (!opt->has_thickness || !(opt->thickness > 0))
        return 0;
    return sh->kind == TG_SHELL_DISPLAY ||
           (th->mesh_dependent && !(opt->thickness < opt->scale * th->limit));
}

const tg_thickening *tg_job_thickening(tg_job *job, uint32_t points, tg_diag *d)
{
    if (!job->thickening_state)
        job->thickening_state = tg_thickening_compute(&job->surf, NULL, points, &job->thickening,
                                                      &job->thickening_diag) ? -1 : 1;
    if (job->thickening_state > 0)
        return &job->thickening;
    *d = job->thickening_diag;
    return NULL;
}

/* Refuses an offset solid above the thickening limit (unless opt->merge):
 * it would not be a thickened copy of the surface. */
static int check_thickening(tg_job *job, const tg_solid_options *so, const tg_write_options *opt,
                            tg_diag *d)
{
    if (opt->merge || !(so->thickness > 0 && so->scale > 0))
        return 0;
    const tg_thickening *t = tg_job_thickening(job, opt->thickening_points, d);
    if (!t)
        return -1;
    if (so->thickness < t->limit * so->scale)
        return 0;
    char why[160] = "";     /* an unresolved limit says how far to trust it */
    if (!t->resolved)
        snprintf(why, sizeof why, "; sheets come within a few of the measuring grid's cells of "
                                  "%.2g of each other, so it may be lower", t->cell * so->scale);
    tg_diag_plain(d, "thickness %g is not below %.4g, %swhere the points within thickness/2 of "
                     "%s change topology (%s%s): the offset solid would not be a thickened copy "
                     "of the surface; give a smaller thickness, or --merge to build it anyway",
                  so->thickness, t->limit * so->scale, t->resolved ? "" : "about ",
                  tg_surface_name(&job->surf), t->change, why);
    return -1;
}

const tg_mesh *tg_job_offset_solid(tg_job *job, const tg_write_options *opt,
                                   const tg_solid_stats **stats, tg_diag *d)
{
    tg_solid_options so = {.thickness = opt->has_thickness ? opt->thickness : 0,
                           .scale = opt->scale};
    if (check_thickening(job, &so, opt, d))
        return NULL;
    if (job->offset && (job->offset_opt.thickness != so.thickness ||
                        job->offset_opt.scale != so.scale)) {
        tg_mesh_free(job->offset);      /* another thickness: the last one is kept */
        job->offset = NULL;
    }
    if (!job->offset) {
        job->offset = tg_solid_build(&job->surf, &so, &job->offset_stats, d);
        job->offset_opt = so;
    }
    if (stats)
        *stats = &job->offset_stats;
    return job->offset;
}

/* The printable solid: a shell of the given thickness, the offset solid,
 * or without a thickness the solid a closed two-sided surface bounds. */
static int write_stl(tg_job *job, const tg_write_options *opt, tg_out *o, tg_diag *d)
{
    if (opt->solid == TG_SOLID_OFFSET) {
        const tg_mesh *so = tg_job_offset_solid(job, opt, NULL, d);
        return so ? tg_write_stl_offset(o, &job->surf, so, opt->thickness, d) : -1;
    }
    const tg_shell *sh = tg_job_shell(job, d);
    if (sh && !opt->has_thickness && sh->kind != TG_SHELL_HOLLOW) {
        tg_diag_plain(d, "%s bounds no solid (it is %s): give --thickness H for a printable "
                         "shell, or write the bare surface with 'toricgen mesh -o FILE.stl'",
                      job->surf.name, sh->kind == TG_SHELL_DISPLAY ? "not printable" : "open");
        return -1;
    }
    const tg_thickness *th = sh ? tg_job_thickness(job, d) : NULL;
    if (!th)
        return -1;
    if (wants_offset(sh, th, opt)) {
        const tg_mesh *so = tg_job_offset_solid(job, opt, NULL, d);
        return so ? tg_write_stl_offset(o, &job->surf, so, opt->thickness, d) : -1;
    }
    return tg_write_stl_solid(o, &job->surf, job->mesh, sh, th, opt, d);
}

/* The shell in *sh and its limits, for the writers that take both; NULL
 * with d set when the shell cannot be built. */
static const tg_thickness *shell_limits(tg_job *job, const tg_shell **sh, tg_diag *d)
{
    *sh = tg_job_shell(job, d);
    return *sh ? tg_job_thickness(job, d) : NULL;
}

/* The coarse level of an OpenSCAD library: a second mesh of the surface
 * with its own adjacency, topology, shell and limits. */
typedef struct {
    tg_mesh *mesh;
    tg_adjacency *adj;
    tg_topology topo;
    int have_shell;
    tg_shell shell;
    tg_thickness th;
} coarse_level;

static void coarse_free(coarse_level *c)
{
    if (c->have_shell)
        tg_shell_free(&c->shell);
    tg_adjacency_free(c->adj);
    tg_mesh_free(c->mesh);
}

/* Meshes the surface with mo and builds the shell, which must be of the
 * fine one's kind (the topology is the surface's, not the mesh's). */
static int coarse_try(const tg_job *job, const tg_mesh_options *mo, tg_shell_kind kind,
                      coarse_level *c, tg_diag *d)
{
    memset(c, 0, sizeof *c);
    c->mesh = tg_mesh_build(&job->surf, mo, d);
    if (!c->mesh)
        return -1;
    c->adj = tg_adjacency_build(c->mesh);
    if (!c->adj || tg_topology_compute(c->mesh, c->adj, &c->topo)) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    if (tg_shell_build(c->mesh, c->adj, &c->topo, &c->shell, d) != 0)
        return -1;
    c->have_shell = 1;
    if (c->shell.kind != kind) {
        tg_diag_plain(d, "the coarse mesh makes a %s shell, the mesh a %s one",
                      tg_shell_kind_name(c->shell.kind), tg_shell_kind_name(kind));
        return -1;
    }
    return 0;
}

/* The coarse level: the mesh at TG_SCAD_COARSE_TOLERANCE, or when its
 * shell has more than TG_SCAD_COARSE_FACES faces (BOSL2's vnf_validate is
 * quadratic in them) a uniform grid of the spec's ratio whose shell has no
 * more, about the finest. */
/* Replaces *c by the uniform grid of n segments (the spec's ratio) when
 * its shell has at most TG_SCAD_COARSE_FACES faces; returns those faces,
 * or 0 when it could not be built. */
static uint32_t coarse_grid(const tg_job *job, int n, tg_shell_kind kind, coarse_level *c)
{
    coarse_level u;
    tg_mesh_options uo = {.res = {n, 0}};
    tg_diag ud = {0};
    uint32_t faces = 0;
    if (coarse_try(job, &uo, kind, &u, &ud) == 0)
        faces = u.shell.nfaces;
    if (faces && faces <= TG_SCAD_COARSE_FACES) {
        coarse_free(c);
        *c = u;
    } else {
        coarse_free(&u);
    }
    return faces;
}

static int coarse_build(const tg_job *job, tg_shell_kind kind, coarse_level *c, tg_diag *d)
{
    tg_mesh_options mo = {.tolerance = TG_SCAD_COARSE_TOLERANCE};
    int rc = coarse_try(job, &mo, kind, c, d);
    if (rc == 0 && c->shell.nfaces > TG_SCAD_COARSE_FACES) {
        /* faces grow about as n^2: a probe at 8 segments, then the n that
         * should reach the cap, one less while it is over */
        uint32_t probe = coarse_grid(job, 8, kind, c);
        int n = probe ? (int)(8 * sqrt((double)TG_SCAD_COARSE_FACES / probe)) : 0;
        n = n > 16 ? 16 : n;
        while (n >= 3 && n != 8 && coarse_grid(job, n, kind, c) > TG_SCAD_COARSE_FACES)
            n--;
    }
    if (rc)
        return -1;
    return tg_thickness_limits(&job->surf, c->mesh, &c->topo, &c->shell, &c->th);
}

/* Whether the library gets a printable union: where the surface has no
 * valid shell of its own (it crosses or touches itself) or the shell's
 * limit depends on the mesh (singular points). */
static int needs_print(const tg_shell *sh, const tg_thickness *th)
{
    return sh->kind == TG_SHELL_DISPLAY || th->mesh_dependent;
}

/* The print mesh at TG_SCAD_PRINT_TOLERANCE and its pieces; -1 with d set
 * when they cannot be made (the library then says why). */
static int print_build(const tg_job *job, double tol, tg_mesh **pm, tg_pieces *pc, tg_diag *d)
{
    /* isotropic: the pieces are cut along the double curves, which long
     * faces would cross at shallow angles */
    tg_mesh_options mo = {.tolerance = tol > 0 ? tol : TG_SCAD_PRINT_TOLERANCE,
                          .max_faces = TG_SCAD_PRINT_MAX_FACES, .isotropic = 1};
    *pm = tg_mesh_build(&job->surf, &mo, d);
    return *pm ? tg_pieces_build(&job->surf, *pm, pc, d) : -1;
}

/* The thickening limit with the printable union's balls (first: per level
 * of pc), kept as the job's thickening. */
static const tg_thickening *union_thickening(tg_job *job, const tg_pieces *pc, uint32_t points,
                                             double *first, double *ball_max, tg_diag *d)
{
    double reach[TG_PIECES_LEVELS], lo[TG_PIECES_LEVELS], hi[TG_PIECES_LEVELS];
    for (int l = 0; l < pc->nlevels; l++) {
        const tg_piece_level *v = &pc->level[l];
        reach[l] = 0;
        for (uint32_t b = 0; b < pc->nballs; b++)
            reach[l] = fmax(reach[l], v->reach[b]);
        lo[l] = l ? pc->level[l - 1].limit : 0;
        hi[l] = v->limit;
    }
    tg_thickening_balls balls = {pc->centre, pc->nballs, pc->nlevels, reach, lo, hi, first,
                                 ball_max};
    job->thickening_state = tg_thickening_compute(&job->surf, &balls, points, &job->thickening,
                                                  &job->thickening_diag) ? -1 : 1;
    return tg_job_thickening(job, points, d);
}

/* The library with its coarse level, or without one when the coarse mesh
 * cannot be built or shelled alike (the fine level alone is still right). */
static int write_scad(tg_job *job, const tg_write_options *opt, tg_out *o, tg_diag *d)
{
    const tg_shell *sh;
    const tg_thickness *th = shell_limits(job, &sh, d);
    coarse_level c = {0};
    tg_diag cd = {0};
    if (!th)
        return -1;
    int have = coarse_build(job, sh->kind, &c, &cd) == 0;
    tg_scad_coarse lod = {c.mesh, &c.shell, &c.th};
    tg_mesh *pm = NULL;
    tg_pieces pc = {0};
    tg_diag pd = {0};
    int print = needs_print(sh, th), made = print && print_build(job, opt->print_tolerance, &pm, &pc, &pd) == 0;
    double first[TG_PIECES_LEVELS], ball_max[TG_PIECES_LEVELS];
    const tg_thickening *tk =
        made ? union_thickening(job, &pc, opt->thickening_points, first, ball_max, d) : NULL;
    tg_scad_print pr = {pm, made ? &pc : NULL, pd.msg, tk, first, ball_max};
    int rc = made && !tk ? -1
             : tg_write_scad(o, &job->surf, job->mesh, &job->topo, sh, th, have ? &lod : NULL,
                             print ? &pr : NULL, opt, d);
    tg_pieces_free(&pc);
    tg_mesh_free(pm);
    coarse_free(&c);
    return rc;
}

/* The include with the printable solid of stl --thickness. */
static int write_pov_solid(tg_job *job, const tg_write_options *opt, tg_out *o, tg_diag *d)
{
    const tg_shell *sh;
    const tg_thickness *th = opt->solid == TG_SOLID_OFFSET ? NULL : shell_limits(job, &sh, d);
    if (opt->solid == TG_SOLID_OFFSET || (th && wants_offset(sh, th, opt))) {
        const tg_mesh *so = tg_job_offset_solid(job, opt, NULL, d);
        return so ? tg_write_pov_offset(o, &job->surf, job->mesh, &job->topo, so, opt, d) : -1;
    }
    return th ? tg_write_pov_solid(o, &job->surf, job->mesh, &job->topo, sh, th, opt, d) : -1;
}

/* Refuses scales and thicknesses whose coordinates would not be finite
 * numbers (or would leave the range where STL's floats hold them), before
 * anything is written. */
static int check_finite(const tg_job *job, const tg_write_options *opt, tg_diag *d)
{
    double big = 0;
    for (int k = 0; k < 6; k++)
        big = fmax(big, fabs(job->topo.bbox[k]));
    double reach = opt->scale * big + (opt->has_thickness ? opt->thickness : 0);
    if (opt->scale > 0 && isfinite(reach) && reach < 1e30)
        return 0;
    tg_diag_plain(d, "--scale %g (and --thickness) would put coordinates beyond 1e30: choose a "
                     "smaller scale", opt->scale);
    return -1;
}

/* A whole surface through infinity has a topology but no bounded mesh. */
static int refuse_unbounded(const tg_job *job, tg_diag *d)
{
    const tg_surface *s = &job->surf;
    char keep[64] = "";
    for (int c = 0; c < 4; c++)
        if (s->bounded_charts >> c & 1) {
            strcat(keep, " ");
            strcat(keep, tg_copy_name(c));
        }
    char where[128];
    tg_point_text(s, s->infinity_q, s->infinity_copy, where, sizeof where);
    tg_diag_plain(d, "the whole surface %s meets the plane at infinity (x0 = 0 at %s), so it has "
                     "no bounded mesh: 'toricgen info' gives its topology%s%s", s->name, where,
                  keep[0] ? "; the copies where x0 keeps one sign can be meshed: domain signs" : "",
                  keep);
    return -1;
}

int tg_job_write(tg_job *job, tg_format format, const tg_write_options *options,
                 tg_out *o, tg_diag *d)
{
    const tg_thickness *th;
    tg_write_options own = *options;
    const tg_write_options *opt = &own;
    if (!own.spec_path)
        own.spec_path = job->spec.file;     /* generated headers name the spec */
    if (!job->mesh) {
        tg_diag_plain(d, "the job has no mesh");
        return -1;
    }
    if (job->mesh->projective && format == TG_FORMAT_INFO) {
        tg_info_extra x = {-1, tg_job_implicit_degree(job), 1, NULL, opt->thickening};
        return tg_write_info(o, &job->surf, job->mesh, &job->topo, NULL, &x, d);
    }
    if (job->mesh->projective)
        return refuse_unbounded(job, d);
    if (check_finite(job, opt, d))
        return -1;
    switch (format) {
    case TG_FORMAT_INFO:
        th = tg_job_thickness(job, d);
        if (!th)
            return -1;
        tg_info_extra x = {tg_mesh_chord_error(&job->surf, job->mesh, job->adj),
                           tg_job_implicit_degree(job), opt->scale, NULL, opt->thickening};
        if (opt->thickening && !(x.thickening = tg_job_thickening(job, opt->thickening_points, d)))
            return -1;
        return tg_write_info(o, &job->surf, job->mesh, &job->topo, th, &x, d);
    case TG_FORMAT_OBJ:
        return tg_write_obj(o, &job->surf, job->mesh, opt->scale, d);
    case TG_FORMAT_STL_MESH:
        return tg_write_stl_surface(o, &job->surf, job->mesh, &job->topo, opt->scale, d);
    case TG_FORMAT_STL:
        return write_stl(job, opt, o, d);
    case TG_FORMAT_SCAD:
        if (opt->solid == TG_SOLID_OFFSET) {
            const tg_mesh *so = tg_job_offset_solid(job, opt, NULL, d);
            return so ? tg_write_scad_offset(o, &job->surf, so, opt, d) : -1;
        }
        return write_scad(job, opt, o, d);
    case TG_FORMAT_POV:
        return opt->has_thickness ? write_pov_solid(job, opt, o, d)
                                  : tg_write_pov(o, &job->surf, job->mesh, &job->topo, opt, d);
    case TG_FORMAT_SCENE:
        return tg_write_scene(o, &job->surf, job->mesh, &job->topo, opt, d);
    }
    tg_diag_plain(d, "unknown format");
    return -1;
}
