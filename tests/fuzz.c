/* tests/fuzz.c - the whole pipeline under a fuzzer, through the public API
 * (toricgen.h) only: spec text -> job -> mesh -> every writer into memory.
 *
 * An input is a spec, optionally preceded by one control byte >= 0x80
 * (never valid spec text, so plain .toric files are inputs as they are):
 *   bits 0-1  mesh resolution: 6x8, 4x4, 8x6, 5x7
 *   bits 2-4  the value of the -D override (table `values` below)
 *   bits 5-6  which parameter -D overrides: none, the spec's first 'param',
 *             its last one, a name the spec does not have
 * Without a control byte: resolution 6x8, no -D.
 *
 * Besides "no crash, no leak, no UB, no hang" (the sanitizers and the
 * fuzzer's limits) it checks what toricgen.h promises: every error leaves
 * one line in tg_diag, a mesh's indices are in range, its numbers finite,
 * its topology adds up (V - E + F = euler), and a writer that succeeds
 * wrote something and left its sink unfailed.  A broken promise aborts
 * with its id, "fuzz: broken promise [ID]: ..."; TG_FUZZ_SKIP=ID,ID...
 * skips known ones.
 *
 * Builds three ways:
 *   clang -DTG_LIBFUZZER -fsanitize=fuzzer,...   libFuzzer (make fuzz)
 *   afl-clang-fast ...                           AFL++, persistent mode
 *   cc ...                                       a reproducer: fuzz FILE...
 *                                                (or the input on stdin)
 * It runs from the repository root (the scene writer reads templates/). */
#ifdef __AFL_FUZZ_TESTCASE_LEN
#define _POSIX_C_SOURCE 200809L /* read(), which AFL++'s macros call */
#include <unistd.h>
#endif
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "toricgen.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { MAX_INPUT = 1 << 16 };   /* larger inputs are ignored: fast executions */

/* what the control byte selects */
typedef struct {
    int res[2];
    char define[160];           /* "NAME=VALUE", or "" for none */
} options;

/* Whether check id is listed in $TG_FUZZ_SKIP (comma-separated ids): a
 * long run skips the promises already known broken, so that it goes on
 * finding new ones; the regression replay of tests/fuzz_crashes/ skips
 * none. */
static int skipped(const char *id)
{
    static const char *list;
    static int read;
    if (!read) {
        list = getenv("TG_FUZZ_SKIP");
        read = 1;
    }
    size_t n = strlen(id);
    for (const char *p = list; p && (p = strstr(p, id)) != NULL; p += n)
        if ((p == list || p[-1] == ',') && (p[n] == 0 || p[n] == ','))
            return 1;
    return 0;
}

/* Aborts with a message when promise id of toricgen.h is broken (unless
 * skipped): the fuzzer reports it as a crash, with this line in its log. */
static void require(int cond, const char *id, const char *what, const char *detail)
{
    if (cond || skipped(id))
        return;
    fprintf(stderr, "fuzz: broken promise [%s]: %s%s%s\n", id, what, detail ? ": " : "",
            detail ? detail : "");
    abort();
}

/* A failed call left exactly one non-empty line in d. */
static void check_diag(const tg_diag *d, const char *where)
{
    require(d->set && d->msg[0], "diag-set", "an error without a message", where);
    require(!strchr(d->msg, '\n'), "diag-one-line", "an error message of more than one line", d->msg);
}

/* Finds the name of the first (last != 0: last) 'param NAME' statement of
 * the text into name; returns 0 when there is none.  A plain scan, not the
 * parser: it may pick a name in a comment, which is fine for a fuzzer. */
static int find_param(const char *text, size_t len, int last, char *name, size_t size)
{
    int found = 0;
    for (size_t i = 0; i + 6 < len; i++) {
        if (memcmp(text + i, "param ", 6) || (i > 0 && text[i - 1] != '\n'))
            continue;
        size_t a = i + 6, n = 0;
        while (a < len && text[a] == ' ')
            a++;
        while (a + n < len && n + 1 < size &&
               (text[a + n] == '_' || (text[a + n] >= 'a' && text[a + n] <= 'z') ||
                (text[a + n] >= 'A' && text[a + n] <= 'Z') ||
                (n > 0 && text[a + n] >= '0' && text[a + n] <= '9')))
            n++;
        if (n == 0)
            continue;
        memcpy(name, text + a, n);
        name[n] = 0;
        found = 1;
        if (!last)
            break;
    }
    return found;
}

/* Decodes the control byte (if any) into *opt and returns how many input
 * bytes it took (0 or 1). */
