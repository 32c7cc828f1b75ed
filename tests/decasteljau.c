/* decasteljau.c - an independent check of the standard-structure patches:
 * every vertex of an OBJ mesh written by "toricgen mesh" must be the
 * de Casteljau point at its domain coordinates.
 *
 *   decasteljau [--tol X] triangle|quad FILE.obj
 *
 * The control points are hard-coded here, copied from scenes/bezier_triangle
 * .toric (the cubic Bezier triangle over Delta_3) and scenes/bezier_quad.toric
 * (the rational tensor-product patch over box_{3,2}); change them together.
 * They are homogeneous (w, x, y, z), and the evaluation is the rational
 * de Casteljau algorithm on these 4-vectors, followed by the division by w.
 * Nothing of the generator (gen/) is used.
 *
 * Domain coordinates: the OBJ "vt" of a face corner is the uv in [0,1]^2 over
 * the bounding box of the polygon, i.e. the lattice point (x, y) =
 * (xmin + u (xmax - xmin), ymin + v (ymax - ymin)).
 *   - Delta_3 (facet forms x, y, 3-x-y): the toric basis is the degree-3
 *     Bernstein basis in the barycentric coordinates (x/3, y/3, (3-x-y)/3)
 *     = (u, v, 1-u-v); control point (i, j) goes with u^i v^j w^(3-i-j).
 *   - box_{3,2} (forms x, y, 3-x, 2-y): B_i^3(x/3) B_j^2(y/2) = B_i^3(u) B_j^2(v).
 * Each corner's vertex is compared with the de Casteljau point at that
 * corner's uv; the error is the Euclidean distance divided by the size of
 * the control net (max |coordinate| of the affine control points).  The
 * program also checks that every uv lies in the domain and that the patch
 * corners (the corner control points) occur as vertices.  Exit 0 iff the
 * largest error is <= tol (1e-13).
 *
 * Build: cc -std=c11 -O2 -Wall -Wextra -Werror -o decasteljau
 *        tests/decasteljau.c -lm */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    double c[4];        /* w, x, y, z */
} hpt;

static hpt hp(double w, double x, double y, double z)
{
    hpt p = {{w, x, y, z}};
    return p;
}

static hpt lerp3(double a, hpt p, double b, hpt q, double c, hpt r)
{
    hpt s;
    for (int k = 0; k < 4; k++)
        s.c[k] = a * p.c[k] + b * q.c[k] + c * r.c[k];
    return s;
}

static hpt lerp2(double a, hpt p, double b, hpt q)
{
    hpt s;
    for (int k = 0; k < 4; k++)
        s.c[k] = a * p.c[k] + b * q.c[k];
    return s;
}

/* ---- scenes/bezier_triangle.toric: T[i][j] at lattice point (i, j) ------ */

static hpt T[4][4];

static void init_triangle(void)
{
    double s = sqrt(3.0) / 2;
    T[0][0] = hp(1, 0, 0, 0);
    T[1][0] = hp(1, 1, 0, 0.6);
    T[2][0] = hp(1, 2, 0, 0.6);
    T[3][0] = hp(1, 3, 0, 0);
    T[0][1] = hp(1, 0.5, s, -0.3);
    T[1][1] = hp(1, 1.5, s, 1.5);
    T[2][1] = hp(1, 2.5, s, 0.4);
    T[0][2] = hp(1, 1, 2 * s, -0.3);
    T[1][2] = hp(1, 2, 2 * s, 0.4);
    T[0][3] = hp(1, 1.5, 3 * s, 0);
}

/* Degree-3 triangular de Casteljau at barycentric (u, v, w): level r keeps
 * the points with i + j <= 3 - r. */
static hpt eval_triangle(double u, double v)
{
    double w = 1 - u - v;
    hpt b[4][4];
    memcpy(b, T, sizeof b);
    for (int r = 1; r <= 3; r++)
        for (int i = 0; i + r <= 3; i++)
            for (int j = 0; i + j + r <= 3; j++)
                b[i][j] = lerp3(u, b[i + 1][j], v, b[i][j + 1], w, b[i][j]);
    return b[0][0];
}

