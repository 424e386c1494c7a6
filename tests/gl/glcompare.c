/* glcompare NAME MAX OVER SOFTPIPE.pam LLVMPIPE.pam FIXEL.pam
 * Compares fixel's image of a GL program with each Mesa driver's (docs/gl.md section
 * 5): a pixel is over when its largest channel error exceeds MAX.  The floor is
 * softpipe against llvmpipe; where the two drivers disagree by more than MAX, fixel
 * cannot agree with both, so the program fails against a driver when more than
 * OVER + (the floor's pixels over MAX) of fixel's pixels are over.  Exit 0 pass, 1 fail, 2 unreadable input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct image {
    int w, h;
    unsigned char *rgba;
} image;

static int read_pam(const char *path, image *im)
{
    char line[128];
    int depth = 0, maxval = 0;
    size_t n;
    FILE *f = fopen(path, "rb");
    im->w = im->h = 0;
    im->rgba = NULL;
    if (!f || !fgets(line, sizeof line, f) || strcmp(line, "P7\n") != 0)
        goto bad;
    while (fgets(line, sizeof line, f) && strcmp(line, "ENDHDR\n") != 0) {
        sscanf(line, "WIDTH %d", &im->w);
        sscanf(line, "HEIGHT %d", &im->h);
        sscanf(line, "DEPTH %d", &depth);
        sscanf(line, "MAXVAL %d", &maxval);
    }
    if (im->w < 1 || im->h < 1 || im->w > 4096 || im->h > 4096 || depth != 4 || maxval != 255)
        goto bad;
    n = (size_t)im->w * (size_t)im->h * 4u;
    im->rgba = malloc(n);
    if (!im->rgba || fread(im->rgba, 1, n, f) != n)
        goto bad;
    fclose(f);
    return 1;
bad:
    fprintf(stderr, "glcompare: %s: not a readable 8-bit RGBA PAM image\n", path);
    if (f)
        fclose(f);
    free(im->rgba);
    return 0;
}

typedef struct diff {
    int max, differ, over;
} diff;

static diff compare(const image *a, const image *b, int limit)
{
    diff d = { 0, 0, 0 };
    size_t i, k;
    for (i = 0; i < (size_t)a->w * (size_t)a->h; i++) {
        int worst = 0;
        for (k = 0; k < 4; k++) {
            int e = abs((int)a->rgba[4 * i + k] - (int)b->rgba[4 * i + k]);
            worst = e > worst ? e : worst;
        }
        d.max = worst > d.max ? worst : d.max;
        d.differ += worst > 0;
        d.over += worst > limit;
    }
    return d;
}

int main(int argc, char **argv)
{
    image sp, lp, fx;
    diff floor_d, d_sp, d_lp;
    int max, over, ok;
    if (argc != 7) {
        fprintf(stderr, "usage: glcompare NAME MAX OVER SOFTPIPE.pam LLVMPIPE.pam FIXEL.pam\n");
        return 2;
    }
    max = atoi(argv[2]);
    over = atoi(argv[3]);
    if (!read_pam(argv[4], &sp) || !read_pam(argv[5], &lp) || !read_pam(argv[6], &fx))
        return 2;
    if (sp.w != fx.w || sp.h != fx.h || lp.w != fx.w || lp.h != fx.h) {
        fprintf(stderr, "glcompare: %s: image sizes differ\n", argv[1]);
        return 1;
    }
    floor_d = compare(&sp, &lp, max);
    d_sp = compare(&fx, &sp, max);
    d_lp = compare(&fx, &lp, max);
    ok = d_sp.over <= over + floor_d.over && d_lp.over <= over + floor_d.over;
    printf("%s %s: softpipe max %d, %d px > %d | llvmpipe max %d, %d px > %d (allowed %d + floor's %d px) | "
           "floor: max %d, %d px differ\n",
           ok ? "PASS" : "FAIL", argv[1], d_sp.max, d_sp.over, max, d_lp.max, d_lp.over, max, over,
           floor_d.over, floor_d.max, floor_d.differ);
    return ok ? 0 : 1;
}
