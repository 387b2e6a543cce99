/* Texturing programs, drawn offscreen by Mesa (OSMesa): the references for
 * crates/grafika/tests/gl_programs/textures.rs, which makes the same calls.
 * tests/images/gl/make_references.sh runs it.
 * Usage: gl_textures OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each program) */
#include <GL/glu.h>
#include <math.h>
#include "osmesa_frame.h"

/* The texel (i, j) of a size × size checkerboard of 4-texel cells tinted by `level`. */
static void checker(GLubyte *out, int size, int level) {
    static const GLubyte tint[7][3] = {{255, 255, 255}, {255, 80, 80}, {80, 255, 80}, {80, 80, 255},
                                       {255, 255, 80}, {80, 255, 255}, {255, 80, 255}};
    int cell = size >= 4 ? 4 : 1;
    for (int j = 0; j < size; j++)
        for (int i = 0; i < size; i++) {
            int on = ((i / cell) + (j / cell)) % 2;
            GLubyte *p = out + 4 * (j * size + i);
            for (int c = 0; c < 3; c++) p[c] = on ? tint[level % 7][c] : (GLubyte)(tint[level % 7][c] / 5);
            p[3] = 255;
        }
}

static void quad(double x0, double y0, double x1, double y1, double s0, double t0, double s1, double t1) {
    glBegin(GL_QUADS);
    glTexCoord2d(s0, t0); glVertex2d(x0, y0);
    glTexCoord2d(s1, t0); glVertex2d(x1, y0);
    glTexCoord2d(s1, t1); glVertex2d(x1, y1);
    glTexCoord2d(s0, t1); glVertex2d(x0, y1);
    glEnd();
}

static void tex_filters(void) {
    static GLubyte texels[64 * 64 * 4];
    static const GLenum minify[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                     GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                     GL_LINEAR_MIPMAP_LINEAR};
    GLuint tex[2];
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(2, tex);
    /* An 8 × 8 checkerboard of single texels, magnified. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            GLubyte *p = texels + 4 * (j * 8 + i);
            p[0] = (GLubyte)(32 * i); p[1] = (GLubyte)(32 * j); p[2] = (i + j) % 2 ? 255 : 40; p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    /* A 64 × 64 checkerboard with every mipmap level specified, each level its own tint. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (int level = 0, size = 64; size >= 1; level++, size /= 2) {
        checker(texels, size, level);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 256, 0, 160, -1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(4, 98, 64, 158, 0, 0, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    quad(68, 98, 128, 158, 0, 0, 1, 1);
    /* Magnified by 15/8 with the coordinates shifted by a fraction of a texel. */
    quad(132, 98, 192, 158, 0.3, 0.1, 0.8, 0.6);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(196, 98, 252, 158, 0.25, 0.25, 0.5, 0.5);
    /* Minified, 64 texels onto 27 and onto 11 pixels, with each filter (a quarter pixel off
     * the grid, so that no pixel centre falls exactly on a texel boundary, where rounding
     * decides). */
    for (int k = 0; k < 6; k++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minify[k]);
        quad(4.25 + 42 * k, 62.25, 31.25 + 42 * k, 89.25, 0, 0, 1, 1);
        quad(4.25 + 42 * k, 48.25, 15.25 + 42 * k, 59.25, 0, 0, 1, 1);
        quad(18.25 + 42 * k, 48.25, 38.25 + 42 * k, 59.25, 0, 0, 2, 1);
    }
    /* A floor receding in perspective: λ grows with the distance. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glViewport(0, 0, 256, 44);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40.0, 256.0 / 44.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0); glVertex3d(-6, -1, -1);
    glTexCoord2d(6, 0); glVertex3d(6, -1, -1);
    glTexCoord2d(6, 24); glVertex3d(6, -1, -40);
    glTexCoord2d(0, 24); glVertex3d(-6, -1, -40);
    glEnd();
    glDeleteTextures(2, tex);
}

static void tex_wrap(void) {
    static const GLenum wraps[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const GLfloat border[4] = {0.2f, 0.3f, 0.9f, 1.0f};
    GLubyte texels[4 * 4 * 4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            GLubyte *p = texels + 4 * (j * 4 + i);
            p[0] = (GLubyte)(60 + 65 * i); p[1] = (GLubyte)(60 + 65 * j); p[2] = (i == j) ? 255 : 30; p[3] = 255;
        }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 250, 0, 100, -1, 1);
    for (int k = 0; k < 5; k++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[(k + 1) % 5]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        quad(3 + 50 * k, 53, 47 + 50 * k, 97, -1, -1, 2, 2);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        quad(3 + 50 * k, 3, 47 + 50 * k, 47, -1, -1, 2, 2);
    }
}

static void tex_env(void) {
    static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
    static const GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD};
    static const GLfloat env_color[4] = {0.2f, 0.8f, 0.3f, 0.6f};
    GLubyte texels[4 * 4 * 4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            GLubyte *p = texels + 4 * (j * 4 + i);
            p[0] = (GLubyte)(40 + 70 * i); p[1] = (GLubyte)(250 - 60 * j); p[2] = (GLubyte)(30 + 50 * (i ^ j));
            p[3] = (GLubyte)(50 + 60 * j);
        }
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 240, 0, 160, -1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    for (int f = 0; f < 6; f++) {
        /* RGBA client data read as each internal format. */
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        for (int m = 0; m < 5; m++) {
            /* DECAL is undefined for the formats without colour and alpha. */
            if (modes[m] == GL_DECAL && f < 4) continue;
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            double x = 2 + 40 * f, y = 2 + 32 * m;
            glBegin(GL_QUADS);
            glColor4f(1.0f, 0.9f, 0.2f, 1.0f); glTexCoord2d(0, 0); glVertex2d(x, y);
            glColor4f(0.2f, 0.6f, 1.0f, 0.8f); glTexCoord2d(1, 0); glVertex2d(x + 36, y);
            glColor4f(0.9f, 0.2f, 0.7f, 0.5f); glTexCoord2d(1, 1); glVertex2d(x + 36, y + 28);
            glColor4f(0.3f, 1.0f, 0.4f, 0.9f); glTexCoord2d(0, 1); glVertex2d(x, y + 28);
            glEnd();
        }
    }
    glDisable(GL_BLEND);
}

