/* main.c - the toricgen command line: options (each checked against the
 * command it is given to), then one job through the library (toricgen.h)
 * and one writer, or the polygon listing. */
#define _POSIX_C_SOURCE 200809L /* sigaction, stat (emit) */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "toricgen.h"

#define TG_VERSION "0.2.0"

/* The scene templates' directory compiled in: the source tree's templates/
 * for build/toricgen, PREFIX/share/toricgen/templates for the installed
 * binary (Makefile), so that `scene` works from any working directory. */
#ifndef TG_TEMPLATE_DIR
#define TG_TEMPLATE_DIR "templates"
#endif

static const char usage[] =
    "usage: toricgen COMMAND SPEC [options]\n"
    "       toricgen polygons --max-vol2 N [-o FILE]\n"
    "\n"
    "commands:\n"
    "  info      print key: value facts about the surface and its mesh\n"
    "  mesh      write the mesh: -o FILE.obj (with uv and normals) or FILE.stl\n"
    "  scad      write an OpenSCAD library (module toric_NAME, function toric_NAME_vnf)\n"
    "  stl       write the printable solid as binary STL\n"
    "  pov       write a POV-Ray include file (#declare Toric_NAME = mesh2 {...});\n"
    "            with --thickness H also the printable solid of stl as\n"
    "            Toric_NAME_Solid (a closed mesh2 for CSG)\n"
    "  scene     write a complete POV-Ray scene\n"
    "  polygons  list the lattice polygons with Vol2 <= N up to equivalence\n"
    "\n"
    "options (each only where it changes the output):\n"
    "  -o FILE            output file (- or none: standard output, for info and polygons)\n"
    "  --tolerance E      adaptive mesh: chord error at most E times the size (default:\n"
    "                     the spec's, or 1e-4); E mm: at most E in output units\n"
    "  --res N | N0xN1    uniform grid of N segments (N keeps the spec's ratio)\n"
    "  --spacing arc|param  rows of a uniform grid by arc length (default) or evenly\n"
    "                     in the parameters\n"
    "  -D NAME=VALUE      override a 'param' of the spec\n"
    "  --thickness H      shell thickness in output units (scad, stl, pov)\n"
    "  --solid auto|shell|offset  stl, pov --thickness: the shell offset along the\n"
    "                     normals, or every point within H/2 of the surface (any\n"
    "                     surface: self-crossing, singular); auto (default): the\n"
    "                     shell where it is valid, else the offset solid; scad\n"
    "                     --solid offset: a library of that solid at H and --scale\n"
    "  --merge            offset solids (stl, pov, scad --solid offset) thicker than\n"
    "                     the thickening limit: built anyway, with cavities filled or\n"
    "                     sheets merged (refused by default)\n"
    "  --thickening       info: also the topology of the points within H/2 of the\n"
    "                     surface and the first H at which it changes (about 1 s)\n"
    "  --scale S          multiply the paper's coordinates by S (default 1)\n"
    "  --template NAME    scene template (default studio)\n"
    "  --templates DIR    directory of scene templates (default: $TORICGEN_TEMPLATES,\n"
    "                     else the installed ones, see --version)\n"
    "  --max-vol2 N       polygons: the largest Vol2 listed (1..24)\n"
    "  --stage-counts     print how often each pipeline stage ran (to stderr)\n"
    "  --help, --version\n";

enum { MAX_DEFINES = 64 };

/* Option bits, also the set of options a command takes. */
enum {
    OPT_OUT = 1 << 0, OPT_RES = 1 << 1, OPT_TOL = 1 << 2, OPT_DEFINE = 1 << 3,
    OPT_THICK = 1 << 4, OPT_SCALE = 1 << 5, OPT_TEMPLATE = 1 << 6, OPT_TEMPLATES = 1 << 7,
    OPT_VOL2 = 1 << 8, OPT_SPACING = 1 << 9, OPT_SOLID = 1 << 10, OPT_THICKENING = 1 << 11,
    OPT_MERGE = 1 << 12,
    OPT_MESHING = OPT_RES | OPT_TOL | OPT_DEFINE | OPT_SPACING,
};

typedef struct {
    const char *command, *spec, *out;
    unsigned given;             /* OPT_* seen */
    int res[2], spacing;
    double tolerance, tolerance_mm;
    int max_vol2;
    tg_define defines[MAX_DEFINES];
    int ndefines;
    int stage_counts;
} options;

