/* Small OpenGL programs, each covering a part of the GL interface, drawn offscreen by Mesa
 * (OSMesa): the references for crates/grafika/tests/gl_programs.rs, which makes the same calls.
 * tests/images/gl/make_references.sh runs it.
 * Usage: gl_programs OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each program) */
#include <GL/glu.h>
#include <math.h>
#include "osmesa_frame.h"

static const float colours[8][3] = {
    {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.3f, 0.4f, 1.0f}, {1.0f, 1.0f, 0.2f},
    {0.2f, 1.0f, 1.0f}, {1.0f, 0.3f, 1.0f}, {1.0f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.1f},
};

static void modes(void) {
    static const double zigzag[6][2] = {{1.0, 1.2}, {3.0, 8.7}, {5.1, 1.3}, {7.0, 8.8}, {8.9, 1.1}, {9.3, 8.1}};
    static const GLenum list[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    double circle[8][2];
    for (int k = 0; k < 8; k++) {
        double a = 2.0 * M_PI * k / 8.0 + 0.3;
        circle[k][0] = 5.0 + 4.1 * cos(a);
        circle[k][1] = 5.0 + 4.1 * sin(a);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glShadeModel(GL_SMOOTH);
    glPointSize(3.0);
    for (int i = 0; i < 10; i++) {
        GLenum mode = list[i];
        int round = mode == GL_TRIANGLE_FAN || mode == GL_QUADS || mode == GL_POLYGON;
        int n = round ? 8 : 6;
        glViewport(50 * (i % 5), 50 * (i / 5), 50, 50);
        glBegin(mode);
        for (int k = 0; k < n; k++) {
            glColor3f(colours[k % 8][0], colours[k % 8][1], colours[k % 8][2]);
            if (round) glVertex2d(circle[k][0], circle[k][1]);
            else glVertex2d(zigzag[k][0], zigzag[k][1]);
        }
        glEnd();
    }
}

static void triangle_pair(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.2f);
    glVertex2d(0.7, 1.1); glVertex2d(4.6, 2.2); glVertex2d(2.1, 8.6);
    glColor3f(0.3f, 0.7f, 1.0f);
    glVertex2d(5.4, 1.2); glVertex2d(7.3, 8.9); glVertex2d(9.4, 3.1);
    glEnd();
}

static void polygon_modes(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glPointSize(3.0);
    glViewport(0, 100, 100, 100);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    triangle_pair();
    glViewport(100, 100, 100, 100);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    triangle_pair();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(0, 0, 100, 100);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    triangle_pair();
    glViewport(100, 0, 100, 100);
    glFrontFace(GL_CW);
    glCullFace(GL_FRONT);
    triangle_pair();
}

static void depth_funcs(void) {
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 10, 0, 10, -1, 1);
    for (int i = 0; i < 8; i++) {
        glViewport(50 * (i % 4), 50 * (i / 4), 50, 50);
        glDepthFunc(GL_LESS);
        glColor3f(0.9f, 0.2f, 0.2f);
        glRectd(1, 1, 9, 9);
        glDepthFunc(funcs[i]);
        glColor3f(0.2f, 0.9f, 0.2f);
        glRectd(0.5, 0.5, 5.5, 5.5);
        glColor3f(0.3f, 0.4f, 1.0f);
        glBegin(GL_QUADS);
        glVertex3d(0.5, 6.0, -0.9); glVertex3d(9.5, 6.0, 0.9); glVertex3d(9.5, 9.5, 0.9); glVertex3d(0.5, 9.5, -0.9);
        glEnd();
    }
}

static void sizes(void) {
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 120);
    glColor3f(0, 0, 0);
    for (int i = 0; i < 8; i++) {
        double x = 12.3 + 24.0 * i;
        glPointSize(1.0f + i);
        glBegin(GL_POINTS); glVertex2d(x, 108.4); glEnd();
        glLineWidth(1.0f + i);
        glBegin(GL_LINES);
        glVertex2d(x - 6.0, 70.2); glVertex2d(x + 9.0, 95.6);
        glVertex2d(x - 7.0, 40.3); glVertex2d(x + 10.0, 52.7);
        glVertex2d(x - 7.2, 10.5); glVertex2d(x + 10.1, 25.9);
        glEnd();
    }
}

static void matrix_stack(void) {
    static const double angles[3][2] = {{20, 30}, {70, -45}, {150, 60}};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(-100, 100, -100, 100);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    for (int k = 0; k < 3; k++) {
        glColor3f(colours[k][0], colours[k][1], colours[k][2]);
        glPushMatrix();
        glTranslated(0, -60, 0);
        glRotated(angles[k][0], 0, 0, 1);
        glPushMatrix();
        glScaled(60, 8, 1);
        glRectd(0, -1, 1, 1);
        glPopMatrix();
        glTranslated(60, 0, 0);
        glRotated(angles[k][1], 0, 0, 1);
        glPushMatrix();
        glScaled(45, 6, 1);
        glRectd(0, -1, 1, 1);
        glPopMatrix();
        glPopMatrix();
    }
}

static void projections(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 2; i++) {
        glViewport(120 * i, 0, 120, 120);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        if (i == 0) glFrustum(-1, 1, -1, 1, 2, 10);
        else glOrtho(-2, 2, -2, 2, 2, 10);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glTranslated(0, 0, -5);
        glRotated(30, 1, 0, 0);
        glRotated(-35, 0, 1, 0);
        glColor3f(1, 1, 1);
        glBegin(GL_LINES);
        for (int a = 0; a < 8; a++)
            for (int bit = 1; bit <= 4; bit <<= 1)
                if (!(a & bit)) {
                    int b = a | bit;
                    glVertex3d(a & 1 ? 1 : -1, a & 2 ? 1 : -1, a & 4 ? 1 : -1);
                    glVertex3d(b & 1 ? 1 : -1, b & 2 ? 1 : -1, b & 4 ? 1 : -1);
                }
        glEnd();
    }
}

static void disc(double cx, double cy, double r, int n) {
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(cx, cy);
    for (int k = 0; k <= n; k++) {
        double a = 2.0 * M_PI * k / n;
        glVertex2d(cx + r * cos(a), cy + r * sin(a));
    }
    glEnd();
}

static void display_lists(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(-100, 100, -100, 100);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    GLuint base = glGenLists(3);
    glNewList(base, GL_COMPILE);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2d(0, 0);
    for (int k = 0; k <= 6; k++) {
        double a = 2.0 * M_PI * k / 6.0;
        glColor3f(colours[k % 6][0], colours[k % 6][1], colours[k % 6][2]);
        glVertex2d(18.0 * cos(a), 18.0 * sin(a));
    }
    glEnd();
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glPushMatrix();
    glTranslated(40, 20, 0);
    glCallList(base);
    glTranslated(25, 30, 0);
    glScaled(0.6, 0.6, 1);
    glCallList(base);
    glPopMatrix();
    glEndList();
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glColor3f(0.8f, 0.8f, 0.8f);
    glRectd(-8, -8, 8, 8);
    glEndList();
    for (int k = 0; k < 4; k++) {
        glPushMatrix();
        glRotated(90.0 * k + 10.0, 0, 0, 1);
        glCallList(base + 1);
        glPopMatrix();
    }
    glTranslated(0, -90, 0);
    glCallList(base + 2);
}