/* Coordinate generation on lit spheres: a sphere map, object-linear stripes of a 1D texture, eye-
 * linear stripes, and a normal map into a 3D texture; then GLU's own texture coordinates. */
static void tex_gen(void) {
    static GLubyte stripes[16 * 4], env[32 * 32 * 4], volume[8 * 8 * 8 * 4], grid[16 * 16 * 4];
    static const GLdouble s_plane[4] = {2.0, 0.0, 1.0, 0.0}, t_plane[4] = {0.0, 1.5, 0.5, 0.5};
    static const GLfloat light[4] = {0.5f, 1.0f, 1.0f, 0.0f};
    GLuint tex[4];
    GLUquadric *q = gluNewQuadric();
    for (int i = 0; i < 16; i++) {
        stripes[4 * i] = (GLubyte)(i % 4 < 2 ? 250 : 40); stripes[4 * i + 1] = (GLubyte)(16 * i);
        stripes[4 * i + 2] = 90; stripes[4 * i + 3] = 255;
    }
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++) {
            GLubyte *p = env + 4 * (32 * j + i);
            double dx = (i - 15.5) / 16.0, dy = (j - 15.5) / 16.0;
            p[0] = (GLubyte)(255 * (0.5 + 0.5 * dx)); p[1] = (GLubyte)(255 * (0.5 + 0.5 * dy));
            p[2] = ((i / 4 + j / 4) % 2) ? 255 : 60; p[3] = 255;
        }
    for (int k = 0; k < 8; k++)
        for (int j = 0; j < 8; j++)
            for (int i = 0; i < 8; i++) {
                GLubyte *p = volume + 4 * (64 * k + 8 * j + i);
                p[0] = (GLubyte)(36 * i); p[1] = (GLubyte)(36 * j); p[2] = (GLubyte)(36 * k); p[3] = 255;
            }
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            GLubyte *p = grid + 4 * (16 * j + i);
            int line = i % 4 == 0 || j % 4 == 0;
            p[0] = line ? 30 : 240; p[1] = line ? 30 : (GLubyte)(15 * j); p[2] = line ? 200 : (GLubyte)(15 * i); p[3] = 255;
        }
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-5, 5, -2, 2, -3, 3);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, env);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    /* 1: the sphere map. */
    glEnable(GL_TEXTURE_2D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
    glPushMatrix(); glTranslated(-4, 0, 0); gluSphere(q, 0.95, 24, 16); glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    /* 2: object-linear stripes of the 1D texture, on a rotated sphere. */
    glEnable(GL_TEXTURE_1D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGendv(GL_S, GL_OBJECT_PLANE, s_plane);
    glDisable(GL_TEXTURE_GEN_T);
    glPushMatrix(); glTranslated(-2, 0, 0); glRotated(50, 1, 1, 0); gluSphere(q, 0.95, 24, 16); glPopMatrix();
    /* 3: eye-linear stripes (the plane given under a rotated modelview). */
    glPushMatrix(); glRotated(30, 0, 0, 1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGendv(GL_S, GL_EYE_PLANE, s_plane);
    glPopMatrix();
    glPushMatrix(); glTranslated(0, 0, 0); glRotated(50, 1, 1, 0); gluSphere(q, 0.95, 24, 16); glPopMatrix();
    glDisable(GL_TEXTURE_1D);
    /* 4: the normal map into the 3D texture, through a texture matrix from [−1, 1] to [0, 1]. */
    glEnable(GL_TEXTURE_3D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T); glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslated(0.5, 0.5, 0.5); glScaled(0.5, 0.5, 0.5);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix(); glTranslated(2, 0, 0); gluSphere(q, 0.95, 24, 16); glPopMatrix();
    glDisable(GL_TEXTURE_GEN_S); glDisable(GL_TEXTURE_GEN_T); glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_3D);
    /* 5: GLU's texture coordinates, and an eye-linear t on top through glTexGendv's T plane. */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, grid);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    gluQuadricTexture(q, GL_TRUE);
    glPushMatrix(); glTranslated(4, 0.9, 0); glRotated(-70, 1, 0, 0); gluSphere(q, 0.85, 20, 10); glPopMatrix();
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGendv(GL_T, GL_OBJECT_PLANE, t_plane);
    glEnable(GL_TEXTURE_GEN_T);
    glPushMatrix(); glTranslated(4, -1.0, 0); glRotated(-70, 1, 0, 0); gluSphere(q, 0.85, 20, 10); glPopMatrix();
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);
    gluDeleteQuadric(q);
    glDeleteTextures(4, tex);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

