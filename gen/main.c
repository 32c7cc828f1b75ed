/* main.c - the toricgen command line: parse options, run the pipeline
 * spec -> surface -> mesh -> topology, hand the job to one writer. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "job.h"

#define TG_VERSION "0.1.0"

static const char usage[] =
    "usage: toricgen COMMAND SPEC [options]\n"
    "\n"
    "commands:\n"
    "  info    print key: value facts about the surface and its mesh\n"
    "  mesh    write the mesh: -o FILE.obj (with uv and normals) or FILE.stl\n"
    "  scad    write an OpenSCAD library (module toric_NAME, function toric_NAME_vnf)\n"
    "  stl     write the (thickened) solid as binary STL\n"
    "  pov     write a POV-Ray include file (#declare Toric_NAME = mesh2 {...})\n"
    "  scene   write a complete POV-Ray scene\n"
    "\n"
    "options:\n"
    "  -o FILE           output file (default: standard output for info)\n"
    "  --res N | N0xN1   mesh resolution in segments (N keeps the spec's ratio)\n"
    "  -D NAME=VALUE     override a 'param' of the spec\n"
    "  --thickness H     shell thickness (same units as the scaled output)\n"
    "  --scale S         multiply the paper's coordinates by S (default 1)\n"
    "  --template NAME   scene template (default studio)\n"
    "  --templates DIR   directory of scene templates (default templates)\n"
    "  --help, --version\n";

enum { MAX_DEFINES = 64 };

typedef struct {
    const char *command, *spec, *out;
    int res[2];
    tg_define defines[MAX_DEFINES];
    int ndefines;
} options;

static const struct {
    const char *name;
    tg_writer write;
    int needs_out;
} commands[] = {
    {"info", tg_write_info, 0}, {"mesh", NULL, 1},      {"scad", tg_write_scad, 1},
    {"stl", tg_write_stl, 1},   {"pov", tg_write_pov, 1}, {"scene", tg_write_scene, 1},
};

static int bad_usage(const char *msg, const char *arg)
{
    fprintf(stderr, "toricgen: %s%s%s\n(see toricgen --help)\n", msg, arg ? ": " : "", arg ? arg : "");
    return 2;
}

static int parse_number(const char *s, double *x)
{
    char *end;
    *x = strtod(s, &end);
    return *end || end == s || !(*x == *x) ? -1 : 0;
}

static int parse_res(const char *s, int res[2])
{
    char *end;
    long a = strtol(s, &end, 10), b = 0;
    if (*end == 'x') {
        b = strtol(end + 1, &end, 10);
        if (b < 2 || b > TG_MAX_RES)
            return -1;
    }
    if (*end || a < 2 || a > TG_MAX_RES)
        return -1;
    res[0] = (int)a;
    res[1] = (int)b;
    return 0;
}

/* Returns 0, or the exit status for a usage error. */
static int parse_args(int argc, char **argv, options *op, tg_job *job)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = 1;
        if (!strcmp(a, "-o")) {
            op->out = val;
        } else if (!strcmp(a, "--res")) {
            if (!val || parse_res(val, op->res))
                return bad_usage("--res needs N or N0xN1 with 2 <= N <= 2048", val);
        } else if (!strcmp(a, "-D")) {
            if (!val || !strchr(val, '=') || op->ndefines == MAX_DEFINES)
                return bad_usage("-D needs NAME=VALUE", val);
            op->defines[op->ndefines++].text = val;
        } else if (!strncmp(a, "-D", 2) && strchr(a, '=')) {
            if (op->ndefines == MAX_DEFINES)
                return bad_usage("too many -D options", NULL);
            op->defines[op->ndefines++].text = a + 2;
            takes = 0;
        } else if (!strcmp(a, "--thickness")) {
            if (!val || parse_number(val, &job->thickness) || job->thickness < 0)
                return bad_usage("--thickness needs a number >= 0", val);
            job->has_thickness = 1;
        } else if (!strcmp(a, "--scale")) {
            if (!val || parse_number(val, &job->scale) || !(job->scale > 0))
                return bad_usage("--scale needs a number > 0", val);
            job->has_scale = 1;
        } else if (!strcmp(a, "--template")) {
            job->template_name = val;
        } else if (!strcmp(a, "--templates")) {
            job->template_dir = val;
        } else if (a[0] == '-' && a[1]) {
            return bad_usage("unknown option", a);
        } else {
            takes = 0;
            if (!op->command)
                op->command = a;
            else if (!op->spec)
                op->spec = a;
            else
                return bad_usage("unexpected argument", a);
        }
        if (takes && !val)
            return bad_usage("option needs a value", a);
        i += takes;
    }
    if (!op->command || !op->spec)
        return bad_usage("need a COMMAND and a SPEC", NULL);
    return 0;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && !strcmp(s + n - k, suffix);
}

