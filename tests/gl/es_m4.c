/* An OpenGL ES 1.1 Common-Lite program (fixed-point entry points only) for
 * microcontrollers: a lit, textured, fogged torus mesh from GL_FIXED and GL_BYTE
 * (normals) arrays over a blended floor of GL_SHORT positions in a buffer object, rendered into a 160 x 120 RGB565 buffer with 16-bit
 * depth from static memory (no malloc: the GL context and its pool are static).
 * Prints "es color HASH read HASH" (FNV-1a of the colour buffer and of glReadPixels'
 * RGBA), which must be the same on the host and on Cortex-M4 under qemu (gl/gl.mk). */
#include <stdint.h>
#include <GL/gl.h>
#include <GL/fxgl.h>
#include "fxp_hash.h"

#ifdef ES_HOST
#include <stdio.h>
static void out(const char *s) { fputs(s, stdout); }
#else
#include "semihost.h"
static void out(const char *s) { sh_puts(s); }
#endif

#define W 160
#define H 120
#define RINGS 16
#define SIDES 8
#define ONE 65536

static fxgl_context gl;
static uint64_t pool[2048];                 /* 16 KB: the texture and the floor's buffer */
static uint16_t color[W * H], depth[W * H];
static uint8_t readback[W * H * 4];
static GLfixed positions[RINGS * SIDES * 3];
static GLbyte normals[RINGS * SIDES * 3];
static GLfixed texcoords[RINGS * SIDES * 2];
static GLubyte indices[RINGS * SIDES * 6];
static uint16_t texels[32 * 32];

/* cos and sin of k / n of a turn in S15.16, from a 16-entry quarter table (exact
 * integers, so host and target agree bit for bit) */
static const int32_t quarter[17] = { 65536, 65220, 64277, 62714, 60547, 57798, 54491, 50660,
                                     46341, 41576, 36410, 30893, 25080, 19024, 12785, 6424, 0 };
static int32_t cos64(int32_t k)
{
    k &= 63;
    if (k <= 16) return quarter[k];
    if (k <= 32) return -quarter[32 - k];
    if (k <= 48) return -quarter[k - 32];
    return quarter[64 - k];
}
static int32_t sin64(int32_t k) { return cos64(k - 16); }

static void build(void)
{
    int32_t i, j, n = 0;
    for (i = 0; i < RINGS; i++)
        for (j = 0; j < SIDES; j++) {
            int32_t v = i * SIDES + j, cs = cos64(i * 4), ss = sin64(i * 4), ct = cos64(j * 8), st = sin64(j * 8);
            int32_t ring = ONE + (int32_t)(((int64_t)ct * 24576) >> 16);   /* 1 + 0.375 cos t */
            positions[3 * v] = (GLfixed)(((int64_t)ring * cs) >> 16);
            positions[3 * v + 1] = (GLfixed)(((int64_t)ring * ss) >> 16);
            positions[3 * v + 2] = (GLfixed)(((int64_t)st * 24576) >> 16);
            normals[3 * v] = (GLbyte)((((int64_t)ct * cs) >> 16) * 127 / ONE);
            normals[3 * v + 1] = (GLbyte)((((int64_t)ct * ss) >> 16) * 127 / ONE);
            normals[3 * v + 2] = (GLbyte)(st * 127 / ONE);
            texcoords[2 * v] = i * ONE / 4;
            texcoords[2 * v + 1] = j * ONE / 4;
        }
    for (i = 0; i < RINGS; i++)
        for (j = 0; j < SIDES; j++) {
            GLubyte a = (GLubyte)(i * SIDES + j), b = (GLubyte)(((i + 1) % RINGS) * SIDES + j);
            GLubyte c = (GLubyte)(((i + 1) % RINGS) * SIDES + (j + 1) % SIDES);
            GLubyte d = (GLubyte)(i * SIDES + (j + 1) % SIDES);
            indices[n++] = a; indices[n++] = b; indices[n++] = c;
            indices[n++] = a; indices[n++] = c; indices[n++] = d;
        }
    for (i = 0; i < 32 * 32; i++)
        texels[i] = (uint16_t)((((i % 32) / 4 + (i / 32) / 4) & 1) ? 0xFFE0u : 0x07FFu);
}