/* Multitexture: a checkerboard on unit 0 modulated, a luminance ramp on unit 1 added (its
 * coordinates from glMultiTexCoord, turned by unit 1's texture matrix), unit 2 blending a
 * luminance texture with its environment colour; and a perspective quad textured on unit 1 only. */
static void tex_units(void) {
    static GLubyte board[8 * 8 * 4], ramp[16], spots[16 * 16];
    static const GLfloat env_color[4] = {0.1f, 0.2f, 0.9f, 1.0f};
    GLuint tex[3];
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    if (units < 3) { fprintf(stderr, "only %d texture units\n", units); return; }
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            GLubyte *p = board + 4 * (8 * j + i);
            int on = (i + j) % 2;
            p[0] = on ? 240 : 90; p[1] = on ? 200 : 60; p[2] = on ? 120 : 160; p[3] = 255;
        }
    for (int i = 0; i < 16; i++) ramp[i] = (GLubyte)(i * 9);
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            double dx = (i % 8) - 3.5, dy = (j % 8) - 3.5;
            spots[16 * j + i] = dx * dx + dy * dy < 8 ? 220 : 0;
        }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(3, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, board);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslated(0.5, 0, 0); glRotated(30, 0, 0, 1); glTranslated(-0.5, 0, 0);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, spots);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord1f(GL_TEXTURE1, 0); glMultiTexCoord2f(GL_TEXTURE2, 0, 0); glVertex2d(5, 5);
    glColor3f(0.8f, 1.0f, 0.6f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0); glMultiTexCoord1f(GL_TEXTURE1, 1); glMultiTexCoord2f(GL_TEXTURE2, 1.5, 0); glVertex2d(95, 5);
    glColor3f(0.6f, 0.8f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2); glMultiTexCoord1f(GL_TEXTURE1, 1); glMultiTexCoord2f(GL_TEXTURE2, 1.5, 1.5); glVertex2d(95, 95);
    glColor3f(1.0f, 0.7f, 0.7f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 2); glMultiTexCoord1f(GL_TEXTURE1, 0); glMultiTexCoord2f(GL_TEXTURE2, 0, 1.5); glVertex2d(5, 95);
    glEnd();
    /* Units 0 and 2 off: unit 1 alone, in perspective (its coordinates interpolated with 1/w). */
    glActiveTexture(GL_TEXTURE2); glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0); glDisable(GL_TEXTURE_2D);
    glViewport(100, 0, 100, 100);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.1f, 0.2f);
    glMultiTexCoord1f(GL_TEXTURE1, 0); glVertex3d(-0.9, -0.9, -1);
    glMultiTexCoord1f(GL_TEXTURE1, 1); glVertex3d(3.6, -3.6, -4);
    glMultiTexCoord1f(GL_TEXTURE1, 1); glVertex3d(3.6, 3.6, -4);
    glMultiTexCoord1f(GL_TEXTURE1, 0); glVertex3d(-0.9, 0.9, -1);
    glEnd();
    glActiveTexture(GL_TEXTURE1); glDisable(GL_TEXTURE_1D);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    glDeleteTextures(3, tex);
}

