/* job.h - everything one toricgen run has built, handed to the writers.
 *
 * Data flows one way: spec text -> tg_spec -> tg_surface -> tg_mesh (+ its
 * tg_topology) -> writers.  Writers read a job and write to a tg_out; they
 * never print, never exit, and report problems through tg_diag. */
#ifndef TG_JOB_H
#define TG_JOB_H

#include "diag.h"
#include "mesh.h"
#include "out.h"
#include "spec.h"
#include "topology.h"
#include "toric.h"

typedef struct {
    const char *spec_path;
    tg_spec spec;
    tg_surface surf;
    tg_mesh *mesh;
    tg_topology topo;
    /* options shared by the writers */
    double scale;           /* --scale, default 1 */
    int has_scale;          /* --scale was given (writers may pick a default) */
    double thickness;       /* --thickness, default 0 */
    int has_thickness;
    int res[2];             /* resolution the mesh was built with */
    const char *template_name;  /* --template, scene writer */
    const char *template_dir;   /* directory holding the templates */
} tg_job;

typedef int (*tg_writer)(tg_out *o, const tg_job *job, tg_diag *d);

/* Writers (one file each). */
int tg_write_obj(tg_out *o, const tg_job *job, tg_diag *d);      /* write_obj.c */
int tg_write_stl(tg_out *o, const tg_job *job, tg_diag *d);      /* write_stl.c: surface, or solid when thickness given */
int tg_write_info(tg_out *o, const tg_job *job, tg_diag *d);     /* write_info.c */
int tg_write_scad(tg_out *o, const tg_job *job, tg_diag *d);     /* write_scad.c */
int tg_write_pov(tg_out *o, const tg_job *job, tg_diag *d);      /* write_pov.c: include file */
int tg_write_scene(tg_out *o, const tg_job *job, tg_diag *d);    /* write_scene.c: full scene */

#endif