static size_t decode_options(const uint8_t *data, size_t size, options *opt)
{
    static const int res[4][2] = {{6, 8}, {4, 4}, {8, 6}, {5, 7}};
    static const char *const values[8] = {"0", "1", "-1", "2.5", "1e300", "pi/7", "(1,0,0,0)", "1/0"};
    memset(opt, 0, sizeof *opt);
    opt->res[0] = 6;
    opt->res[1] = 8;
    if (size == 0 || data[0] < 0x80)
        return 0;
    unsigned c = data[0];
    opt->res[0] = res[c & 3][0];
    opt->res[1] = res[c & 3][1];
    const char *value = values[(c >> 2) & 7];
    char name[64];
    switch ((c >> 5) & 3) {
    case 1:
    case 2:
        if (find_param((const char *)data + 1, size - 1, ((c >> 5) & 3) == 2, name, sizeof name))
            snprintf(opt->define, sizeof opt->define, "%s=%s", name, value);
        break;
    case 3:
        snprintf(opt->define, sizeof opt->define, "fuzz_no_such_param=%s", value);
        break;
    default:
        break;
    }
    return 1;
}

/* The mesh keeps the promises of toricgen.h: indices in range, finite
 * positions, unit or zero normals, uv in [0,1]^2, the requested size. */
static void check_mesh(const tg_mesh *m, const options *opt)
{
    require(m->res[0] == opt->res[0] && m->res[1] == opt->res[1], "mesh-res", "mesh resolution", NULL);
    for (uint32_t f = 0; f < 3 * m->nfaces; f++) {
        require(m->tri[f] < m->nverts, "face-index", "a face index beyond the vertices", NULL);
        require(m->tri_attr[f] < m->nattrs, "attr-index", "a face attribute index beyond the attributes",
                NULL);
    }
    for (uint32_t v = 0; v < m->nverts; v++) {
        const double *p = m->pos + 3 * v, *n = m->vnormal + 3 * v;
        require(isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]), "vertex-finite",
                "a vertex that is not finite", NULL);
        double len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        require(len == 0 || fabs(len - 1) < 1e-6, "vertex-normal", "a vertex normal neither unit nor zero",
                NULL);
    }
    for (uint32_t a = 0; a < m->nattrs; a++) {
        const double *uv = m->uv + 2 * a, *n = m->normal + 3 * a;
        require(uv[0] >= 0 && uv[0] <= 1 && uv[1] >= 0 && uv[1] <= 1, "uv-range", "uv outside [0,1]^2", NULL);
        double len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        require(fabs(len - 1) < 1e-6, "corner-normal", "a corner normal that is not unit", NULL);
    }
}

/* The topology of the job adds up: counts match the mesh, V - E + F. */
static void check_topology(const tg_mesh *m, const tg_adjacency *a, const tg_topology *t)
{
    require(t->faces == m->nfaces && t->vertices <= m->nverts, "topology-counts", "topology counts", NULL);
    require(a->nuses == 3 * m->nfaces && t->edges == a->nedges, "adjacency-counts", "adjacency counts", NULL);
    require(t->euler == (long)t->vertices - (long)t->edges + (long)t->faces, "euler", "V - E + F != euler",
            NULL);
    require(isfinite(t->area) && t->area >= 0, "area", "area not finite and >= 0", NULL);
    require(!t->closed || t->boundary_components == 0, "closed-boundary", "closed with boundary components",
            NULL);
    uint32_t *loops = NULL, *starts = NULL;
    int n = tg_boundary_loops(m, a, &loops, &starts);
    require(n < 0 || t->boundary_components < 0 || n == t->boundary_components, "boundary-loops",
            "boundary loops != boundary_components", NULL);
    free(loops);
    free(starts);
}

/* Evaluates the surface at a few domain points through the public API;
 * only checks that what is reported finite is finite. */
static void probe_surface(const tg_surface *s)
{
    const char *name;
    double lo[2], hi[2];
    int periodic;
    for (int k = 0; k < 2; k++)
        require(tg_surface_domain(s, k, &name, &lo[k], &hi[k], &periodic) == 0 && name, "domain",
                "tg_surface_domain", NULL);
    require(tg_surface_domain(s, 2, &name, &lo[0], &hi[0], &periodic) == -1, "domain",
            "tg_surface_domain(2)", NULL);
    static const double at[3] = {0, 0.37, 1};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double q[2] = {lo[0] + at[i] * (hi[0] - lo[0]), lo[1] + at[j] * (hi[1] - lo[1])};
            double p[3], pu[3], pv[3], n[3];
            tg_surface_point(s, q, p, pu, pv);
            tg_surface_normal(s, q, n);
        }
    char buf[512];
    tg_surface_describe(s, buf, sizeof buf);
    require(strlen(buf) < sizeof buf, "describe", "describe overran its buffer", NULL);
}

/* Writes one format into memory; a success must have written bytes into
 * an unfailed sink, a failure must say why. */
static void write_one(tg_job *job, tg_format format, const tg_write_options *wo)
{
    tg_membuf b = {0};
    tg_out o = {tg_membuf_write, &b, 0};
    tg_diag d = {0};
    if (tg_job_write(job, format, wo, &o, &d) == 0)
        require(!o.failed && b.len > 0 && b.data[b.len] == 0, "write", "a successful write wrote nothing",
                NULL);
    else
        check_diag(&d, "tg_job_write");
    tg_membuf_free(&b);
}