/* Textures from the framebuffer and updated in part: a picture drawn, copied with
 * glCopyTexImage2D and glCopyTexSubImage2D, a glTexSubImage2D patch, and the texture drawn
 * from a display list that binds it. */
static void tex_copy(void) {
    GLubyte patch[8 * 8 * 4];
    GLuint tex, list;
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            GLubyte *p = patch + 4 * (8 * j + i);
            p[0] = 255; p[1] = (GLubyte)(30 * i); p[2] = (GLubyte)(30 * j); p[3] = 255;
        }
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2d(4, 4);
    glColor3f(0, 1, 0); glVertex2d(60, 10);
    glColor3f(0, 0, 1); glVertex2d(30, 60);
    glEnd();
    glColor3f(1, 1, 0.3f); glRectd(40, 40, 60, 60);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    /* The top-left quarter replaced by the corner of the triangle, a patch in the middle. */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 32, 4, 4, 32, 32);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 28, 28, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    /* A tenth of a pixel off the grid: 64 texels on 80 pixels would put pixel centres exactly on
     * texel boundaries, where rounding decides. */
    glTexCoord2f(0, 0); glVertex2d(70.1, 10.1);
    glTexCoord2f(1, 0); glVertex2d(150.1, 10.1);
    glTexCoord2f(1, 1); glVertex2d(150.1, 90.1);
    glTexCoord2f(0, 1); glVertex2d(70.1, 90.1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEndList();
    glBindTexture(GL_TEXTURE_2D, 0);
    glCallList(list);
    /* A second call with the texture matrix flipping s (the list does not change it). */
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glScaled(-1, 1, 1); glMatrixMode(GL_MODELVIEW);
    glTranslated(85, 40, 0); glScaled(0.5, 0.5, 1);
    glCallList(list);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glDeleteLists(list, 1);
    glDeleteTextures(1, &tex);
}

/* GL_COMBINE: each function with its sources, operands and scales on a 4 x 4 texture over
 * Gouraud-coloured quads; the last two cells chain two units. */
static void set_combine(GLenum rgb, GLenum alpha, const GLenum src[3], const GLenum op[3], float scale) {
    static const GLenum sources[3] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
    static const GLenum operands[3] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)alpha);
    for (int k = 0; k < 3; k++) {
        glTexEnvi(GL_TEXTURE_ENV, sources[k], (GLint)src[k]);
        glTexEnvi(GL_TEXTURE_ENV, operands[k], (GLint)op[k]);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scale);
}