static void draw(void)
{
    static const GLfixed light_pos[4] = { ONE / 2, ONE, ONE, 0 }, white[4] = { ONE, ONE, ONE, ONE };
    static const GLfixed spec[4] = { ONE * 3 / 4, ONE * 3 / 4, ONE * 3 / 4, ONE };
    static const GLfixed fog_color[4] = { ONE / 4, ONE / 4, ONE / 2, ONE };
    static const GLshort floor_xyz[12] = { -3, -1, 2, 3, -1, 2, 3, -1, -8, -3, -1, -8 };
    static const GLubyte floor_rgba[16] = { 255, 128, 64, 160, 64, 255, 128, 160,
                                            128, 64, 255, 160, 255, 255, 255, 160 };
    GLuint tex, floor_buffer;
    glClearColorx(ONE / 4, ONE / 4, ONE / 2, ONE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustumx(-ONE * 2 / 3, ONE * 2 / 3, -ONE / 2, ONE / 2, ONE, 20 * ONE);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatex(0, 0, -5 * ONE);

    glEnable(GL_FOG);
    glFogx(GL_FOG_MODE, GL_LINEAR);
    glFogx(GL_FOG_START, 4 * ONE);
    glFogx(GL_FOG_END, 12 * ONE);
    glFogxv(GL_FOG_COLOR, fog_color);

    /* the floor: blended vertex colours from a buffer object */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glGenBuffers(1, &floor_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, floor_buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof floor_xyz + sizeof floor_rgba, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof floor_xyz, floor_xyz);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof floor_xyz, sizeof floor_rgba, floor_rgba);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_SHORT, 0, (const GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)sizeof floor_xyz);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_BLEND);

    /* the torus: lit, textured (RGB565 checkerboard, MODULATE) */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, texels);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightxv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialxv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialxv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, 20 * ONE);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FIXED, 0, positions);
    glNormalPointer(GL_BYTE, 0, normals);
    glTexCoordPointer(2, GL_FIXED, 0, texcoords);
    glRotatex(50 * ONE, ONE, ONE / 4, 0);
    glDrawElements(GL_TRIANGLES, RINGS * SIDES * 6, GL_UNSIGNED_BYTE, indices);
    glFinish();
}

static void put_hex(char *p, uint32_t v)
{
    int i;
    for (i = 7; i >= 0; i--, v >>= 4)
        p[i] = "0123456789abcdef"[v & 15u];
}

#ifdef ES_HOST
/* The host build writes the glReadPixels image as PAM when given a path (to look at). */
static void write_image(int argc, char **argv)
{
    FILE *f = argc > 1 ? fopen(argv[1], "wb") : NULL;
    if (!f)
        return;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    fwrite(readback, 4, (size_t)W * H, f);
    fclose(f);
}
int main(int argc, char **argv)
#else
int main(void)
#endif
{
    fx_buffer cb, db;
    char line[40] = "es color ........ read ........\n";
    uint32_t err;
    fxgl_init(&gl, pool, sizeof pool);
    fx_buffer_init(&cb, FX_RGB565, W, H, color, sizeof color);
    fx_buffer_init(&db, FX_DEPTH16, W, H, depth, sizeof depth);
    fxgl_attach(&gl, &cb, &db, NULL, NULL);
    fxgl_make_current(&gl);
    build();
    draw();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    err = glGetError();
    put_hex(line + 9, fxp_fnv_bytes(FXP_FNV_BASIS, (const uint8_t *)color, sizeof color));
    put_hex(line + 23, fxp_fnv_bytes(FXP_FNV_BASIS, readback, sizeof readback));
    out(err == GL_NO_ERROR ? line : "es: GL error\n");
#ifdef ES_HOST
    write_image(argc, argv);
#else
    sh_exit(err == GL_NO_ERROR ? 0 : 1);
#endif
    return err == GL_NO_ERROR ? 0 : 1;
}
