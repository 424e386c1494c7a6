/* Shadow mapping as GL 1.4 programs write it (ARB_depth_texture + ARB_shadow): the
 * scene from a spot light into a corner of the depth buffer with polygon offset,
 * glCopyTexImage2D into a GL_DEPTH_COMPONENT texture, then the camera view with texgen
 * EYE_LINEAR on S, T, R and Q and the texture matrix bias * light projection * light
 * view, both read back with glGetFloatv; compare mode COMPARE_R_TO_TEXTURE, LEQUAL,
 * DEPTH_TEXTURE_MODE LUMINANCE, NEAREST on the left half, LINEAR (percentage-closer)
 * on the right. */
#include "prog.h"

#define MAP 64

static void box(float x0, float y0, float z0, float x1, float y1, float z1, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(x0, y1, z0); glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0);
    glColor3f(r * 0.8f, g * 0.8f, b * 0.8f);
    glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glColor3f(r * 0.6f, g * 0.6f, b * 0.6f);
    glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glEnd();
}

static void scene(void)
{
    glColor3f(0.9f, 0.85f, 0.75f);
    glBegin(GL_QUADS);
    glVertex3f(-5, 0, 5); glVertex3f(5, 0, 5); glVertex3f(5, 0, -5); glVertex3f(-5, 0, -5);
    glEnd();
    box(-1.5f, 0, -1, -0.5f, 1.5f, 0, 0.8f, 0.3f, 0.2f);
    box(0.5f, 1.5f, -0.5f, 2, 1.75f, 1, 0.3f, 0.7f, 0.4f);
}

static void light_matrices(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(60, 1, 0, 0);
    glRotatef(-20, 0, 1, 0);
    glTranslatef(-2, -7, -4);
}

int main(int argc, char **argv)
{
    static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    GLfloat light_proj[16], light_view[16];
    GLuint tex;
    int k, half;
    OSMesaContext c = prog_context(24, 0, 0);
    (void)argc;
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.3f, 0.4f, 0.6f, 1.0f);

    /* pass 1: the light's view, depth only, pushed back against acne */
    glViewport(0, 0, MAP, MAP);
    light_matrices();
    glGetFloatv(GL_PROJECTION_MATRIX, light_proj);
    glGetFloatv(GL_MODELVIEW_MATRIX, light_view);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glPolygonOffset(1.5f, 4.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    scene();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, MAP, MAP, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);

    /* pass 2: the camera, the map compared per fragment */
    glViewport(0, 0, PROG_W, PROG_H);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    prog_perspective(45, (double)PROG_W / PROG_H, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -1, -10);
    glRotatef(35, 1, 0, 0);
    glRotatef(25, 0, 1, 0);
    for (k = 0; k < 4; k++) {   /* eye planes under the camera: world coordinates */
        glTexGeni(coords[k], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[k], GL_EYE_PLANE, planes[k]);
        glEnable(gens[k]);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    glMultMatrixf(light_proj);
    glMultMatrixf(light_view);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_SCISSOR_TEST);
    for (half = 0; half < 2; half++) {
        GLint f = half ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        glScissor(half * PROG_W / 2, 0, PROG_W / 2, PROG_H);
        scene();
    }
    return prog_finish(c, argv[1], prog_pixels, PROG_W, PROG_H);
}