static void tex_combine(void) {
    static const GLfloat constant[4] = {0.9f, 0.5f, 0.2f, 0.3f}, light[4] = {0.8f, 0.7f, 0.9f, 1.0f};
    static const GLenum tex_prim_const[3] = {GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT};
    static const GLenum tex_const_prim[3] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR};
    static const GLenum prev_tex_prim[3] = {GL_PREVIOUS, GL_TEXTURE, GL_PRIMARY_COLOR};
    static const GLenum colour_ops[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
    static const GLenum minus_ops[3] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA};
    GLubyte texels[4 * 4 * 4];
    GLuint tex[2];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            GLubyte *p = texels + 4 * (4 * j + i);
            p[0] = (GLubyte)(30 + 70 * i); p[1] = (GLubyte)(230 - 60 * j); p[2] = (GLubyte)(100 + 40 * ((i + j) % 3));
            p[3] = (GLubyte)(60 + 60 * ((i * j) % 4));
        }
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 240, 0, 100, -1, 1);
    glGenTextures(2, tex);
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, tex[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, u ? GL_LINEAR : GL_NEAREST);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, u ? light : constant);
    }
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    for (int cell = 0; cell < 12; cell++) {
        glActiveTexture(GL_TEXTURE1); glDisable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
        switch (cell) {
        case 0: set_combine(GL_REPLACE, GL_REPLACE, tex_prim_const, colour_ops, 1); break;
        case 1: set_combine(GL_MODULATE, GL_MODULATE, tex_prim_const, colour_ops, 2); break;
        case 2: set_combine(GL_ADD, GL_ADD, tex_prim_const, colour_ops, 1); break;
        case 3: set_combine(GL_ADD_SIGNED, GL_ADD_SIGNED, tex_prim_const, colour_ops, 2); break;
        case 4: set_combine(GL_INTERPOLATE, GL_INTERPOLATE, tex_prim_const, colour_ops, 1); break;
        case 5: set_combine(GL_SUBTRACT, GL_SUBTRACT, tex_prim_const, minus_ops, 1); break;
        case 6: set_combine(GL_DOT3_RGB, GL_REPLACE, tex_const_prim, colour_ops, 1); break;
        case 7: set_combine(GL_DOT3_RGBA, GL_REPLACE, tex_const_prim, colour_ops, 1); break;
        case 8: set_combine(GL_INTERPOLATE, GL_MODULATE, tex_const_prim, minus_ops, 4);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2); break;
        case 9: set_combine(GL_MODULATE, GL_ADD, tex_prim_const, colour_ops, 1);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_CONSTANT);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1); break;
        default:
            /* Two units: unit 0 modulates, unit 1 interpolates the previous result and its
             * texel by the primary alpha (cell 10) or adds them signed (cell 11). */
            set_combine(GL_MODULATE, GL_MODULATE, tex_prim_const, colour_ops, 1);
            glActiveTexture(GL_TEXTURE1); glEnable(GL_TEXTURE_2D);
            if (cell == 10) set_combine(GL_INTERPOLATE, GL_REPLACE, prev_tex_prim, colour_ops, 1);
            else set_combine(GL_ADD_SIGNED, GL_MODULATE, prev_tex_prim, colour_ops, 2);
            glActiveTexture(GL_TEXTURE0);
        }
        /* A tenth of a pixel off the grid: no pixel centre on a texel boundary. */
        double x = 2.1 + 40 * (cell % 6), y = 2.1 + 50 * (cell / 6);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.9f, 0.2f, 1.0f); glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 1); glVertex2d(x, y);
        glColor4f(0.2f, 0.6f, 1.0f, 0.6f); glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 0); glVertex2d(x + 36, y);
        glColor4f(0.9f, 0.2f, 0.7f, 0.2f); glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 1, 0); glVertex2d(x + 36, y + 46);
        glColor4f(0.3f, 1.0f, 0.4f, 0.8f); glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 1, 1); glVertex2d(x, y + 46);
        glEnd();
    }
    glActiveTexture(GL_TEXTURE1); glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0); glDisable(GL_TEXTURE_2D);
    glDeleteTextures(2, tex);
}

/* Cube maps: six 8 x 8 faces, each its own colour with a cross, looked up by explicit
 * (s, t, r) on quads, by the reflection vector and by the normal on lit spheres. */