/* Every writer: STL plain and as a shell at half and twice the limit,
 * SCAD also at scale 25 with a thickness; a refusal must say why. */
static void write_all(tg_job *job)
{
    tg_write_options wo = tg_write_defaults();
    /* a coarse printable union: at its own tolerance it takes seconds
     * (tests/print.sh checks those) */
    wo.print_tolerance = 1e-2;
    wo.thickening_points = 4000;     /* the printable union's sweeps, coarse */
    write_one(job, TG_FORMAT_INFO, &wo);
    write_one(job, TG_FORMAT_OBJ, &wo);
    write_one(job, TG_FORMAT_STL, &wo);
    write_one(job, TG_FORMAT_SCAD, &wo);
    write_one(job, TG_FORMAT_POV, &wo);
    write_one(job, TG_FORMAT_SCENE, &wo);
    tg_diag d = {0};
    const tg_thickness *th = tg_job_thickness(job, &d);
    double limit = th && isfinite(th->limit) && th->limit > 0 ? th->limit : 0.1;
    wo.has_thickness = 1;
    /* the shells only: an offset solid takes seconds (tests/offset.sh
     * checks those on random specs) */
    wo.solid = TG_SOLID_SHELL;
    wo.thickness = 0.5 * limit;
    write_one(job, TG_FORMAT_STL, &wo);
    wo.thickness = 2 * limit;
    write_one(job, TG_FORMAT_STL, &wo);
    wo.scale = 25;
    wo.has_scale = 1;
    wo.thickness = 12.5 * limit;
    write_one(job, TG_FORMAT_SCAD, &wo);
}

/* One input through the pipeline; frees everything it made. */
static void run_pipeline(const uint8_t *data, size_t size)
{
    options opt;
    size_t skip = decode_options(data, size, &opt);
    tg_define def = {opt.define};
    tg_diag d = {0};
    tg_job *job = tg_job_from_text((const char *)data + skip, size - skip, "fuzz.toric", &def,
                                   opt.define[0] ? 1 : 0, &d);
    if (!job) {
        check_diag(&d, "tg_job_from_text");
        return;
    }
    probe_surface(tg_job_surface(job));
    tg_mesh_options mo = {.res = {opt.res[0], opt.res[1]}};
    if (tg_job_mesh(job, &mo, &d) != 0) {
        check_diag(&d, "tg_job_mesh");
        tg_job_free(job);
        return;
    }
    check_mesh(tg_job_get_mesh(job), &opt);
    check_topology(tg_job_get_mesh(job), tg_job_adjacency(job), tg_job_topology(job));
    write_all(job);
    require(tg_job_mesh(job, &mo, &d) == -1, "mesh-once", "a job meshed twice", NULL);
    tg_job_free(job);
}

/* The fuzzer's entry point; inputs above MAX_INPUT bytes are ignored. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size <= MAX_INPUT)
        run_pipeline(data, size);
    return 0;
}

#if !defined(TG_LIBFUZZER) && !defined(__AFL_FUZZ_TESTCASE_LEN)
/* Reads at most MAX_INPUT + 1 bytes of f into a new buffer (*len bytes). */
static uint8_t *read_input(FILE *f, size_t *len)
{
    uint8_t *buf = malloc(MAX_INPUT + 1);
    if (buf)
        *len = fread(buf, 1, MAX_INPUT + 1, f);
    return buf;
}
#endif

#if !defined(TG_LIBFUZZER) && defined(__AFL_FUZZ_TESTCASE_LEN)
__AFL_FUZZ_INIT();
#endif

#ifndef TG_LIBFUZZER
/* AFL++ (persistent mode under afl-clang-fast) or a reproducer: runs
 * every file named on the command line, or standard input. */
int main(int argc, char **argv)
{
#ifdef __AFL_FUZZ_TESTCASE_LEN
    (void)argc;
    (void)argv;
    __AFL_INIT();
    const uint8_t *afl_buf = __AFL_FUZZ_TESTCASE_BUF;
    while (__AFL_LOOP(10000))
        LLVMFuzzerTestOneInput(afl_buf, (size_t)__AFL_FUZZ_TESTCASE_LEN);
    return 0;
#else
    for (int i = argc > 1 ? 1 : 0; i < argc; i++) {
        FILE *f = i ? fopen(argv[i], "rb") : stdin;
        size_t len = 0;
        uint8_t *buf = f ? read_input(f, &len) : NULL;
        if (f && i)
            fclose(f);
        if (!buf) {
            fprintf(stderr, "fuzz: cannot read %s\n", i ? argv[i] : "standard input");
            return 2;
        }
        LLVMFuzzerTestOneInput(buf, len);
        free(buf);
        if (i)
            printf("ok %s\n", argv[i]);
    }
    return 0;
#endif
}
#endif