static int stdout_write(void *ctx, const void *data, size_t len)
{
    return fwrite(data, 1, len, ctx) == len ? 0 : -1;
}

static int emit(tg_writer write, const char *path, const tg_job *job, tg_diag *d)
{
    tg_out o = {stdout_write, stdout, 0};
    if (!path || !strcmp(path, "-")) {
        int rc = write(&o, job, d);
        if (fflush(stdout) || o.failed) {
            tg_diag_plain(d, "cannot write to standard output");
            return -1;
        }
        return rc;
    }
    tg_file f;
    if (tg_file_begin(&f, path, &o, d))
        return -1;
    int rc = write(&o, job, d);
    if (rc) {
        o.failed = 1; /* discard the temporary file */
        tg_file_end(&f, &o, d);
        return -1;
    }
    return tg_file_end(&f, &o, d);
}

static void pick_resolution(const options *op, const tg_surface *s, int res[2])
{
    res[0] = s->res[0];
    res[1] = s->res[1];
    if (!op->res[0])
        return;
    if (op->res[1]) {
        res[0] = op->res[0];
        res[1] = op->res[1];
        return;
    }
    long r1 = ((long)s->res[1] * op->res[0] + s->res[0] / 2) / s->res[0];
    res[0] = op->res[0];
    res[1] = (int)(r1 < 2 ? 2 : r1 > TG_MAX_RES ? TG_MAX_RES : r1);
    if (s->param[1].periodic && res[1] % 2)
        res[1]++;
}

static int run(const options *op, tg_job *job, tg_writer write, tg_diag *d)
{
    if (tg_spec_load(op->spec, op->defines, op->ndefines, &job->spec, d))
        return -1;
    if (tg_surface_build(&job->spec, &job->surf, d))
        return -1;
    pick_resolution(op, &job->surf, job->res);
    job->mesh = tg_mesh_build(&job->surf, job->res[0], job->res[1], d);
    if (!job->mesh)
        return -1;
    if (tg_mesh_topology(job->mesh, &job->topo)) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    return emit(write, op->out, job, d);
}

int main(int argc, char **argv)
{
    options op;
    tg_job job;
    tg_diag d;
    memset(&op, 0, sizeof op);
    memset(&job, 0, sizeof job);
    memset(&d, 0, sizeof d);
    job.scale = 1;
    job.template_dir = "templates";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage, stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--version")) {
            puts("toricgen " TG_VERSION);
            return 0;
        }
    }
    int rc = parse_args(argc, argv, &op, &job);
    if (rc)
        return rc;
    tg_writer write = NULL;
    int needs_out = 0;
    for (size_t i = 0; i < sizeof commands / sizeof *commands; i++)
        if (!strcmp(op.command, commands[i].name)) {
            write = commands[i].write;
            needs_out = commands[i].needs_out;
            if (!write)
                write = op.out && ends_with(op.out, ".stl") ? tg_write_stl : tg_write_obj;
        }
    if (!write)
        return bad_usage("unknown command", op.command);
    if (needs_out && !op.out)
        return bad_usage("this command needs -o FILE", op.command);
    if (!strcmp(op.command, "mesh") && !ends_with(op.out, ".obj") && !ends_with(op.out, ".stl"))
        return bad_usage("mesh writes .obj or .stl files", op.out);
    job.spec_path = op.spec;
    if (!strcmp(op.command, "mesh"))
        job.has_thickness = 0;
    rc = run(&op, &job, write, &d) ? 1 : 0;
    if (rc)
        fprintf(stderr, "%s\n", d.msg[0] ? d.msg : "toricgen: failed");
    tg_mesh_free(job.mesh);
    tg_surface_free(&job.surf);
    tg_spec_free(&job.spec);
    return rc;
}