static void vertex_arrays(void) {
    GLfloat band[40], hex[14];
    GLubyte band_rgb[60], hex_rgb[21];
    static const GLubyte rgb3[3][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    static const GLuint indices[18] = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glShadeModel(GL_SMOOTH);
    for (int k = 0; k < 10; k++) {
        float x = 10.0f + 20.0f * k;
        band[4 * k] = x; band[4 * k + 1] = 20.0f + 3.0f * k; band[4 * k + 2] = x + 5.0f; band[4 * k + 3] = 70.0f;
        GLubyte c[6] = {(GLubyte)(25 * k), (GLubyte)(255 - 25 * k), 128, 255, (GLubyte)(25 * k), 40};
        for (int j = 0; j < 6; j++) band_rgb[6 * k + j] = c[j];
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, band);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, band_rgb);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 20);
    hex[0] = 130.0f; hex[1] = 140.0f; hex_rgb[0] = hex_rgb[1] = hex_rgb[2] = 255;
    for (int k = 0; k < 6; k++) {
        float a = 6.2831853071795864769f * (float)k / 6.0f;
        hex[2 + 2 * k] = 130.0f + 50.0f * cosf(a);
        hex[3 + 2 * k] = 140.0f + 50.0f * sinf(a);
        for (int j = 0; j < 3; j++) hex_rgb[3 + 3 * k + j] = rgb3[k % 3][j];
    }
    glVertexPointer(2, GL_FLOAT, 0, hex);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, hex_rgb);
    glDrawElements(GL_TRIANGLES, 18, GL_UNSIGNED_INT, indices);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void blending(void) {
    static const double centres[3][2] = {{75, 130}, {125, 130}, {100, 90}};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    for (int j = 0; j < 10; j++)
        for (int i = 0; i < 10; i++) {
            float v = (i + j) % 2 == 0 ? 0.8f : 0.35f;
            glColor3f(v, v, v);
            glRectd(20.0 * i, 20.0 * j, 20.0 * i + 20.0, 20.0 * j + 20.0);
        }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 3; k++) {
        glColor4f(colours[k][0], colours[k][1], colours[k][2], 0.5f);
        disc(centres[k][0], centres[k][1], 40.0, 32);
    }
    glBlendFunc(GL_ONE, GL_ONE);
    for (int k = 0; k < 3; k++) {
        glColor4f(colours[k][0] * 0.6f, colours[k][1] * 0.6f, colours[k][2] * 0.6f, 1.0f);
        disc(40.0 + 30.0 * k, 30.0, 22.0, 24);
    }
}

static void two_sided(void) {
    GLfloat position[] = {2, 4, 3, 1}, white[] = {1, 1, 1, 1};
    GLfloat front[] = {0.9f, 0.25f, 0.2f, 1}, back[] = {0.2f, 0.4f, 0.95f, 1}, spec[] = {0.6f, 0.6f, 0.6f, 1};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); gluLookAt(0, 4, 5, 0, 0, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k <= 32; k++) {
        double a = 2.0 * M_PI * k / 32.0, x = cos(a), z = -sin(a);
        glNormal3d(x, 0, z);
        glVertex3d(1.2 * x, 0.6, 1.2 * z);
        glVertex3d(1.2 * x, -0.6, 1.2 * z);
    }
    glEnd();
}

static void pixels(void) {
    static const GLubyte letter_f[24] = {0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00,
                                         0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0};
    static GLubyte image[92 * 20];
    static GLubyte block[40 * 30 * 4];
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0f, 1.0f, 0.3f);
    glRasterPos2d(10, 170);
    glColor3f(0, 0, 1);
    for (int k = 0; k < 6; k++) glBitmap(10, 12, 0, 0, 14, 2, letter_f);
    glColor3f(0.3f, 1.0f, 1.0f);
    glRasterPos2d(120, 150.5);
    glBitmap(10, 12, 4, 6, 0, 0, letter_f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int j = 0; j < 20; j++)
        for (int i = 0; i < 30; i++) {
            GLubyte *p = &image[j * 92 + i * 3];
            p[0] = (GLubyte)(i * 8); p[1] = (GLubyte)(j * 12); p[2] = (GLubyte)(255 - i * 8);
        }
    glRasterPos2d(10, 100);
    glDrawPixels(30, 20, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelZoom(2.0f, 1.5f);
    glRasterPos2d(60, 90);
    glDrawPixels(30, 20, GL_RGB, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1, 1);
    glReadPixels(60, 90, 40, 30, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glRasterPos2d(130, 20);
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, block);
}

/* glDrawPixels in the formats and types of OpenGL 1.2 under glPixelStore's row length, skips,
 * alignment and byte swapping: the same 16 x 12 pattern (component c of pixel (i, j) is
 * (13 i + 29 j + 71 c) mod 256) in nine encodings, zoomed 2x; a depth ramp drawn into the depth
 * buffer and a quad tested against it; a stencil checker and a rectangle through it; a bitmap
 * read LSB first from 3 bits in. */