/* ---- scenes/bezier_quad.toric: Q[i][j] at lattice point (i, j) ---------- */

static hpt Q[4][3];

static void init_quad(void)
{
    Q[0][0] = hp(1, 0, 0, 0);
    Q[1][0] = hp(1, 1, 0, 0.5);
    Q[2][0] = hp(1, 2, 0, -0.5);
    Q[3][0] = hp(1, 3, 0, 0);
    Q[0][1] = hp(1, 0, 1, 0.3);
    Q[1][1] = hp(2, 2, 2, 2);       /* 2*(E0 + E1 + E2 + E3) */
    Q[2][1] = hp(2, 4, 2, 2);       /* 2*(E0 + 2E1 + E2 + E3) */
    Q[3][1] = hp(1, 3, 1, 0.3);
    Q[0][2] = hp(0.5, 0, 1, 0);     /* 0.5*(E0 + 2E2) */
    Q[1][2] = hp(1, 1, 2, -0.5);
    Q[2][2] = hp(1, 2, 2, 0.5);
    Q[3][2] = hp(0.5, 1.5, 1, 0);   /* 0.5*(E0 + 3E1 + 2E2) */
}

/* Tensor-product de Casteljau: degree 3 in u along each row j, then
 * degree 2 in v. */
static hpt eval_quad(double u, double v)
{
    hpt col[3];
    for (int j = 0; j < 3; j++) {
        hpt b[4];
        for (int i = 0; i < 4; i++)
            b[i] = Q[i][j];
        for (int r = 1; r <= 3; r++)
            for (int i = 0; i + r <= 3; i++)
                b[i] = lerp2(1 - u, b[i], u, b[i + 1]);
        col[j] = b[0];
    }
    for (int r = 1; r <= 2; r++)
        for (int j = 0; j + r <= 2; j++)
            col[j] = lerp2(1 - v, col[j], v, col[j + 1]);
    return col[0];
}

/* ---- OBJ ---------------------------------------------------------------- */

static double *V, *VT;
static size_t nv, nvt, capv, capvt;

static void push(double **a, size_t *n, size_t *cap, const double *x, int k)
{
    if ((*n + 1) * k > *cap) {
        size_t c = *cap ? 2 * *cap : 3072;
        double *q = realloc(*a, c * sizeof(double));
        if (!q) {
            fprintf(stderr, "decasteljau: out of memory\n");
            exit(2);
        }
        *a = q;
        *cap = c;
    }
    memcpy(*a + *n * k, x, k * sizeof(double));
    (*n)++;
}

static long index_of(const char *s, size_t n)
{
    long i = strtol(s, NULL, 10);
    if (i > 0 && (size_t)i <= n)
        return i - 1;
    if (i < 0 && (size_t)(-i) <= n)
        return (long)n + i;
    return -1;
}

static void usage(void)
{
    fprintf(stderr, "usage: decasteljau [--tol X] triangle|quad FILE.obj\n");
    exit(2);
}