static void tex_cube(void) {
    static const GLubyte colour[6][3] = {{230, 60, 60}, {60, 230, 230}, {60, 230, 60},
                                         {230, 60, 230}, {60, 60, 230}, {230, 230, 60}};
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLubyte face[8 * 8 * 4];
    GLuint tex;
    GLUquadric *q = gluNewQuadric();
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int f = 0; f < 6; f++) {
        for (int j = 0; j < 8; j++)
            for (int i = 0; i < 8; i++) {
                GLubyte *p = face + 4 * (8 * j + i);
                int cross = i == 1 || j == 2;
                for (int c = 0; c < 3; c++) p[c] = cross ? (GLubyte)(colour[f][c] / 3) : colour[f][c];
                p[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-5, 5, -2, 2, -3, 3);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    /* Six quads, one per face, with directions sweeping across it (linear filtering on the
     * last two). */
    for (int f = 0; f < 6; f++) {
        double x = -4.9 + 1.6 * f, y = 0.1;
        float d[4][3];
        for (int k = 0; k < 4; k++) {
            float a = (k == 1 || k == 2) ? 0.9f : -0.9f, b = (k >= 2) ? 0.9f : -0.9f;
            float v[3];
            int axis = f / 2;
            v[axis] = (f % 2) ? -1.0f : 1.0f;
            v[(axis + 1) % 3] = a; v[(axis + 2) % 3] = b;
            for (int c = 0; c < 3; c++) d[k][c] = v[c];
        }
        if (f == 4) glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glBegin(GL_QUADS);
        glColor3f(1, 1, 1);
        glTexCoord3fv(d[0]); glVertex2d(x, y);
        glTexCoord3fv(d[1]); glVertex2d(x + 1.5, y);
        glTexCoord3fv(d[2]); glVertex2d(x + 1.5, y + 1.5);
        glTexCoord3fv(d[3]); glVertex2d(x, y + 1.5);
        glEnd();
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    /* Lit spheres: the reflection map, then the normal map. */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T); glEnable(GL_TEXTURE_GEN_R);
    for (int k = 0; k < 2; k++) {
        GLint mode = k ? GL_NORMAL_MAP : GL_REFLECTION_MAP;
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
        glPushMatrix(); glTranslated(-2.5 + 5 * k, -1.0, 0); glRotated(35, 1, 0.5, 0);
        gluSphere(q, 0.95, 24, 16);
        glPopMatrix();
    }
    glDisable(GL_TEXTURE_GEN_S); glDisable(GL_TEXTURE_GEN_T); glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_LIGHTING); glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_CUBE_MAP);
    gluDeleteQuadric(q);
    glDeleteTextures(1, &tex);
}

/* GLU's mipmaps: a 40 x 24 image (not a power of two) through gluBuild2DMipmaps (resized to
 * 32 x 32 by SGI's box filter, then halved level by level) drawn trilinearly on quads from
 * 64 to 4 pixels; a 5 x 3 image enlarged and shrunk by gluScaleImage, drawn with glDrawPixels;
 * gluBuild2DMipmapLevels for levels 1-3 of a 8 x 8 image. */