static GLubyte pf_v(int i, int j, int c) { return (GLubyte)((13 * i + 29 * j + 71 * c) % 256); }
static void pixel_formats(void) {
    static GLubyte bytes[20 * 14 * 4];
    static GLushort shorts[16 * 12 * 2];
    static GLuint ints[16 * 12];
    static GLfloat floats[16 * 12 * 2];
    static GLbyte sbytes[16 * 12];
    static const GLubyte bits[12] = {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81, 0xff, 0x00, 0xaa, 0x55};
    const int W = 16, H = 12;
    int i, j, k;
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glPixelZoom(2.0f, 2.0f);
    /* 1: RGB bytes out of a 20-wide, 14-high store, 2 pixels and 1 row in, tight rows. */
    for (j = 0; j < 14; j++) for (i = 0; i < 20; i++) for (k = 0; k < 3; k++) bytes[(j * 20 + i) * 3 + k] = pf_v(i - 2, j - 1, k);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 20);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glRasterPos2i(4, 170); glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, bytes);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* 2: BGRA bytes. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) {
        GLubyte *p = &bytes[(j * W + i) * 4];
        p[0] = pf_v(i, j, 2); p[1] = pf_v(i, j, 1); p[2] = pf_v(i, j, 0); p[3] = 255;
    }
    glRasterPos2i(40, 170); glDrawPixels(W, H, GL_BGRA, GL_UNSIGNED_BYTE, bytes);
    /* 3: RGB 5_6_5. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++)
        shorts[j * W + i] = (GLushort)(((pf_v(i, j, 0) >> 3) << 11) | ((pf_v(i, j, 1) >> 2) << 5) | (pf_v(i, j, 2) >> 3));
    glRasterPos2i(76, 170); glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, shorts);
    /* 4: RGBA 4_4_4_4_REV. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++)
        shorts[j * W + i] = (GLushort)((pf_v(i, j, 0) >> 4) | ((pf_v(i, j, 1) >> 4) << 4) | ((pf_v(i, j, 2) >> 4) << 8) | (15 << 12));
    glRasterPos2i(112, 170); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, shorts);
    /* 5: RGBA 8_8_8_8. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++)
        ints[j * W + i] = ((GLuint)pf_v(i, j, 0) << 24) | ((GLuint)pf_v(i, j, 1) << 16) | ((GLuint)pf_v(i, j, 2) << 8) | 255u;
    glRasterPos2i(148, 170); glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, ints);
    /* 6: LUMINANCE_ALPHA floats. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) {
        floats[(j * W + i) * 2] = pf_v(i, j, 0) / 255.0f;
        floats[(j * W + i) * 2 + 1] = 1.0f;
    }
    glRasterPos2i(4, 136); glDrawPixels(W, H, GL_LUMINANCE_ALPHA, GL_FLOAT, floats);
    /* 7: LUMINANCE unsigned shorts, bytes swapped. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) {
        GLushort s = (GLushort)(pf_v(i, j, 1) * 257);
        shorts[j * W + i] = (GLushort)((s >> 8) | (s << 8));
    }
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glRasterPos2i(40, 136); glDrawPixels(W, H, GL_LUMINANCE, GL_UNSIGNED_SHORT, shorts);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    /* 8: RGB 2_3_3_REV (red in the low three bits). */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++)
        bytes[j * W + i] = (GLubyte)((pf_v(i, j, 0) >> 5) | ((pf_v(i, j, 1) >> 5) << 3) | ((pf_v(i, j, 2) >> 6) << 6));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(76, 136); glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, bytes);
    /* 9: RED signed bytes (negative values clamp to 0). */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) sbytes[j * W + i] = (GLbyte)(pf_v(i, j, 0) - 128);
    glRasterPos2i(112, 136); glDrawPixels(W, H, GL_RED, GL_BYTE, sbytes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* A depth ramp, then a quad at depth 0.5 where the ramp is farther. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) floats[j * W + i] = (float)i / (W - 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.5f, 0.5f, 0.5f);
    glRasterPos2i(4, 90); glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, floats);
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glRecti(0, 80, 60, 130);
    glDisable(GL_DEPTH_TEST);
    /* A stencil checker, then a rectangle where it is 1. */
    for (j = 0; j < H; j++) for (i = 0; i < W; i++) bytes[j * W + i] = (GLubyte)(((i / 4) + (j / 4)) % 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(76, 90); glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bytes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glColor3f(0.2f, 1.0f, 0.4f);
    glRecti(70, 80, 120, 130);
    glDisable(GL_STENCIL_TEST);
    /* A bitmap read LSB first, 3 bits into each row of 2 bytes. */
    glPixelZoom(1.0f, 1.0f);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glColor3f(1.0f, 1.0f, 0.2f);
    glRasterPos2i(140, 100);
    glBitmap(8, 6, 0, 0, 10, 0, bits);
    glBitmap(8, 6, 0, 0, 10, 0, bits);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

/* glReadPixels in the formats and types of OpenGL 1.2 under glPixelStore's GL_PACK_*: a smooth
 * square over a depth-tested, stencilled scene read back five ways — RGB 5_6_5; BGRA 8_8_8_8_REV
 * into a 40-wide store 3 pixels and 2 rows in; LUMINANCE floats; the depth buffer as unsigned
 * shorts; the stencil buffer as bytes, times 60 — each drawn again beside it. */
static void read_formats(void) {
    static GLushort shorts[40 * 30 * 2];
    static GLuint ints[40 * 40];
    static GLfloat floats[40 * 30];
    static GLubyte bytes[40 * 30];
    const int W = 32, H = 24;
    int k;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 200, -1, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex3d(4, 170, -0.8);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex3d(36, 170, 0.0);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex3d(36, 194, 0.8);
    glColor3f(1.0f, 1.0f, 0.3f); glVertex3d(4, 194, 0.0);
    glEnd();
    glColor3f(0.9f, 0.9f, 0.9f);
    glRectd(14, 176, 26, 188);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glPixelZoom(1.0f, 1.0f);
    /* RGB 5_6_5, drawn back at (44, 170). */
    glReadPixels(4, 170, W, H, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, shorts);
    glRasterPos2i(44, 170); glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, shorts);
    /* BGRA 8_8_8_8_REV into a 40-wide store, 3 pixels and 2 rows in, read back alike. */
    for (k = 0; k < 40 * 40; k++) ints[k] = 0x80808080u;
    glPixelStorei(GL_PACK_ROW_LENGTH, 40); glPixelStorei(GL_PACK_SKIP_PIXELS, 3); glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glReadPixels(4, 170, W, H, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, ints);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glRasterPos2i(84, 166); glDrawPixels(40, 30, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, ints);
    /* LUMINANCE floats. */
    glReadPixels(4, 170, W, H, GL_LUMINANCE, GL_FLOAT, floats);
    glRasterPos2i(130, 170); glDrawPixels(W, H, GL_LUMINANCE, GL_FLOAT, floats);
    /* The depth buffer as unsigned shorts, shown as luminance. */
    glReadPixels(4, 170, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, shorts);
    glRasterPos2i(4, 130); glDrawPixels(W, H, GL_LUMINANCE, GL_UNSIGNED_SHORT, shorts);
    /* The stencil buffer as bytes, times 60, shown as luminance. */
    glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glReadPixels(4, 170, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bytes);
    for (k = 0; k < W * H; k++) bytes[k] = (GLubyte)(bytes[k] * 60);
    glRasterPos2i(44, 130); glDrawPixels(W, H, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes);
    glPixelStorei(GL_PACK_ALIGNMENT, 4); glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void alpha_test(void) {
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_ALPHA_TEST);
    for (int i = 0; i < 8; i++) {
        glViewport(50 * (i % 4), 50 * (i / 4), 50, 50);
        glAlphaFunc(funcs[i], 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.8f, 0.2f, 0.0f); glVertex2d(0.6, 2.6);
        glColor4f(0.2f, 0.6f, 1.0f, 1.0f); glVertex2d(9.4, 2.6); glVertex2d(9.4, 9.4);
        glColor4f(1.0f, 0.8f, 0.2f, 0.0f); glVertex2d(0.6, 9.4);
        glEnd();
        glColor4f(1, 1, 1, 0.5f);
        glRectd(0.6, 0.6, 9.4, 2.0);
    }
}

