/* bench_write.c - the writers alone: OBJ, OpenSCAD library and POV-Ray
 * include of one mesh, written to a sink that only counts its bytes, so
 * that neither meshing nor the kernel's file writes are in the time.
 *
 *   build/bench_write SPEC [RES|TOL] [REPEATS] [WRITER]
 *
 * RES is a grid ("1024", "2048x2046"), TOL an adaptive tolerance ("1e-5");
 * WRITER, a word of a writer's name ("OBJ", "POV-Ray", "OpenSCAD"), times
 * that one alone (and the peer), for profiles.
 * Every part a writer needs besides writing (the shell, the thickness
 * limits, the coarse level of detail) is built by a first, untimed write;
 * the timed writes then only write.  The peer, measured in the same run on
 * the same numbers: the OBJ written with snprintf("%.17g") for every
 * number and snprintf("%u") for every index, the way a plain C writer
 * would do it.  Times are process CPU times, the best of REPEATS (default
 * 3); printed only, never judged.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "toricgen.h"

/* The sink: counts bytes and folds them into a checksum, so the writes
 * cannot be optimised away and two runs can be told apart. */
typedef struct {
    size_t bytes;
    uint64_t sum;
} counter;

static int count_write(void *ctx, const void *data, size_t len)
{
    counter *c = ctx;
    const unsigned char *p = data;
    c->bytes += len;
    if (len)
        c->sum = c->sum * 31 + p[0] + p[len - 1];
    return 0;
}

static double cpu_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The peer: OBJ with snprintf, through one 64 KiB buffer like ours. */
typedef struct {
    tg_out *o;
    size_t n;
    char b[1 << 16];
} peer_buf;

static void peer_room(peer_buf *b, size_t need)
{
    if (b->n + need > sizeof b->b) {
        b->o->write(b->o->ctx, b->b, b->n);
        b->n = 0;
    }
}

static void peer_vec(peer_buf *b, const char *tag, const double *x, int n)
{
    peer_room(b, 4 + 25 * 3);
    b->n += (size_t)snprintf(b->b + b->n, 8, "%s", tag);
    for (int i = 0; i < n; i++)
        b->n += (size_t)snprintf(b->b + b->n, 26, " %.17g", x[i]);
    b->b[b->n++] = '\n';
}

static int peer_obj(tg_out *o, const tg_mesh *m)
{
    peer_buf *b = malloc(sizeof *b);
    if (!b)
        return -1;
    b->o = o;
    b->n = 0;
    for (uint32_t v = 0; v < m->nverts; v++)
        peer_vec(b, "v", m->pos + 3 * (size_t)v, 3);
    for (uint32_t a = 0; a < m->nattrs; a++)
        peer_vec(b, "vt", m->uv + 2 * (size_t)a, 2);
    for (uint32_t a = 0; a < m->nattrs; a++)
        peer_vec(b, "vn", m->normal + 3 * (size_t)a, 3);
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const uint32_t *v = m->tri + 3 * (size_t)f, *t = m->tri_attr + 3 * (size_t)f;
        peer_room(b, 2 + 3 * 36 + 1);
        b->n += (size_t)snprintf(b->b + b->n, 112, "f %u/%u/%u %u/%u/%u %u/%u/%u\n",
                                 v[0] + 1, t[0] + 1, t[0] + 1, v[1] + 1, t[1] + 1,
                                 t[1] + 1, v[2] + 1, t[2] + 1, t[2] + 1);
    }
    if (b->n)
        o->write(o->ctx, b->b, b->n);
    free(b);
    return 0;
}

typedef struct {
    const char *name;
    int format;             /* a tg_format, or -1 for the peer */
} writer;