static void tex_mipmaps(void) {
    static GLubyte img[40 * 24 * 3], small[5 * 3 * 3], big[30 * 20 * 3], tiny[2 * 1 * 3];
    for (int j = 0; j < 24; j++)
        for (int i = 0; i < 40; i++) {
            GLubyte *p = img + 3 * (j * 40 + i);
            p[0] = (GLubyte)(((i / 5) % 2) ? 230 : 40);
            p[1] = (GLubyte)(j * 10);
            p[2] = (GLubyte)((i * 6 + j * 3) % 256);
        }
    for (int i = 0; i < 45; i++) small[i] = (GLubyte)((i * 37 + 11) % 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 240, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 40, 24, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    double x = 2.1;
    for (int size = 64; size >= 4; size /= 2) {
        quad(x, 30.1, x + size, 30.1 + size, 0, 0, 1, 1);
        x += size + 4;
    }
    /* Levels 1 to 3 only, of an 8 x 8 checkerboard given as level 1 (level 0 is 16 x 16). */
    static GLubyte check[16 * 16 * 4];
    checker(check, 8, 2);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    checker(check + 0, 16, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, check);
    checker(check, 8, 2);
    gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 4, check);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    quad(200.1, 70.1, 216.1, 86.1, 0, 0, 1, 1);
    quad(220.1, 70.1, 228.1, 78.1, 0, 0, 1, 1);
    quad(230.1, 70.1, 234.1, 74.1, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_2D);
    /* gluScaleImage up and down. */
    gluScaleImage(GL_RGB, 5, 3, GL_UNSIGNED_BYTE, small, 30, 20, GL_UNSIGNED_BYTE, big);
    glRasterPos2i(150, 2);
    glDrawPixels(30, 20, GL_RGB, GL_UNSIGNED_BYTE, big);
    gluScaleImage(GL_RGB, 5, 3, GL_UNSIGNED_BYTE, small, 2, 1, GL_UNSIGNED_BYTE, tiny);
    glRasterPos2i(190, 2);
    glPixelZoom(10, 10);
    glDrawPixels(2, 1, GL_RGB, GL_UNSIGNED_BYTE, tiny);
    glPixelZoom(1, 1);
}

/* gluQuadricTexture on the other quadrics: a textured cylinder (outside and inside), a disk
 * with a hole and a partial disk, a checkerboard on each (GL_REPLACE), in perspective. */
static void tex_quadrics(void) {
    static GLubyte texels[16 * 16 * 4];
    checker(texels, 16, 4);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 2.4, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    GLUquadric *q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);
    for (int k = 0; k < 4; k++) {
        glLoadIdentity();
        glTranslated(-3.3 + 2.2 * k, 0, -7);
        glRotated(-60, 1, 0, 0);
        glRotated(20, 0, 0, 1);
        switch (k) {
        case 0: glTranslated(0, 0, -0.8); gluCylinder(q, 0.8, 0.5, 1.6, 12, 3); break;
        case 1: gluQuadricOrientation(q, GLU_INSIDE); glTranslated(0, 0, -0.8);
                gluCylinder(q, 0.9, 0.9, 1.6, 10, 2); gluQuadricOrientation(q, GLU_OUTSIDE); break;
        case 2: gluDisk(q, 0.3, 1.0, 16, 3); break;
        case 3: gluDisk(q, 0.0, 1.0, 12, 2); glTranslated(0, 0, 0.3); gluPartialDisk(q, 0.2, 0.7, 10, 2, 30, 200); break;
        }
    }
    gluDeleteQuadric(q);
    glDisable(GL_TEXTURE_2D);
}

/* GL_LIGHT_MODEL_COLOR_CONTROL: lit, textured (GL_MODULATE) spheres with a white highlight —
 * single colour (the highlight modulated by the texture), separate specular colour (the
 * highlight added after texturing), the same two-sided on a cut sphere seen from inside, and
 * separate specular untextured; flat-shaded and smooth. */