static void copy_pixels(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex2d(5, 5);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex2d(65, 8);
    glColor3f(0.3f, 0.4f, 1.0f); glVertex2d(30, 60);
    glEnd();
    glRasterPos2d(120, 10);
    glCopyPixels(0, 0, 70, 64, GL_COLOR);
    glPixelZoom(1.0f, -1.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glRasterPos2d(120, 190);
    glCopyPixels(0, 0, 70, 64, GL_COLOR);
}

/* A floor of 2 × 16 checkered quads receding from z = -1 to z = -17, a line and points above it. */
static void fog_scene(void) {
    glBegin(GL_QUADS);
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 2; j++) {
            const float *c = colours[(i + j) % 2 ? 2 : 7];
            double x = -2.0 + 2.0 * j, z = -1.0 - i;
            glColor3f(c[0], c[1], c[2]);
            glVertex3d(x, -1, z); glVertex3d(x + 2, -1, z); glVertex3d(x + 2, -1, z - 1); glVertex3d(x, -1, z - 1);
        }
    glEnd();
    glLineWidth(3);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES); glVertex3d(-1.5, 0.2, -1.5); glVertex3d(-1.5, 0.2, -17); glEnd();
    glPointSize(4);
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++) glVertex3d(1.2, 0.0, -2.0 - 2.0 * i);
    glEnd();
}

static void fog(void) {
    GLfloat grey[] = {0.6f, 0.65f, 0.7f, 1.0f};
    glClearColor(grey[0], grey[1], grey[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(50, 0.8, 0.5, 30);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, grey);
    glViewport(0, 0, 80, 100);
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 2); glFogf(GL_FOG_END, 14);
    fog_scene();
    glViewport(80, 0, 80, 100);
    glFogi(GL_FOG_MODE, GL_EXP); glFogf(GL_FOG_DENSITY, 0.15f);
    fog_scene();
    glViewport(160, 0, 80, 100);
    glFogi(GL_FOG_MODE, GL_EXP2);
    fog_scene();
}

static void clip_planes(void) {
    GLdouble p0[] = {1, 0, 0, 0}, p1[] = {0, -1, 0, 30}, p2[] = {-1, -1, 0, 60};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(-100, 100, -100, 100);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glPushMatrix();
    glRotated(30, 0, 0, 1);
    glClipPlane(GL_CLIP_PLANE0, p0);
    glPopMatrix();
    glClipPlane(GL_CLIP_PLANE1, p1);
    glTranslated(10, 0, 0);
    glClipPlane(GL_CLIP_PLANE2, p2);
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2d(0, 0);
    for (int k = 0; k <= 24; k++) {
        double a = 2.0 * M_PI * k / 24;
        const float *c = colours[k % 6];
        glColor3f(c[0], c[1], c[2]);
        glVertex2d(80 * cos(a), 80 * sin(a));
    }
    glEnd();
    glDisable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);
    glLineWidth(2);
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_LINES);
    for (int k = 0; k < 10; k++) { glVertex2d(-95 + 19 * k, -95); glVertex2d(-95 + 19 * k, 95); }
    glEnd();
    glPointSize(5);
    glColor3f(0.2f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    for (int k = 0; k < 10; k++) glVertex2d(-90 + 20 * k, 90 - 20 * k);
    glEnd();
}

/* The accumulation buffer: a triangle drawn at eight sub-pixel jitters of the projection,
 * each frame added with weight 1/8, then returned (antialiasing, left); a square loaded into
 * it, multiplied by 0.5, 0.25 added and returned inside a scissor box (right). */
static void accum(void) {
    static const double jitter[8][2] = {
        {-0.334818, 0.435331}, {0.286438, -0.393495}, {0.459462, 0.141540}, {-0.414498, -0.192829},
        {-0.183790, 0.082102}, {-0.079263, -0.317383}, {0.102254, 0.299133}, {0.164216, -0.054399},
    };
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
    for (int k = 0; k < 8; k++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        glOrtho(-jitter[k][0], 200 - jitter[k][0], -jitter[k][1], 100 - jitter[k][1], -1, 1);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.8f, 0.2f); glVertex2d(10, 10);
        glColor3f(0.9f, 0.3f, 0.3f); glVertex2d(90, 30);
        glColor3f(0.3f, 0.5f, 1.0f); glVertex2d(40, 92);
        glEnd();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glColor3f(0.2f, 0.9f, 0.4f);
    glRectd(110, 10, 190, 90);
    glEnable(GL_SCISSOR_TEST);
    glScissor(120, 20, 60, 60);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_ADD, 0.25f);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
}

/* Depth of field through the accumulation buffer: five lit boxes along the view, drawn eight
 * times from eyes jittered on a small disc about the axis, each frustum sheared so that the
 * plane at the focal distance (the middle box) stays put, accumulated with weight 1/8: the
 * middle box sharp, the nearer and farther ones blurred. */
static void depth_of_field(void) {
    static const double eyes[8][2] = {
        {-0.334818, 0.435331}, {0.286438, -0.393495}, {0.459462, 0.141540}, {-0.414498, -0.192829},
        {-0.183790, 0.082102}, {-0.079263, -0.317383}, {0.102254, 0.299133}, {0.164216, -0.054399},
    };
    static const GLfloat light[4] = {0.4f, 1.0f, 1.0f, 0.0f};
    static const GLfloat colours[5][4] = {{1, 0.3f, 0.3f, 1}, {1, 0.8f, 0.2f, 1}, {0.3f, 1, 0.4f, 1},
                                          {0.3f, 0.6f, 1, 1}, {0.9f, 0.4f, 1, 1}};
    const double near = 1, far = 30, focus = 6, aperture = 0.18, fovy = 0.5;
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL); glEnable(GL_NORMALIZE);
    for (int k = 0; k < 8; k++) {
        double ex = aperture * eyes[k][0], ey = aperture * eyes[k][1];
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        double top = near * fovy, right = top * 2;
        /* shift the window so the focal plane projects where it does from the centre eye */
        double dx = -ex * near / focus, dy = -ey * near / focus;
        glFrustum(-right + dx, right + dx, -top + dy, top + dy, near, far);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        glTranslated(-ex, -ey, 0);
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        for (int b = 0; b < 5; b++) {
            glPushMatrix();
            glTranslated(-2.4 + 1.2 * b, -0.2 + 0.1 * b, -3.0 - 1.5 * b);
            glRotated(30 + 15 * b, 0.3, 1, 0.2);
            glColor4fv(colours[b]);
            glBegin(GL_QUADS);
            static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
            static const double normals[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
            for (int f = 0; f < 6; f++) {
                glNormal3dv(normals[f]);
                for (int v = 0; v < 4; v++) {
                    int c = faces[f][v];
                    glVertex3d(c & 4 ? 0.4 : -0.4, c & 2 ? 0.4 : -0.4, c & 1 ? 0.4 : -0.4);
                }
            }
            glEnd();
            glPopMatrix();
        }
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_DEPTH_TEST); glDisable(GL_LIGHTING); glDisable(GL_LIGHT0);
    glDisable(GL_COLOR_MATERIAL); glDisable(GL_NORMALIZE);
}

