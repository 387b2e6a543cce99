/* The course's OpenGL exercises drawn offscreen by Mesa (OSMesa), the references for
 * crates/grafika/tests/gl_reference.rs. tests/images/gl/make_references.sh runs it.
 * Usage: gl_exercises OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each exercise) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>

#define S 200
static GLubyte buffer[S * S * 4];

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

/* A fresh w × h drawable in GL's initial state for the next exercise. */
static OSMesaContext fresh(OSMesaContext old, int width, int height) {
    if (old) OSMesaDestroyContext(old);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    w = width; h = height;
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "OSMesa failed\n"); return NULL; }
    glViewport(0, 0, w, h);
    return ctx;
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
    OSMesaDestroyContext(ctx);
    return 0;
}