/* Best CPU time of `repeats` writes of w; *bytes gets the output's size. */
static double time_writer(tg_job *job, const writer *w, int repeats, size_t *bytes)
{
    tg_write_options wo = tg_write_defaults();
    double best = -1;
    for (int r = 0; r <= repeats; r++) { /* r = 0: the untimed first write */
        counter c = {0, 0};
        tg_out o = {count_write, &c, 0};
        tg_diag d = {0};
        double t0 = cpu_seconds();
        int rc = w->format < 0 ? peer_obj(&o, tg_job_get_mesh(job))
                               : tg_job_write(job, (tg_format)w->format, &wo, &o, &d);
        double t = cpu_seconds() - t0;
        if (rc != 0) {
            fprintf(stderr, "bench_write: %s: %s\n", w->name, d.set ? d.msg : "failed");
            return -1;
        }
        *bytes = c.bytes;
        if (r > 0 && (best < 0 || t < best))
            best = t;
    }
    return best;
}

static int parse_mesh_options(const char *arg, tg_mesh_options *mo)
{
    if (!arg)
        return 0;
    if (strchr(arg, '.') || strchr(arg, 'e')) {
        mo->tolerance = strtod(arg, NULL);
        return mo->tolerance > 0 ? 0 : -1;
    }
    char *end;
    mo->res[0] = (int)strtol(arg, &end, 10);
    if (*end == 'x')
        mo->res[1] = (int)strtol(end + 1, &end, 10);
    return *end || mo->res[0] <= 0 ? -1 : 0;
}

int main(int argc, char **argv)
{
    tg_mesh_options mo = {.res = {0, 0}};
    if (argc < 2 || argc > 5 || parse_mesh_options(argc > 2 ? argv[2] : NULL, &mo) != 0) {
        fprintf(stderr, "usage: bench_write SPEC [RES|TOL] [REPEATS] [WRITER]\n");
        return 2;
    }
    int repeats = argc > 3 ? atoi(argv[3]) : 3;
    if (repeats < 1)
        repeats = 1;
    tg_diag d = {0};
    tg_job *job = tg_job_from_file(argv[1], NULL, 0, &d);
    if (!job || tg_job_mesh(job, &mo, &d) != 0) {
        fprintf(stderr, "%s\n", d.msg);
        tg_job_free(job);
        return 1;
    }
    const tg_mesh *m = tg_job_get_mesh(job);
    printf("%s %s: %u vertices, %u attributes, %u triangles\n", tg_surface_name(tg_job_surface(job)),
           argc > 2 ? argv[2] : "(default)", m->nverts, m->nattrs, m->nfaces);
    printf("%-28s %9s %9s %12s %9s %11s\n", "writer", "cpu_s", "MB", "vertices/s", "MB/s",
           "vs_peer");
    static const writer ws[] = {
        {"peer: OBJ by snprintf", -1},
        {"OBJ", TG_FORMAT_OBJ},
        {"POV-Ray mesh2", TG_FORMAT_POV},
        {"OpenSCAD library", TG_FORMAT_SCAD},
        {"binary STL (mesh)", TG_FORMAT_STL_MESH},
    };
    double peer = 0;
    int rc = 0;
    const char *only = argc > 4 ? argv[4] : NULL;
    for (size_t i = 0; i < sizeof ws / sizeof ws[0]; i++) {
        if (i > 0 && only && !strstr(ws[i].name, only))
            continue;
        size_t bytes = 0;
        double t = time_writer(job, &ws[i], repeats, &bytes);
        if (t < 0) {
            rc = 1;
            continue;
        }
        if (i == 0)
            peer = t;
        char ratio[32] = "-";
        if (i > 0 && t > 0)
            snprintf(ratio, sizeof ratio, "%.2fx", peer / t);
        printf("%-28s %9.3f %9.1f %12.3g %9.0f %11s\n", ws[i].name, t, (double)bytes / 1e6,
               t > 0 ? m->nverts / t : 0, t > 0 ? (double)bytes / 1e6 / t : 0, ratio);
    }
    printf("(vs_peer: how many times faster than the peer writes its OBJ)\n");
    tg_job_free(job);
    return rc;
}