static void stencil(void) {
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 200, -1, 1);
    glEnable(GL_STENCIL_TEST);
    /* Three overlapping discs count their overlaps. */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(0.25f, 0.25f, 0.25f);
    disc(60, 130, 45, 32); disc(110, 130, 45, 32); disc(85, 90, 45, 32);
    /* Each count in its colour. */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int n = 1; n <= 3; n++) {
        glStencilFunc(GL_EQUAL, n, 0xFF);
        glColor3f(colours[n - 1][0], colours[n - 1][1], colours[n - 1][2]);
        glRectd(0, 40, 200, 200);
    }
    /* Depth fail: where the far square is hidden by the near one, the stencil becomes 7. */
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_QUADS); glVertex3d(150, 5, 0.5); glVertex3d(190, 5, 0.5); glVertex3d(190, 35, 0.5); glVertex3d(150, 35, 0.5); glEnd();
    glStencilOp(GL_KEEP, GL_REPLACE, GL_ZERO);
    glColor3f(0.2f, 0.2f, 0.6f);
    glBegin(GL_QUADS); glVertex3d(130, 15, -0.5); glVertex3d(170, 15, -0.5); glVertex3d(170, 38, -0.5); glVertex3d(130, 38, -0.5); glEnd();
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.3f, 1.0f);
    glRectd(0, 0, 200, 40);
    /* The write mask: INVERT through mask 0x01 makes 0 ↔ 1 only; value mask 0x01 tests bit 0. */
    glStencilMask(0x01);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glColor3f(0.1f, 0.1f, 0.1f);
    glRectd(10, 5, 60, 35);
    glRectd(40, 10, 110, 30);
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, 1, 0x01);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.2f, 1.0f, 1.0f);
    glRectd(0, 0, 120, 40);
}

/* A box of four sloped faces seen in perspective: filled, then its edges as lines. */
static void offset_box(void) {
    static const double v[8][3] = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}};
    static const int f[6][4] = {{0, 1, 2, 3}, {1, 5, 6, 2}, {5, 4, 7, 6}, {4, 0, 3, 7}, {3, 2, 6, 7}, {4, 5, 1, 0}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        const float *c = colours[i];
        glColor3f(c[0] * 0.7f, c[1] * 0.7f, c[2] * 0.7f);
        for (int k = 0; k < 4; k++) glVertex3dv(v[f[i][k]]);
    }
    glEnd();
}

static void polygon_offset(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); gluLookAt(3, 4, 5, 0, 0, 0, 0, 1, 0);
    /* Left: filled faces pushed back, their edges drawn on top in white. */
    glViewport(0, 0, 100, 100);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    offset_box();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex3d(-1, -1, 1); glVertex3d(1, -1, 1); glVertex3d(1, 1, 1); glVertex3d(-1, 1, 1);
    glVertex3d(1, -1, 1); glVertex3d(1, -1, -1); glVertex3d(1, 1, -1); glVertex3d(1, 1, 1);
    glVertex3d(-1, 1, 1); glVertex3d(1, 1, 1); glVertex3d(1, 1, -1); glVertex3d(-1, 1, -1);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* Right: the box, then a decal in the plane of its front face pulled forward. */
    glViewport(100, 0, 100, 100);
    offset_box();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1, -2);
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_QUADS); glVertex3d(-0.6, -0.6, 1); glVertex3d(0.6, -0.6, 1); glVertex3d(0.6, 0.6, 1); glVertex3d(-0.6, 0.6, 1); glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    /* The same decal on the top face with GL_POLYGON_OFFSET_LINE: its outline only. */
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS); glVertex3d(-0.6, 1, 0.6); glVertex3d(0.6, 1, 0.6); glVertex3d(0.6, 1, -0.6); glVertex3d(-0.6, 1, -0.6); glEnd();
}

/* GLU quadrics, one per 80 × 80 viewport (top row first): spheres filled smooth, as lines and
 * as points; a cone (flat normals) and a cylinder's silhouette; a disk with a hole; partial
 * disks filled and as lines; a sphere seen from inside. */
static void quadrics(void) {
    GLfloat position[] = {-2, 3, 4, 0}, white[] = {1, 1, 1, 1}, diffuse[] = {0.3f, 0.6f, 0.9f, 1};
    GLUquadric *q = gluNewQuadric();
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    glColor3f(1.0f, 1.0f, 0.4f);
    for (int k = 0; k < 9; k++) {
        int lit = k == 0 || k == 3 || k == 5 || k == 6 || k == 8;
        glViewport(80 * (k % 3), 80 * (2 - k / 3), 80, 80);
        glLoadIdentity();
        glTranslated(0, 0, -5);
        glRotated(-60, 1, 0, 0);
        glRotated(20, 0, 0, 1);
        if (lit) glEnable(GL_LIGHTING); else glDisable(GL_LIGHTING);
        gluQuadricDrawStyle(q, GLU_FILL);
        gluQuadricNormals(q, GLU_SMOOTH);
        gluQuadricOrientation(q, GLU_OUTSIDE);
        switch (k) {
        case 0: gluSphere(q, 1.2, 20, 14); break;
        case 1: gluQuadricDrawStyle(q, GLU_LINE); gluSphere(q, 1.2, 12, 8); break;
        case 2: glPointSize(2); gluQuadricDrawStyle(q, GLU_POINT); gluSphere(q, 1.2, 12, 8); break;
        case 3: gluQuadricNormals(q, GLU_FLAT); glTranslated(0, 0, -0.8); gluCylinder(q, 1.0, 0.0, 1.8, 12, 3); break;
        case 4: gluQuadricDrawStyle(q, GLU_SILHOUETTE); glTranslated(0, 0, -0.8); gluCylinder(q, 0.9, 0.6, 1.6, 16, 4); break;
        case 5: gluDisk(q, 0.5, 1.3, 24, 3); break;
        case 6: gluPartialDisk(q, 0.0, 1.3, 16, 2, 30, 250); break;
        case 7: gluQuadricDrawStyle(q, GLU_LINE); gluPartialDisk(q, 0.4, 1.3, 10, 3, -45, -120); break;
        case 8: gluQuadricOrientation(q, GLU_INSIDE); glEnable(GL_CULL_FACE); gluSphere(q, 1.2, 16, 10); glDisable(GL_CULL_FACE); break;
        }
    }
    gluDeleteQuadric(q);
}

/* Edge flags: in GL_LINE and GL_POINT polygon modes only boundary edges (and their first
 * vertices) are drawn; glEdgeFlag between glBegin and glEnd marks the edge each vertex starts. */