int main(int argc, char **argv)
{
    double tol = 1e-13;
    const char *kind = NULL, *file = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--tol") == 0 && i + 1 < argc) {
            char *end;
            tol = strtod(argv[++i], &end);
            if (*end || !(tol > 0))
                usage();
        } else if (!kind) {
            kind = argv[i];
        } else if (!file) {
            file = argv[i];
        } else {
            usage();
        }
    }
    if (!kind || !file)
        usage();
    int tri = strcmp(kind, "triangle") == 0;
    if (!tri && strcmp(kind, "quad") != 0)
        usage();
    init_triangle();
    init_quad();

    /* size of the control net and the patch corners */
    double size = 0;
    hpt corner[4];
    int ncorner;
    if (tri) {
        corner[0] = T[0][0], corner[1] = T[3][0], corner[2] = T[0][3];
        ncorner = 3;
    } else {
        corner[0] = Q[0][0], corner[1] = Q[3][0], corner[2] = Q[3][2];
        corner[3] = Q[0][2];
        ncorner = 4;
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            const hpt *p = tri ? (i + j <= 3 ? &T[i][j] : NULL)
                               : (j <= 2 ? &Q[i][j] : NULL);
            if (!p)
                continue;
            for (int k = 1; k < 4; k++)
                size = fmax(size, fabs(p->c[k] / p->c[0]));
        }

    FILE *f = fopen(file, "r");
    if (!f) {
        perror(file);
        return 2;
    }
    char line[4096];
    double worst = 0, worst_uv[2] = {0, 0};
    long ncorners = 0, outside = 0, missing_vt = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == 'v' && line[1] == ' ') {
            double x[3];
            if (sscanf(line + 2, "%lf %lf %lf", &x[0], &x[1], &x[2]) != 3) {
                fprintf(stderr, "%s: bad v line\n", file);
                return 2;
            }
            push(&V, &nv, &capv, x, 3);
        } else if (line[0] == 'v' && line[1] == 't' && line[2] == ' ') {
            double x[2];
            if (sscanf(line + 3, "%lf %lf", &x[0], &x[1]) != 2) {
                fprintf(stderr, "%s: bad vt line\n", file);
                return 2;
            }
            push(&VT, &nvt, &capvt, x, 2);
        } else if (line[0] == 'f' && line[1] == ' ') {
            char *s = line + 2, *tok;
            while ((tok = strtok(s, " \t\r\n")) != NULL) {
                s = NULL;
                long iv = index_of(tok, nv), it = -1;
                char *slash = strchr(tok, '/');
                if (slash && slash[1] != '/')
                    it = index_of(slash + 1, nvt);
                if (iv < 0) {
                    fprintf(stderr, "%s: bad face index %s\n", file, tok);
                    return 2;
                }
                ncorners++;
                if (it < 0) {
                    missing_vt++;
                    continue;
                }
                double u = VT[2 * it], v = VT[2 * it + 1];
                if (u < -1e-15 || v < -1e-15 || u > 1 + 1e-15 ||
                    v > 1 + 1e-15 || (tri && u + v > 1 + 1e-14))
                    outside++;
                hpt X = tri ? eval_triangle(u, v) : eval_quad(u, v);
                const double *p = V + 3 * iv;
                double e = 0;
                for (int k = 0; k < 3; k++) {
                    double d = p[k] - X.c[k + 1] / X.c[0];
                    e += d * d;
                }
                e = sqrt(e) / size;
                if (!(e <= worst)) {   /* also catches NaN */
                    worst = e;
                    worst_uv[0] = u;
                    worst_uv[1] = v;
                }
            }
        }
    }
    fclose(f);

    int found = 0;
    for (int c = 0; c < ncorner; c++) {
        double best = INFINITY;
        for (size_t i = 0; i < nv; i++) {
            double e = 0;
            for (int k = 0; k < 3; k++) {
                double d = V[3 * i + k] - corner[c].c[k + 1] / corner[c].c[0];
                e += d * d;
            }
            best = fmin(best, sqrt(e) / size);
        }
        found += best <= tol;
    }

    int ok = ncorners > 0 && missing_vt == 0 && outside == 0 &&
             worst <= tol && found == ncorner;
    printf("vertices: %zu, face corners: %ld\n", nv, ncorners);
    printf("max distance to de Casteljau / net size: %.3e (at uv %.17g %.17g)\n",
           worst, worst_uv[0], worst_uv[1]);
    if (missing_vt)
        printf("corners without vt: %ld\n", missing_vt);
    if (outside)
        printf("corners with uv outside the domain: %ld\n", outside);
    printf("patch corners found as vertices: %d of %d\n", found, ncorner);
    printf("%s: %s patch (tol %.1e)\n", ok ? "ok" : "FAIL",
           tri ? "Bezier triangle" : "tensor-product", tol);
    free(V);
    free(VT);
    return ok ? 0 : 1;
}
