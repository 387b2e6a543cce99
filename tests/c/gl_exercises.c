/* The course's OpenGL exercises drawn offscreen by Mesa (OSMesa), the references for
 * crates/grafika/tests/gl_reference.rs. tests/images/gl/make_references.sh runs it.
 * Usage: gl_exercises OUT_PREFIX   (writes OUT_PREFIX-gouraud_triangle.ppm) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>

#define S 200
static GLubyte buffer[S * S * 4];

static void save(const char *prefix, const char *name) {
    char path[512];
    snprintf(path, sizeof path, "%s-%s.ppm", prefix, name);
    FILE *f = fopen(path, "wb");
    fprintf(f, "P6\n%d %d\n255\n", S, S);
    for (int y = S - 1; y >= 0; y--)
        for (int x = 0; x < S; x++) fwrite(&buffer[(y * S + x) * 4], 1, 3, f);
    fclose(f);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S)) { fprintf(stderr, "OSMesa failed\n"); return 1; }
    /* Slide 110: the Gouraud triangle (init and display as in the slides). */
    glViewport(0, 0, S, S);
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
    OSMesaDestroyContext(ctx);
    return 0;
}