static void edge_flags(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glPointSize(3.0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glViewport(0, 0, 100, 100);
    glColor3f(1.0f, 0.8f, 0.2f);
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_TRUE); glVertex2d(1.2, 1.3); glVertex2d(8.7, 1.1);
    glEdgeFlag(GL_FALSE); glVertex2d(8.9, 8.8);
    glVertex2d(1.2, 1.3);
    glEdgeFlag(GL_TRUE); glVertex2d(8.9, 8.8); glVertex2d(1.1, 8.6);
    glEnd();
    glViewport(100, 0, 100, 100);
    glColor3f(0.3f, 0.7f, 1.0f);
    glBegin(GL_POLYGON);
    glEdgeFlag(GL_TRUE); glVertex2d(5.0, 0.8);
    glEdgeFlag(GL_FALSE); glVertex2d(9.1, 4.0);
    glEdgeFlag(GL_TRUE); glVertex2d(7.6, 9.0); glVertex2d(2.4, 9.1);
    glEdgeFlag(GL_FALSE); glVertex2d(0.9, 4.2);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glColor3f(1.0f, 0.3f, 1.0f);
    glBegin(GL_QUADS);
    glEdgeFlag(GL_TRUE); glVertex2d(3.5, 3.4);
    glEdgeFlag(GL_FALSE); glVertex2d(6.5, 3.6);
    glEdgeFlag(GL_TRUE); glVertex2d(6.4, 6.5);
    glEdgeFlag(GL_FALSE); glVertex2d(3.6, 6.4);
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void lit_square(int cell) {
    glViewport(50 * (cell % 4), 50 * (1 - cell / 4), 50, 50);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectd(-0.8, -0.8, 0.8, 0.8);
}

/* glColorMaterial as Mesa applies it: when the current colour is copied into which material
 * colour, and what glMaterial may change meanwhile. Each cell's square shows the state after
 * the calls before it. */
static void color_material(void) {
    static const GLfloat half[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const GLfloat grey[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    static const float quad[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    /* 0: a diffuse set by glMaterial before enabling survives the enable. */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, half);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    lit_square(0);
    /* 1: glColor while enabled sets it. */
    glColor3f(0.3f, 0.6f, 0.9f);
    lit_square(1);
    /* 2: disabled, the material keeps the last colour; glMaterial works again. */
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, grey);
    lit_square(2);
    /* 3: enabling copies the current colour; changing the mode copies it again. */
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor3f(0.3f, 0.1f, 0.1f);
    lit_square(3);
    /* 4: glMaterial of the tracked colour is ignored while enabled. */
    glMaterialfv(GL_FRONT, GL_EMISSION, grey);
    lit_square(4);
    /* 5: per-vertex colours, emission following them. */
    glViewport(50, 0, 50, 50);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        glColor3fv(quad[k]);
        glVertex2d(k == 0 || k == 3 ? -0.8 : 0.8, k < 2 ? -0.8 : 0.8);
    }
    glEnd();
    /* 6: the material keeps the last vertex's colour. */
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.0f, 0.0f, 0.0f);
    lit_square(6);
    /* 7: the default mode, AMBIENT_AND_DIFFUSE, for both faces, two-sided, seen from the back. */
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.5f, 0.2f);
    glViewport(150, 0, 50, 50);
    glNormal3f(0.0f, 0.0f, -1.0f);
    glRectd(0.8, -0.8, -0.8, 0.8);
}

/* The fragment operations OpenGL 1.1-1.4 added: glColorMask (also on glClear), glLogicOp,
 * glBlendEquation, glBlendColor; the projection given as a transposed matrix. */
static void fragment_ops(void) {
    static const GLdouble ortho_rows[16] = {0.2, 0, 0, -1, 0, 0.2, 0, -1, 0, 0, -1, 0, 0, 0, 0, 1};
    static const GLfloat shift_rows[16] = {1, 0, 0, 0.5f, 0, 1, 0, 0.5f, 0, 0, 1, 0, 0, 0, 0, 1};
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadTransposeMatrixd(ortho_rows);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glMultTransposeMatrixf(shift_rows);
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < 10; i++) {
        int x = 50 * (i % 5), y = 50 * (1 - i / 5);
        glViewport(x, y, 50, 50);
        glScissor(x, y, 50, 50);
        glBegin(GL_POLYGON);
        glColor4f(1.0f, 0.2f, 0.2f, 0.3f); glVertex2d(0.0, 0.0);
        glColor4f(0.2f, 1.0f, 0.2f, 0.9f); glVertex2d(9.0, 0.0);
        glColor4f(0.3f, 0.4f, 1.0f, 0.6f); glVertex2d(9.0, 9.0);
        glColor4f(1.0f, 1.0f, 0.2f, 0.1f); glVertex2d(0.0, 9.0);
        glEnd();
        switch (i) {
        case 0: glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE); break;
        case 1: glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_XOR); break;
        case 2: glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_AND_REVERSE); break;
        case 3: glEnable(GL_COLOR_LOGIC_OP); glLogicOp(GL_INVERT); break;
        case 4: glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE); glBlendEquation(GL_FUNC_SUBTRACT); break;
        case 5: glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE); glBlendEquation(GL_FUNC_REVERSE_SUBTRACT); break;
        case 6: glEnable(GL_BLEND); glBlendEquation(GL_MIN); break;
        case 7: glEnable(GL_BLEND); glBlendEquation(GL_MAX); break;
        case 8: glEnable(GL_BLEND); glBlendColor(0.2f, 0.5f, 0.8f, 0.25f); glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR); break;
        case 9: glEnable(GL_BLEND); glBlendColor(0.2f, 0.5f, 0.8f, 0.25f); glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA); break;
        }
        glColor4f(0.8f, 0.4f, 0.2f, 0.6f);
        glRectd(2.0, 2.0, 7.0, 5.0);
        if (i == 0) {
            glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
            glScissor(x + 5, y + 35, 40, 10);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ZERO);
    }
    glDisable(GL_SCISSOR_TEST);
}

/* A smooth quad split as Mesa splits it: immediate mode along v0-v2, compiled into a display
 * list along v1-v3 (llvmpipe). */
static void quad_lists(void) {
    static const float colour[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    static const double corner[4][2] = {{0.5, 0.5}, {9.5, 0.5}, {9.5, 9.5}, {0.5, 9.5}};
    GLuint list = glGenLists(1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) { glColor3fv(colour[k]); glVertex2dv(corner[k]); }
    glEnd();
    glEndList();
    glViewport(0, 0, 50, 50);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) { glColor3fv(colour[k]); glVertex2dv(corner[k]); }
    glEnd();
    glViewport(50, 0, 50, 50);
    glCallList(list);
    glDeleteLists(list, 1);
}

/* glPushAttrib/glPopAttrib of single groups, nested, of everything, and inside a display list;
 * each cell draws under the changed state, then under the restored one. */
static void attrib_cell(int i) { glViewport(50 * i, 0, 50, 100); }

