/* The course's OpenGL exercises drawn offscreen by Mesa (OSMesa), the references for
 * crates/grafika/tests/gl_reference.rs. tests/images/gl/make_references.sh runs it.
 * Usage: gl_exercises OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each exercise) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <math.h>

#define S 200
static GLubyte buffer[256 * 256 * 4]; /* the largest window: 256 × 256 */

static int w = S, h = S;

static void save(const char *prefix, const char *name) {
    char path[512];
    snprintf(path, sizeof path, "%s-%s.ppm", prefix, name);
    FILE *f = fopen(path, "wb");
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        for (int x = 0; x < w; x++) fwrite(&buffer[(y * w + x) * 4], 1, 3, f);
    fclose(f);
}

/* A fresh w × h drawable in GL's initial state for the next exercise, with a stencil buffer
 * of `stencil` bits. */
static OSMesaContext fresh_stencil(OSMesaContext old, int width, int height, int stencil) {
    if (old) OSMesaDestroyContext(old);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, stencil, 0, NULL);
    w = width; h = height;
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "OSMesa failed\n"); return NULL; }
    glViewport(0, 0, w, h);
    return ctx;
}

static OSMesaContext fresh(OSMesaContext old, int width, int height) {
    return fresh_stencil(old, width, height, 0);
}

/* Shadows: the course's programs' own drawing (tests/c/exercises/shadows.h). */
#include "exercises/shadows.h"

/* Slides 70-74: the midpoint circle, written here independently of grafika's Rust version. */
static void circle_points(int cx, int cy, int x, int y) {
    int pts[8][2] = {{x, y}, {y, x}, {y, -x}, {x, -y}, {-x, -y}, {-y, -x}, {-y, x}, {-x, y}};
    for (int i = 0; i < 8; i++) glVertex2i(cx + pts[i][0], cy + pts[i][1]);
}

static void midpoint_circle(int cx, int cy, int r) {
    int x = 0, y = r, d = 1 - r;
    circle_points(cx, cy, x, y);
    while (y > x) {
        if (d < 0) { d += 2 * x + 3; x++; }
        else { d += 2 * (x - y) + 5; x++; y--; }
        circle_points(cx, cy, x, y);
    }
}

/* The die of side 2: normal, the face's two axes, pips, colour. Opposite faces add up to 7. */
static const double faces[6][3][3] = {
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
};
static const int face_pips[6] = {1, 6, 2, 5, 3, 4};
static const float face_rgb[6][3] = {
    {0.95f, 0.3f, 0.25f}, {0.3f, 0.75f, 0.95f}, {0.95f, 0.85f, 0.3f},
    {0.55f, 0.35f, 0.85f}, {0.35f, 0.85f, 0.4f}, {0.95f, 0.6f, 0.2f},
};

static void face_vertex(int f, double s, double t, double lift) {
    double p[3];
    for (int k = 0; k < 3; k++)
        p[k] = faces[f][0][k] * (1.0 + lift) + faces[f][1][k] * s + faces[f][2][k] * t;
    glVertex3d(p[0], p[1], p[2]);
}

static void draw_die(void) {
    const double D = 0.5;
    static const double at[7][6][2] = {
        {{0}}, {{0, 0}}, {{-D, -D}, {D, D}}, {{-D, -D}, {0, 0}, {D, D}},
        {{-D, -D}, {D, -D}, {-D, D}, {D, D}}, {{-D, -D}, {D, -D}, {0, 0}, {-D, D}, {D, D}},
        {{-D, -D}, {D, -D}, {-D, 0}, {D, 0}, {-D, D}, {D, D}},
    };
    static const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int f = 0; f < 6; f++) {
        glNormal3d(faces[f][0][0], faces[f][0][1], faces[f][0][2]);
        glColor3f(face_rgb[f][0], face_rgb[f][1], face_rgb[f][2]);
        glBegin(GL_QUADS);
        for (int i = 0; i < 4; i++) face_vertex(f, corners[i][0], corners[i][1], 0.0);
        glEnd();
        glColor3f(0.1f, 0.1f, 0.1f);
        for (int p = 0; p < face_pips[f]; p++) {
            glBegin(GL_POLYGON);
            for (int k = 0; k < 12; k++) {
                double a = 2.0 * M_PI * k / 12.0;
                face_vertex(f, at[face_pips[f]][p][0] + 0.17 * cos(a), at[face_pips[f]][p][1] + 0.17 * sin(a), 0.01);
            }
            glEnd();
        }
    }
}

