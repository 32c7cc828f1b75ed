/* imgcmp.c - compares two renders of the same scene, pixel by pixel.
 *
 *   imgcmp [-t TOL] [-p SHARE] [-s AGREE] [-b R,G,B] [-k BGTOL] [-d DIFF.png]
 *          [-q] A.png B.png
 *
 * Both images must have the same size.  For every pixel the error is the
 * largest of the three channel differences (0..255, 8-bit sRGB as written).
 * Reported:
 *   off         share of pixels whose error exceeds TOL (default 32)
 *   mean, max   mean and largest pixel error
 *   silhouette  agreement of the object masks, |A and B| / |A or B| (1 when
 *               both are empty); a pixel belongs to the object when it
 *               differs from the background colour by more than BGTOL
 *               (default 8) in some channel.  The background is -b, or the
 *               top-left pixel of A.
 * Exit status 0 when off <= SHARE (default 0.005) and silhouette >= AGREE
 * (default 0.995), 1 when not, 2 on bad usage or unreadable files.
 * -d writes a picture of the differences: red is the pixel error (full red
 * above TOL), blue where only A shows the object, green where only B does.
 * It does not align, scale or blur the images: same camera, same pixels. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rgbpng.h"

typedef tg_rgb image;
static const unsigned char black[3] = {0, 0, 0};

typedef struct {
    double tol, max_off, min_sil;
    int bg[3], have_bg, bgtol, quiet;
    const char *diff_path;
} options;

typedef struct {
    unsigned long n, off, in_a, in_b, in_both, in_either;
    double sum_err;
    int max_err;
} stats;

static int is_object(const unsigned char *p, const options *opt)
{
    for (int c = 0; c < 3; c++) {
        int d = p[c] - opt->bg[c];
        if (d > opt->bgtol || -d > opt->bgtol)
            return 1;
    }
    return 0;
}

static int pixel_error(const unsigned char *a, const unsigned char *b)
{
    int e = 0;
    for (int c = 0; c < 3; c++) {
        int d = a[c] > b[c] ? a[c] - b[c] : b[c] - a[c];
        if (d > e)
            e = d;
    }
    return e;
}

/* Fills s; writes the difference picture into diff (may be NULL). */
static void compare(const image *a, const image *b, const options *opt,
                    stats *s, unsigned char *diff)
{
    memset(s, 0, sizeof *s);
    s->n = (unsigned long)a->w * a->h;
    for (unsigned long i = 0; i < s->n; i++) {
        const unsigned char *pa = a->rgb + 3 * i, *pb = b->rgb + 3 * i;
        int e = pixel_error(pa, pb);
        int oa = is_object(pa, opt), ob = is_object(pb, opt);
        s->sum_err += e;
        if (e > s->max_err)
            s->max_err = e;
        s->off += e > opt->tol;
        s->in_a += oa;
        s->in_b += ob;
        s->in_both += oa && ob;
        s->in_either += oa || ob;
        if (diff) {
            unsigned char *q = diff + 3 * i;
            q[0] = (unsigned char)(e > opt->tol ? 255 : 2 * e);
            q[1] = ob && !oa ? 255 : 0;
            q[2] = oa && !ob ? 255 : 0;
        }
    }
}

static void usage(void)
{
    fprintf(stderr,
            "usage: imgcmp [-t TOL] [-p SHARE] [-s AGREE] [-b R,G,B] [-k BGTOL]\n"
            "              [-d DIFF.png] [-q] A.png B.png\n");
    exit(2);
}

static double num_arg(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end)
        usage();
    return v;
}

static int parse_options(int argc, char **argv, options *opt)
{
    int i = 1;
    opt->tol = 32;
    opt->max_off = 0.005;
    opt->min_sil = 0.995;
    opt->bgtol = 8;
    for (; i < argc && argv[i][0] == '-' && argv[i][1]; i++) {
        const char *f = argv[i];
        if (!strcmp(f, "-q")) {
            opt->quiet = 1;
            continue;
        }
        if (i + 1 >= argc || f[2])
            usage();
        const char *v = argv[++i];
        switch (f[1]) {
        case 't': opt->tol = num_arg(v); break;
        case 'p': opt->max_off = num_arg(v); break;
        case 's': opt->min_sil = num_arg(v); break;
        case 'k': opt->bgtol = (int)num_arg(v); break;
        case 'd': opt->diff_path = v; break;
        case 'b':
            if (sscanf(v, "%d,%d,%d", &opt->bg[0], &opt->bg[1], &opt->bg[2]) != 3)
                usage();
            opt->have_bg = 1;
            break;
        default: usage();
        }
    }
    if (argc - i != 2)
        usage();
    return i;
}

/* Loads, compares, reports.  Returns the exit status; a and b are freed by
 * the caller. */
static int run(const char *pa, const char *pb, options *opt, image *a, image *b)
{
    if (tg_rgb_load("imgcmp", pa, black, a) || tg_rgb_load("imgcmp", pb, black, b))
        return 2;
    if (a->w != b->w || a->h != b->h) {
        fprintf(stderr, "imgcmp: sizes differ: %ux%u and %ux%u\n", a->w, a->h,
                b->w, b->h);
        return 2;
    }
    if (!opt->have_bg)
        for (int c = 0; c < 3; c++)
            opt->bg[c] = a->rgb[c];
    image diff = {a->w, a->h, NULL};
    if (opt->diff_path && !(diff.rgb = malloc((size_t)a->w * a->h * 3))) {
        fprintf(stderr, "imgcmp: out of memory\n");
        return 2;
    }
    stats s;
    compare(a, b, opt, &s, diff.rgb);
    int bad_diff = diff.rgb && tg_rgb_save("imgcmp", opt->diff_path, &diff);
    free(diff.rgb);
    if (bad_diff)
        return 2;
    double off = (double)s.off / (double)s.n;
    double sil = s.in_either ? (double)s.in_both / (double)s.in_either : 1.0;
    int ok = off <= opt->max_off && sil >= opt->min_sil;
    if (!opt->quiet)
        printf("%ux%u off %.5f (%lu px > %g) mean %.3f max %d silhouette %.5f "
               "(object %lu / %lu px, A only %lu, B only %lu) %s\n",
               a->w, a->h, off, s.off, opt->tol, s.sum_err / (double)s.n,
               s.max_err, sil, s.in_a, s.in_b, s.in_a - s.in_both,
               s.in_b - s.in_both, ok ? "ok" : "FAIL");
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    options opt;
    memset(&opt, 0, sizeof opt);
    int first = parse_options(argc, argv, &opt);
    image a = {0, 0, NULL}, b = {0, 0, NULL};
    int rc = run(argv[first], argv[first + 1], &opt, &a, &b);
    free(a.rgb);
    free(b.rgb);
    return rc;
}