static void attrib_stack(void) {
    GLuint list = glGenLists(1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glLineWidth(3.0f);
    glColor3f(1.0f, 0.5f, 0.1f);
    /* 0: line width and colour. */
    attrib_cell(0);
    glPushAttrib(GL_LINE_BIT | GL_CURRENT_BIT);
    glLineWidth(1.0f); glColor3f(0.2f, 0.4f, 1.0f);
    glBegin(GL_LINES); glVertex2d(1.0, 16.0); glVertex2d(9.0, 18.0); glEnd();
    glPopAttrib();
    glBegin(GL_LINES); glVertex2d(1.0, 12.0); glVertex2d(9.0, 14.0); glEnd();
    /* 1: enables. */
    attrib_cell(1);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectd(1.0, 11.0, 9.0, 19.0);
    glPopAttrib();
    glRectd(1.0, 1.0, 9.0, 9.0);
    /* 2: polygon state, and the colour buffer's, nested. */
    attrib_cell(2);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.3f, 0.3f, 0.9f);
    glRectd(1.0, 11.0, 9.0, 19.0);
    glPopAttrib();
    glRectd(2.0, 12.0, 8.0, 18.0);
    glPopAttrib();
    glRectd(2.0, 2.0, 8.0, 8.0);
    /* 3: everything, inside a display list: viewport, transform, lighting, fog. */
    attrib_cell(3);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glViewport(150, 50, 25, 25);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_END, 2.0f);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex2d(1.0, 1.0); glVertex2d(9.0, 1.0);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex2d(5.0, 9.0);
    glEnd();
    glPopAttrib();
    glEndList();
    glCallList(list);
    /* glMatrixMode (GL_MODELVIEW) and the viewport are restored; the projection the list
     * loaded stays, as matrices are no attribute. */
    glTranslated(0.0, -0.5, 0.0);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.2f); glVertex2d(1.0, 1.0); glVertex2d(9.0, 1.0);
    glColor3f(0.2f, 0.9f, 0.2f); glVertex2d(5.0, 4.0);
    glEnd();
    glDeleteLists(list, 1);
}

/* Client arrays in every form OpenGL 1.1 has: interleaved formats (colour bytes, normals,
 * texture coordinates skipped), short vertices with a stride, byte normals, an edge-flag array
 * in line mode, glDrawRangeElements, glPushClientAttrib of the arrays, glGetPointerv. */
static void client_arrays(void) {
    static const struct { GLubyte c[4]; GLfloat v[3]; } c4ub_v3f[4] = {
        {{255, 40, 40, 255}, {0.5f, 0.5f, 0.0f}}, {{40, 255, 40, 255}, {4.5f, 0.8f, 0.0f}},
        {{40, 40, 255, 255}, {4.2f, 4.6f, 0.0f}}, {{255, 255, 40, 255}, {0.7f, 4.4f, 0.0f}}};
    static const GLfloat n3f_v3f[] = {0, 0, 1, 5.5f, 0.5f, 0,  0.6f, 0, 0.8f, 9.5f, 0.5f, 0,
                                      0, 0.6f, 0.8f, 9.5f, 4.5f, 0,  -0.6f, 0, 0.8f, 5.5f, 4.5f, 0};
    static const GLfloat t2f_c3f_v3f[] = {0, 0, 1, 0.5f, 0, 0.5f, 5.5f, 0,  1, 0, 0, 1, 0.5f, 4.5f, 5.5f, 0,
                                          1, 1, 0.5f, 0, 1, 2.5f, 9.5f, 0};
    static const struct { GLshort xy[2]; GLbyte n[3]; GLubyte edge; } stridden[4] = {
        {{6, 6}, {0, 0, 127}, 1}, {{9, 6}, {0, 0, 127}, 0}, {{9, 9}, {0, 90, 90}, 1}, {{6, 9}, {90, 0, 90}, 0}};
    static const GLushort order[6] = {0, 1, 2, 0, 2, 3};
    GLvoid *p = NULL;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 10, 0, 10);
    glInterleavedArrays(GL_C4UB_V3F, 0, c4ub_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glInterleavedArrays(GL_N3F_V3F, 0, n3f_v3f);
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, order);
    glDisable(GL_LIGHTING);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glInterleavedArrays(GL_T2F_C3F_V3F, 0, t2f_c3f_v3f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPopClientAttrib();
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    if (p != (GLvoid *)&n3f_v3f[3]) fprintf(stderr, "client_arrays: glGetPointerv %p\n", p);
    glDisableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_SHORT, sizeof stridden[0], stridden[0].xy);
    glNormalPointer(GL_BYTE, sizeof stridden[0], stridden[0].n);
    glEdgeFlagPointer(sizeof stridden[0], &stridden[0].edge);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEnable(GL_LIGHTING);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawArrays(GL_POLYGON, 0, 4);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* Evaluators: a cubic Bézier curve with a colour map drawn by glEvalMesh1 and its control
 * points by glEvalCoord1, a lit bicubic patch with GL_AUTO_NORMAL by glEvalMesh2 (fill), and
 * a coloured patch by glEvalMesh2 (line) and glEvalPoint2. */
static void evaluators(void) {
    static const GLfloat curve[4][3] = {{-4.5f, -1.5f, 0}, {-3.5f, 1.8f, 0}, {-1.5f, -1.8f, 0}, {-0.5f, 1.5f, 0}};
    static const GLfloat curve_colour[2][4] = {{1, 0.2f, 0.2f, 1}, {0.2f, 0.4f, 1, 1}};
    static const GLfloat light[4] = {0.3f, 0.6f, 1.0f, 0.0f};
    static const GLfloat patch_colour[2][2][4] = {{{1, 1, 0, 1}, {0, 1, 1, 1}}, {{1, 0, 1, 1}, {1, 1, 1, 1}}};
    GLfloat patch[4][4][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = -1.5f + i;
            patch[i][j][1] = -1.5f + j;
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 2.0f : -0.5f * (i % 3);
        }
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-5, 5, -2.5, 2.5, -5, 5);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    /* The curve: 30 segments, colour from red to blue; then its control points. */
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &curve_colour[0][0]);
    glEnable(GL_MAP1_VERTEX_3); glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(30, 0, 1);
    glLineWidth(2);
    glEvalMesh1(GL_LINE, 0, 30);
    glPointSize(5);
    glDisable(GL_MAP1_COLOR_4);
    glColor3f(1, 1, 0.3f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 8; i++) glEvalCoord1f(i / 8.0f);
    glEnd();
    glDisable(GL_MAP1_VERTEX_3);
    /* The lit patch, filled, its normals from the map. */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_AUTO_NORMAL); glEnable(GL_NORMALIZE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(12, 0, 1, 10, 0, 1);
    glPushMatrix(); glTranslated(1.2, 0, 0); glRotated(-130, 1, 0, 0); glRotated(20, 0, 0, 1); glScaled(0.7, 0.7, 0.7);
    glEvalMesh2(GL_FILL, 0, 12, 0, 10);
    glPopMatrix();
    glDisable(GL_LIGHTING); glDisable(GL_AUTO_NORMAL);
    /* The coloured patch as lines, and grid points on top. */
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &patch_colour[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glLineWidth(1);
    glPushMatrix(); glTranslated(3.8, 0, 0); glRotated(-40, 1, 0, 0); glScaled(0.45, 0.6, 0.6);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int j = 0; j <= 6; j += 2) for (int i = 0; i <= 8; i += 2) glEvalPoint2(i, j);
    glEnd();
    glPopMatrix();
    glDisable(GL_MAP2_COLOR_4); glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_DEPTH_TEST); glDisable(GL_NORMALIZE);
    glLineWidth(1); glPointSize(1);
}