static void separate_specular(void) {
    static GLubyte texels[16 * 16 * 4];
    static const GLfloat white[4] = {1, 1, 1, 1}, light[4] = {-1, 1, 2, 0};
    static const GLdouble cut[4] = {0, 0, -1, -6.6}; /* in the eye: the sphere's front cap off */
    checker(texels, 16, 3);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 2.5, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    GLUquadric *q = gluNewQuadric();
    gluQuadricTexture(q, GL_TRUE);
    for (int k = 0; k < 5; k++) {
        glLoadIdentity();
        if (k == 3) {
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
            glClipPlane(GL_CLIP_PLANE0, cut);
            glEnable(GL_CLIP_PLANE0);
        }
        glTranslated(-4.4 + 2.2 * k, 0, -7);
        glRotated(-70, 1, 0, 0);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, k == 0 ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
        glShadeModel(k == 2 ? GL_FLAT : GL_SMOOTH);
        if (k == 4) glDisable(GL_TEXTURE_2D); else glEnable(GL_TEXTURE_2D);
        gluSphere(q, 0.9, 16, 10);
        glDisable(GL_CLIP_PLANE0);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    }
    GLint control = 0;
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
    if (control != GL_SEPARATE_SPECULAR_COLOR) fprintf(stderr, "colour control %x\n", control);
    gluDeleteQuadric(q);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

/* Textured lines and points: a 16 × 16 checker (NEAREST, repeating) on lines of width 1 and 3
 * modulating their colours, points of size 1 and 5, the edges of a triangle in GL_LINE polygon
 * mode, and a 1D ramp (LINEAR) along lines receding in perspective. */
static void tex_lines(void) {
    static GLubyte texels[16 * 16 * 4], ramp[8 * 3];
    checker(texels, 16, 5);
    for (int i = 0; i < 8; i++) { ramp[3 * i] = (GLubyte)(i * 36); ramp[3 * i + 1] = 255 - (GLubyte)(i * 30); ramp[3 * i + 2] = 90; }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 250, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glTexCoord2f(0.01f, 0.1f); glVertex2f(5.5f, 90.5f);
    glColor3f(1, 1, 0); glTexCoord2f(3.01f, 0.1f); glVertex2f(95.5f, 90.5f);
    glColor3f(1, 1, 1); glTexCoord2f(0, 0); glVertex2f(5.3f, 10.2f);
    glColor3f(0, 1, 1); glTexCoord2f(2, 2); glVertex2f(80.7f, 80.1f);
    glEnd();
    glLineWidth(3);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0.5f); glVertex2f(20, 20);
    glTexCoord2f(1.5f, 0.7f); glVertex2f(95, 30);
    glTexCoord2f(2.5f, 2.0f); glVertex2f(90, 70);
    glEnd();
    glLineWidth(1);
    glPointSize(5);
    glBegin(GL_POINTS);
    for (int k = 0; k < 8; k++) { glTexCoord2f(k / 8.0f + 0.03f, 0.1f); glVertex2f(110.5f + 8 * k, 90.5f); }
    glEnd();
    glPointSize(1);
    glBegin(GL_POINTS);
    for (int k = 0; k < 32; k++) { glTexCoord2f(k / 16.0f, k / 32.0f); glVertex2f(110.5f + 2 * k, 80.5f); }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(110, 10);
    glTexCoord2f(2, 0); glVertex2f(180, 15);
    glTexCoord2f(1, 2); glVertex2f(140, 70);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glViewport(190, 0, 60, 100);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.3, 0.3, -0.5, 0.5, 1, 20);
    glBegin(GL_LINES);
    for (int k = 0; k < 5; k++) {
        glTexCoord1f(0); glVertex3f(-0.25f + 0.12f * k, -0.45f, -1.05f);
        glTexCoord1f(1); glVertex3f(-2.5f + 1.2f * k, 6, -15);
    }
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glDeleteTextures(2, tex);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(256, 160)) return 1;
    tex_filters();
    if (!save(argv[1], "tex_filters")) return 1;
    if (!fresh(250, 100)) return 1;
    tex_wrap();
    if (!save(argv[1], "tex_wrap")) return 1;
    if (!fresh(240, 160)) return 1;
    tex_env();
    if (!save(argv[1], "tex_env")) return 1;
    if (!fresh(250, 100)) return 1;
    tex_gen();
    if (!save(argv[1], "tex_gen")) return 1;
    if (!fresh(200, 100)) return 1;
    tex_units();
    if (!save(argv[1], "tex_units")) return 1;
    if (!fresh(200, 100)) return 1;
    tex_copy();
    if (!save(argv[1], "tex_copy")) return 1;
    if (!fresh(240, 100)) return 1;
    tex_combine();
    if (!save(argv[1], "tex_combine")) return 1;
    if (!fresh(250, 100)) return 1;
    tex_cube();
    if (!save(argv[1], "tex_cube")) return 1;
    if (!fresh(240, 100)) return 1;
    tex_mipmaps();
    if (!save(argv[1], "tex_mipmaps")) return 1;
    if (!fresh(240, 100)) return 1;
    tex_quadrics();
    if (!save(argv[1], "tex_quadrics")) return 1;
    if (!fresh(250, 100)) return 1;
    separate_specular();
    if (!save(argv[1], "separate_specular")) return 1;
    if (!fresh(250, 100)) return 1;
    tex_lines();
    if (!save(argv[1], "tex_lines")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