static const struct {
    const char *name;
    tg_format format;
    int needs_spec, needs_out;
    unsigned takes;
} commands[] = {
    {"info", TG_FORMAT_INFO, 1, 0, OPT_OUT | OPT_MESHING | OPT_SCALE | OPT_THICKENING},
    {"mesh", TG_FORMAT_OBJ, 1, 1, OPT_OUT | OPT_MESHING | OPT_SCALE},
    {"scad", TG_FORMAT_SCAD, 1, 1, OPT_OUT | OPT_MESHING | OPT_SCALE | OPT_THICK | OPT_SOLID | OPT_MERGE},
    {"stl", TG_FORMAT_STL, 1, 1, OPT_OUT | OPT_MESHING | OPT_SCALE | OPT_THICK | OPT_SOLID | OPT_MERGE},
    {"pov", TG_FORMAT_POV, 1, 1, OPT_OUT | OPT_MESHING | OPT_SCALE | OPT_THICK | OPT_SOLID | OPT_MERGE},
    {"scene", TG_FORMAT_SCENE, 1, 1, OPT_OUT | OPT_MESHING | OPT_SCALE | OPT_TEMPLATE | OPT_TEMPLATES},
    {"polygons", TG_FORMAT_INFO, 0, 0, OPT_OUT | OPT_VOL2},
};

static int bad_usage(const char *msg, const char *arg)
{
    fprintf(stderr, "toricgen: %s%s%s\n(see toricgen --help)\n", msg, arg ? ": " : "", arg ? arg : "");
    return 2;
}