/* Selection: named objects (a quad, a triangle, a line, a point, a nested pair, a culled
 * quad) selected in the whole window and picked through gluPickMatrix at two places; the hit
 * records are printed to OUT_PREFIX-selection.txt and the scene drawn for the picture. */
static void select_scene(void) {
    glLoadName(1);
    glBegin(GL_QUADS); glVertex3d(10, 10, -0.5); glVertex3d(60, 10, -0.5); glVertex3d(60, 60, 0.2); glVertex3d(10, 60, 0.2); glEnd();
    glLoadName(2);
    glBegin(GL_TRIANGLES); glVertex3d(40, 30, 0.6); glVertex3d(120, 40, -0.3); glVertex3d(70, 90, 0.1); glEnd();
    glPushName(20);
    glBegin(GL_LINES); glVertex3d(130, 10, 0.9); glVertex3d(190, 80, -0.9); glEnd();
    glLoadName(21);
    glBegin(GL_POINTS); glVertex3d(150, 70, 0.0); glEnd();
    glPopName();
    glLoadName(3);
    glEnable(GL_CULL_FACE);
    glBegin(GL_QUADS); glVertex3d(150, 20, 0); glVertex3d(150, 50, 0); glVertex3d(180, 50, 0); glVertex3d(180, 20, 0); glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(4);
    glRectd(250, 10, 300, 50); /* outside the window */
}

static void selection(const char *prefix) {
    static GLuint hits[256];
    GLint viewport[4];
    char path[512];
    snprintf(path, sizeof path, "%s-selection.txt", prefix);
    FILE *f = fopen(path, "w");
    if (!f) return;
    glGetIntegerv(GL_VIEWPORT, viewport);
    for (int pick = 0; pick < 3; pick++) {
        glSelectBuffer(256, hits);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(0);
        glMatrixMode(GL_PROJECTION); glLoadIdentity();
        if (pick == 1) gluPickMatrix(50, 50, 6, 6, viewport);
        if (pick == 2) gluPickMatrix(150, 70, 4, 4, viewport);
        glOrtho(0, 200, 0, 100, -1, 1);
        glMatrixMode(GL_MODELVIEW); glLoadIdentity();
        select_scene();
        GLint n = glRenderMode(GL_RENDER);
        fprintf(f, "pick %d: %d hits\n", pick, n);
        for (GLint h = 0, k = 0; h < n; h++) {
            GLuint names = hits[k];
            fprintf(f, "  %u names, z %u..%u:", names, hits[k + 1], hits[k + 2]);
            for (GLuint i = 0; i < names; i++) fprintf(f, " %u", hits[k + 3 + i]);
            fprintf(f, "\n");
            k += 3 + names;
        }
    }
    fclose(f);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.9f, 0.8f, 0.3f);
    glPointSize(3);
    select_scene();
    glPointSize(1);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(250, 100)) return 1; modes(); if (!save(argv[1], "modes")) return 1;
    if (!fresh(200, 200)) return 1; polygon_modes(); if (!save(argv[1], "polygon_modes")) return 1;
    if (!fresh(200, 100)) return 1; depth_funcs(); if (!save(argv[1], "depth_funcs")) return 1;
    if (!fresh(200, 120)) return 1; sizes(); if (!save(argv[1], "sizes")) return 1;
    if (!fresh(200, 200)) return 1; matrix_stack(); if (!save(argv[1], "matrix_stack")) return 1;
    if (!fresh(240, 120)) return 1; projections(); if (!save(argv[1], "projections")) return 1;
    if (!fresh(200, 200)) return 1; display_lists(); if (!save(argv[1], "display_lists")) return 1;
    if (!fresh(200, 200)) return 1; vertex_arrays(); if (!save(argv[1], "vertex_arrays")) return 1;
    if (!fresh(200, 200)) return 1; blending(); if (!save(argv[1], "blending")) return 1;
    if (!fresh(200, 200)) return 1; two_sided(); if (!save(argv[1], "two_sided")) return 1;
    if (!fresh(200, 200)) return 1; pixels(); if (!save(argv[1], "pixels")) return 1;
    if (!fresh(200, 100)) return 1; alpha_test(); if (!save(argv[1], "alpha_test")) return 1;
    if (!fresh(200, 200)) return 1; pixel_formats(); if (!save(argv[1], "pixel_formats")) return 1;
    if (!fresh(200, 200)) return 1; read_formats(); if (!save(argv[1], "read_formats")) return 1;
    if (!fresh(200, 200)) return 1; copy_pixels(); if (!save(argv[1], "copy_pixels")) return 1;
    if (!fresh(240, 100)) return 1; fog(); if (!save(argv[1], "fog")) return 1;
    if (!fresh(200, 200)) return 1; clip_planes(); if (!save(argv[1], "clip_planes")) return 1;
    if (!fresh(200, 200)) return 1; stencil(); if (!save(argv[1], "stencil")) return 1;
    if (!fresh_accum(200, 100, 16)) return 1; accum(); if (!save(argv[1], "accum")) return 1;
    if (!fresh_accum(200, 100, 16)) return 1; depth_of_field(); if (!save(argv[1], "depth_of_field")) return 1;
    if (!fresh(200, 100)) return 1; polygon_offset(); if (!save(argv[1], "polygon_offset")) return 1;
    if (!fresh(240, 240)) return 1; quadrics(); if (!save(argv[1], "quadrics")) return 1;
    if (!fresh(200, 100)) return 1; edge_flags(); if (!save(argv[1], "edge_flags")) return 1;
    if (!fresh(200, 100)) return 1; color_material(); if (!save(argv[1], "color_material")) return 1;
    if (!fresh(250, 100)) return 1; fragment_ops(); if (!save(argv[1], "fragment_ops")) return 1;
    if (!fresh(100, 50)) return 1; quad_lists(); if (!save(argv[1], "quad_lists")) return 1;
    if (!fresh(200, 100)) return 1; attrib_stack(); if (!save(argv[1], "attrib_stack")) return 1;
    if (!fresh(100, 100)) return 1; client_arrays(); if (!save(argv[1], "client_arrays")) return 1;
    if (!fresh(250, 125)) return 1; evaluators(); if (!save(argv[1], "evaluators")) return 1;
    if (!fresh(200, 100)) return 1; selection(argv[1]); if (!save(argv[1], "selection")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