static void die_view(void) {
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(30.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); gluLookAt(4, 3, 5, 0, 0, 0, 0, 1, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* Slide 446's HSV to RGB (hexcone), s and v in [0, 1], h in degrees. */
static void hsv_to_rgb(double h, double s, double v, double rgb[3]) {
    if (s == 0.0) { rgb[0] = rgb[1] = rgb[2] = v; return; }
    h = fmod(h, 360.0) / 60.0;
    double sector = floor(h), f = h - sector;
    double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    double table[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    for (int k = 0; k < 3; k++) rgb[k] = table[(int)sector % 6][k];
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    OSMesaContext ctx = fresh(NULL, S, S);
    if (!ctx) return 1;
    /* Slide 110: the Gouraud triangle (init and display as in the slides). */
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0.0, 200.0, 0.0, 200.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3d(1.0, 0.0, 0.0); glVertex3d(5.0, 5.0, 0.0);
    glColor3d(0.0, 0.0, 1.0); glVertex3d(195.0, 5.0, 0.0);
    glColor3d(0.0, 1.0, 0.0); glVertex3d(100.0, 195.0, 0.0);
    glEnd();
    glFlush();
    save(argv[1], "gouraud_triangle");

    /* Slides 32-37: three points in a 100 × 100 window. */
    if (!(ctx = fresh(ctx, 100, 100))) return 1;
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 100, 0, 100);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glColor3f(1.0, 0.0, 0.0); glVertex2i(10, 10);
    glColor3f(0.0, 1.0, 0.0); glVertex2i(50, 10);
    glColor3f(0.0, 0.0, 1.0); glVertex2i(30, 80);
    glEnd();
    glFlush();
    save(argv[1], "three_points");

    /* Slide 111: GL_POLYGON. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    glVertex3d(0, 100, 0); glVertex3d(50, 100, 0); glVertex3d(100, 50, 0); glVertex3d(100, 0, 0); glVertex3d(0, 0, 0);
    glEnd();
    glFlush();
    save(argv[1], "polygon");

    /* Slides 57-61: a 5-pixel line from red to blue (slide 58's glClearColor(GL_COLOR_BUFFER_BIT)
     * is the course's slip for glClear). */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(5.0);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    glColor3d(1.0, 0.0, 0.0); glVertex2d(0.0, 0.0);
    glColor3d(0.0, 0.0, 1.0); glVertex2d(200.0, 200.0);
    glEnd();
    glFlush();
    save(argv[1], "line");

    /* Slide 78: the midpoint circle through GL_POINTS. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 0.0, 0.0);
    glBegin(GL_POINTS);
    midpoint_circle(100, 100, 80);
    glEnd();
    glFlush();
    save(argv[1], "midpoint_circle");

    /* Slide 149: a pentagon, each side with its own line stipple. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 0.0, 0.0);
    glLineWidth(2.0);
    glEnable(GL_LINE_STIPPLE);
    {
        static const int factor[5] = {1, 1, 1, 2, 3};
        static const GLushort pattern[5] = {0x0101, 0x00FF, 0x1C47, 0x3F07, 0xAAAA};
        for (int i = 0; i < 5; i++) {
            double a0 = M_PI / 2 + 2.0 * M_PI * i / 5.0, a1 = M_PI / 2 + 2.0 * M_PI * (i + 1) / 5.0;
            glLineStipple(factor[i], pattern[i]);
            glBegin(GL_LINES);
            glVertex2d(100.0 + 80.0 * cos(a0), 100.0 + 80.0 * sin(a0));
            glVertex2d(100.0 + 80.0 * cos(a1), 100.0 + 80.0 * sin(a1));
            glEnd();
        }
    }
    glDisable(GL_LINE_STIPPLE);
    glFlush();
    save(argv[1], "stippled_pentagon");

    /* Slide 229: the die in perspective. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    die_view();
    draw_die();
    glFlush();
    save(argv[1], "die");

    /* Slide 378: the die lit, in its own colours. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    die_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat position[] = {2, 5, 3, 0}, ambient[] = {0.3f, 0.3f, 0.3f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    }
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    draw_die();
    glFlush();
    save(argv[1], "lit_die");

    /* Slide 447: a rainbow of twelve smooth quad-strip rings, colours from HSV. */
    if (!(ctx = fresh(ctx, S, S))) return 1;
    glClearColor(0.55, 0.75, 0.95, 0.0);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 200, 0, 200);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    for (int i = 0; i < 12; i++) {
        double r[2], rgb[2][3];
        for (int j = 0; j < 2; j++) {
            double t = (double)(i + j) / 12.0;
            r[j] = 95.0 + (55.0 - 95.0) * t;
            hsv_to_rgb(270.0 * t, 1.0, 1.0, rgb[j]);
        }
        glBegin(GL_QUAD_STRIP);
        for (int k = 0; k <= 36; k++) {
            double a = M_PI * k / 36.0;
            for (int j = 0; j < 2; j++) {
                glColor3f((float)rgb[j][0], (float)rgb[j][1], (float)rgb[j][2]);
                glVertex2d(100.0 + r[j] * cos(a), 20.0 + r[j] * sin(a));
            }
        }
        glEnd();
    }
    glFlush();
    save(argv[1], "rainbow");

    /* Slides 230-233: the animation's frame 10, i.e. its display after nine 5° timer ticks, in a
     * 240 × 200 window after reshape (GLUT's loop is not needed to draw one frame). */
    if (!(ctx = fresh(ctx, 240, 200))) return 1;
    glViewport(0, 0, 240, 200);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(-100.0 * 240 / 200, 100.0 * 240 / 200, -100, 100);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClearColor(0.1, 0.1, 0.2, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glRotated(45.0, 0, 0, 1);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex2d(-60, -60);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex2d(60, -60);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex2d(60, 60);
    glColor3f(1.0f, 1.0f, 0.2f); glVertex2d(-60, 60);
    glEnd();
    glPopMatrix();
    glFlush();
    save(argv[1], "animation");

    /* Slides 383-384: projected shadows; 396-397: shadow volumes (8-bit stencil). */
    if (!(ctx = fresh_stencil(ctx, S, S, 8))) return 1;
    projected_shadow_display();
    save(argv[1], "projected_shadow");
    if (!(ctx = fresh_stencil(ctx, S, S, 8))) return 1;
    shadow_volume_display();
    save(argv[1], "shadow_volume");
    OSMesaDestroyContext(ctx);
    return 0;
}