/* A finite number, the whole string (C locale: toricgen never sets one). */
static int parse_number(const char *s, double *x)
{
    char *end;
    *x = strtod(s, &end);
    return *end || end == s || !isfinite(*x) ? -1 : 0;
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

/* "E" (relative) or "E mm" / "Emm" (absolute, output units). */
static int parse_tolerance(const char *s, options *op)
{
    char buf[64];
    size_t n = strlen(s);
    int mm = n > 2 && !strcmp(s + n - 2, "mm");
    if (n >= sizeof buf)
        return -1;
    memcpy(buf, s, n + 1);
    if (mm) {
        buf[n - 2] = 0;
        while (n > 2 && buf[n - 3] == ' ')
            buf[--n - 2] = 0;
    }
    double x;
    if (parse_number(buf, &x) || !(x > 0) || (!mm && !(x >= 1e-9 && x <= 0.1)))
        return -1;
    if (mm)
        op->tolerance_mm = x;
    else
        op->tolerance = x;
    return 0;
}

/* "-D NAME=EXPR": the name without surrounding blanks, given once. */
static int add_define(options *op, const char *text)
{
    const char *eq = strchr(text, '=');
    if (!eq || op->ndefines == MAX_DEFINES)
        return bad_usage(op->ndefines == MAX_DEFINES ? "too many -D options" : "-D needs NAME=VALUE", text);
    const char *a = text, *b = eq;
    while (a < b && *a == ' ')
        a++;
    while (b > a && b[-1] == ' ')
        b--;
    if (a == b)
        return bad_usage("-D needs NAME=VALUE", text);
    for (int i = 0; i < op->ndefines; i++) {
        const char *o = op->defines[i].text, *oe = strchr(o, '=');
        while (*o == ' ')
            o++;
        while (oe > o && oe[-1] == ' ')
            oe--;
        if ((size_t)(oe - o) == (size_t)(b - a) && !memcmp(o, a, (size_t)(b - a)))
            return bad_usage("-D given twice for the same parameter", text);
    }
    op->defines[op->ndefines++].text = text;
    return 0;
}

static const char *const option_names[] = {"-o", "--res", "--tolerance", "-D", "--thickness",
                                           "--scale", "--template", "--templates", "--max-vol2",
                                           "--spacing", "--solid", "--thickening", "--merge"};

/* Records that option bit was given; -D may repeat, the others not. */
static int mark(options *op, unsigned bit)
{
    if ((op->given & bit) && bit != OPT_DEFINE) {
        int i = 0;
        while (!(bit >> i & 1))
            i++;
        return bad_usage("option given twice", option_names[i]);
    }
    op->given |= bit;
    return 0;
}

/* One option with its value; returns 0 or the exit status of a usage
 * error. */
static int take_option(options *op, tg_write_options *wo, const char *a, const char *val)
{
    if (!strcmp(a, "-o"))
        return mark(op, OPT_OUT) ? 2 : (op->out = val, 0);
    if (!strcmp(a, "--res")) {
        if (mark(op, OPT_RES))
            return 2;
        if (parse_res(val, op->res)) {
            char msg[80];
            snprintf(msg, sizeof msg, "--res needs N or N0xN1 with 2 <= N <= %d", TG_MAX_RES);
            return bad_usage(msg, val);
        }
        return 0;
    }
    if (!strcmp(a, "--spacing")) {
        if (mark(op, OPT_SPACING))
            return 2;
        if (strcmp(val, "arc") && strcmp(val, "param"))
            return bad_usage("--spacing needs arc or param", val);
        op->spacing = strcmp(val, "arc") ? TG_SPACING_PARAM : TG_SPACING_ARC;
        return 0;
    }
    if (!strcmp(a, "--tolerance"))
        return mark(op, OPT_TOL) ? 2 : parse_tolerance(val, op)
               ? bad_usage("--tolerance needs E (1e-9..0.1, relative to the size) or E mm", val) : 0;
    if (!strcmp(a, "-D"))
        return mark(op, OPT_DEFINE) ? 2 : add_define(op, val);
    if (!strcmp(a, "--thickness")) {
        if (mark(op, OPT_THICK))
            return 2;
        if (parse_number(val, &wo->thickness) || wo->thickness < 0)
            return bad_usage("--thickness needs a number >= 0", val);
        wo->has_thickness = 1;
        return 0;
    }
    if (!strcmp(a, "--solid")) {
        if (mark(op, OPT_SOLID))
            return 2;
        if (!strcmp(val, "auto") || !strcmp(val, "shell") || !strcmp(val, "offset"))
            wo->solid = !strcmp(val, "auto") ? TG_SOLID_AUTO
                        : !strcmp(val, "shell") ? TG_SOLID_SHELL : TG_SOLID_OFFSET;
        else
            return bad_usage("--solid needs auto, shell or offset", val);
        return 0;
    }
    if (!strcmp(a, "--scale")) {
        if (mark(op, OPT_SCALE))
            return 2;
        if (parse_number(val, &wo->scale) || !(wo->scale > 0))
            return bad_usage("--scale needs a finite number > 0", val);
        wo->has_scale = 1;
        return 0;
    }
    if (!strcmp(a, "--template"))
        return mark(op, OPT_TEMPLATE) ? 2 : (wo->template_name = val, 0);
    if (!strcmp(a, "--templates"))
        return mark(op, OPT_TEMPLATES) ? 2 : (wo->template_dir = val, 0);
    if (!strcmp(a, "--max-vol2")) {
        char *end;
        long n = strtol(val, &end, 10);
        if (mark(op, OPT_VOL2))
            return 2;
        if (*end || end == val || n < 1 || n > 24)
            return bad_usage("--max-vol2 needs a whole number 1..24", val);
        op->max_vol2 = (int)n;
        return 0;
    }
    return bad_usage("unknown option", a);
}

/* Returns 0, or the exit status for a usage error. */
/* --templates unless given: the environment's TORICGEN_TEMPLATES, else
 * the compiled-in directory. */
static const char *default_templates(void)
{
    const char *e = getenv("TORICGEN_TEMPLATES");
    return e && *e ? e : TG_TEMPLATE_DIR;
}

static int parse_args(int argc, char **argv, options *op, tg_write_options *wo)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--stage-counts")) {
            op->stage_counts = 1;
        } else if (!strcmp(a, "--thickening")) {
            if (mark(op, OPT_THICKENING))
                return 2;
            wo->thickening = 1;
        } else if (!strcmp(a, "--merge")) {
            if (mark(op, OPT_MERGE))
                return 2;
            wo->merge = 1;
        } else if (!strncmp(a, "-D", 2) && a[2]) {
            int rc = mark(op, OPT_DEFINE) ? 2 : add_define(op, a + 2);
            if (rc)
                return rc;
        } else if (a[0] == '-' && a[1]) {
            if (i + 1 >= argc)
                return bad_usage("option needs a value", a);
            int rc = take_option(op, wo, a, argv[++i]);
            if (rc)
                return rc;
        } else if (!op->command) {
            op->command = a;
        } else if (!op->spec) {
            op->spec = a;
        } else {
            return bad_usage("unexpected argument", a);
        }
    }
    if (!op->command)
        return bad_usage("need a COMMAND", NULL);
    return 0;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && !strcmp(s + n - k, suffix);
}

/* The first option given that the command does not take. */
static int check_applies(const options *op, unsigned takes, const char *command)
{
    unsigned extra = op->given & ~takes;
    if (!extra)
        return 0;
    int i = 0;
    while (!(extra >> i & 1))
        i++;
    char msg[160];
    snprintf(msg, sizeof msg, "%s does not apply to '%s' (it would not change the output)",
             option_names[i], command);
    return bad_usage(msg, NULL);
}

static int stdout_write(void *ctx, const void *data, size_t len)
{
    return fwrite(data, 1, len, ctx) == len ? 0 : -1;
}

/* The file emit() is writing, for on_signal; NULL otherwise. */
static tg_file *volatile live_file;
static const int caught[] = {SIGINT, SIGTERM, SIGHUP};
static struct sigaction saved[sizeof caught / sizeof *caught];

/* SIGINT, SIGTERM, SIGHUP while emit() writes a file: removes the temporary
 * (if there is one yet) and exits with 128 + the signal.  Async-signal-safe:
 * tg_file_temp_path only reads, then unlink and _exit; no stdio, no malloc. */
static void on_signal(int sig)
{
    tg_file *f = live_file;
    const char *tmp = f ? tg_file_temp_path(f) : NULL;
    if (tmp)
        unlink(tmp);
    _exit(128 + sig);
}

/* Points the caught signals at on_signal, remembering what they did; a
 * signal the caller ignores (nohup, '&' in a script) stays ignored. */
static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof caught / sizeof *caught; i++)
        sigaddset(&sa.sa_mask, caught[i]);
    for (size_t i = 0; i < sizeof caught / sizeof *caught; i++) {
        sigaction(caught[i], NULL, &saved[i]);
        if (saved[i].sa_handler != SIG_IGN)
            sigaction(caught[i], &sa, NULL);
    }
}

/* Gives the caught signals back what they did before catch_signals. */
static void restore_signals(void)
{
    for (size_t i = 0; i < sizeof caught / sizeof *caught; i++)
        sigaction(caught[i], &saved[i], NULL);
}

/* Whether -o names the spec itself: the same path, or the same file once
 * links are followed (st_dev and st_ino: a symlink, ./x/../spec or a hard
 * link all count); then records the message in d.  Standard output never
 * is. */
static int out_is_spec(const char *spec, const char *out, tg_diag *d)
{
    struct stat a, b;
    if (!out || !strcmp(out, "-"))
        return 0;
    if (strcmp(spec, out) &&
        (stat(spec, &a) || stat(out, &b) || a.st_dev != b.st_dev || a.st_ino != b.st_ino))
        return 0;
    snprintf(d->msg, sizeof d->msg, "toricgen: -o %s is the spec itself: choose another output file",
             out);
    d->set = 1;
    return 1;
}

/* What emit writes: a job's format, or the polygon listing. */
typedef struct {
    tg_job *job;
    tg_format format;
    const tg_write_options *wo;
    int max_vol2;
} product;

static int produce(const product *p, tg_out *o, tg_diag *d)
{
    if (!p->job)
        return tg_write_polygons(o, p->max_vol2, d);
    return tg_job_write(p->job, p->format, p->wo, o, d);
}

/* Writes the product to path (tg_file: never half-written, the temporary
 * removed on SIGINT, SIGTERM, SIGHUP), or to standard output for NULL or
 * "-". */
static int emit(const product *p, const char *path, tg_diag *d)
{
    tg_out o = {stdout_write, stdout, 0};
    if (!path || !strcmp(path, "-")) {
        int rc = produce(p, &o, d);
        if ((fflush(stdout) || o.failed) && !d->set) {
            snprintf(d->msg, sizeof d->msg, "cannot write to standard output");
            d->set = 1;
        }
        return d->set ? -1 : rc;
    }
    tg_file f;
    memset(&f, 0, sizeof f);        /* no temporary yet, for on_signal */
    live_file = &f;
    catch_signals();
    int rc = tg_file_begin(&f, path, &o, d) ? -1 : tg_file_end(&f, &o, produce(p, &o, d), d);
    restore_signals();
    live_file = NULL;
    return rc;
}

/* Mesh options from the command line: a uniform grid, or a tolerance
 * (relative, or in output units: divided by the scale into the paper's). */
static tg_mesh_options mesh_options(const options *op, const tg_write_options *wo,
                                    tg_format format)
{
    /* a scene draws iso-parameter lines from the uv coordinates */
    tg_mesh_options mo = {.res = {op->res[0], op->res[1]}, .tolerance = op->tolerance,
                          .uv_exact = format == TG_FORMAT_SCENE, .spacing = op->spacing};
    if (op->tolerance_mm > 0)
        mo.tolerance_abs = op->tolerance_mm / wo->scale;
    return mo;
}

static int run(const options *op, tg_format format, const tg_write_options *wo, tg_diag *d)
{
    product p = {NULL, format, wo, op->max_vol2};
    if (!op->spec)
        return emit(&p, op->out, d);
    tg_mesh_options mo = mesh_options(op, wo, format);
    if (out_is_spec(op->spec, op->out, d))
        return -1;
    p.job = tg_job_from_file(op->spec, op->defines, op->ndefines, d);
    if (p.job && tg_job_warning(p.job))
        fprintf(stderr, "%s\n", tg_job_warning(p.job));
    int rc = !p.job || tg_job_mesh(p.job, &mo, d) || emit(&p, op->out, d) ? -1 : 0;
    tg_job_free(p.job);
    return rc;
}

static void print_stage_counts(void)
{
    unsigned long n[TG_STAGE_COUNT];
    tg_stage_counts(n);
    fputs("stages:", stderr);
    for (int s = 0; s < TG_STAGE_COUNT; s++)
        fprintf(stderr, " %s %lu", tg_stage_name((tg_stage)s), n[s]);
    fputs("\n", stderr);
}

/* The command's checks: its arguments, the options it takes, -o. */
static int check_command(options *op, tg_write_options *wo, tg_format *format)
{
    size_t i = 0, n = sizeof commands / sizeof *commands;
    while (i < n && strcmp(op->command, commands[i].name))
        i++;
    if (i == n)
        return bad_usage("unknown command", op->command);
    if (commands[i].needs_spec && !op->spec)
        return bad_usage("this command needs a SPEC", op->command);
    if (!commands[i].needs_spec && op->spec)
        return bad_usage("unexpected argument", op->spec);
    if (!commands[i].needs_spec && !(op->given & OPT_VOL2))
        return bad_usage("polygons needs --max-vol2 N", NULL);
    int rc = check_applies(op, commands[i].takes, op->command);
    if (rc)
        return rc;
    if ((op->given & OPT_RES) && (op->given & OPT_TOL))
        return bad_usage("--res (a uniform grid) and --tolerance (an adaptive mesh) exclude each other", NULL);
    if ((op->given & OPT_SPACING) && !(op->given & OPT_RES))
        return bad_usage("--spacing places the rows of a uniform grid: it needs --res", NULL);
    if (commands[i].needs_out && !op->out)
        return bad_usage("this command needs -o FILE", op->command);
    *format = commands[i].format;
    if (!strcmp(op->command, "mesh")) {
        if (!ends_with(op->out, ".obj") && !ends_with(op->out, ".stl"))
            return bad_usage("mesh writes .obj or .stl files", op->out);
        if (ends_with(op->out, ".stl"))
            *format = TG_FORMAT_STL_MESH;
    }
    wo->spec_path = op->spec;
    return 0;
}

int main(int argc, char **argv)
{
    options op;
    tg_write_options wo = tg_write_defaults();
    wo.template_dir = default_templates();
    tg_diag d;
    tg_format format = TG_FORMAT_INFO;
    memset(&op, 0, sizeof op);
    memset(&d, 0, sizeof d);
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage, stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--version")) {
            puts("toricgen " TG_VERSION "\ntemplates: " TG_TEMPLATE_DIR);
            return 0;
        }
    }
    int rc = parse_args(argc, argv, &op, &wo);
    if (!rc)
        rc = check_command(&op, &wo, &format);
    if (rc)
        return rc;
    rc = run(&op, format, &wo, &d) ? 1 : 0;
    if (rc)
        fprintf(stderr, "%s\n", d.msg[0] ? d.msg : "toricgen: failed");
    if (op.stage_counts)
        print_stage_counts();
    return rc;
}
