/* Lit scenes rendered offscreen by Mesa (OSMesa) into binary PPMs, the references for
 * crates/grafika/tests/lit_reference.rs (which draws the same with grafika's pipeline).
 * tests/images/pipeline/make_references.sh builds and runs it with llvmpipe and softpipe.
 * Usage: lit_scenes OUT_PREFIX   (writes OUT_PREFIX-gouraud.ppm, -flat.ppm, -spot.ppm) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define S 256
static GLubyte buffer[S * S * 4];

static void sphere(int n) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            int ii[6] = {i, i + 1, i + 1, i, i + 1, i}, jj[6] = {j, j, j + 1, j, j + 1, j + 1};
            for (int v = 0; v < 6; v++) {
                double t = M_PI * ii[v] / n, f = 2 * M_PI * jj[v] / n;
                double x = sin(t) * cos(f), y = cos(t), z = sin(t) * sin(f);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
    glEnd();
}

static void save(const char *prefix, const char *name) {
    char path[512];
    snprintf(path, sizeof path, "%s-%s.ppm", prefix, name);
    FILE *f = fopen(path, "wb");
    fprintf(f, "P6\n%d %d\n255\n", S, S);
    for (int y = S - 1; y >= 0; y--)
        for (int x = 0; x < S; x++) fwrite(&buffer[(y * S + x) * 4], 1, 3, f);
    fclose(f);
}

static void setup(void) {
    glViewport(0, 0, S, S);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslated(0, 0, -3.2);
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_NORMALIZE);
    GLfloat amb[4] = {0.25f, 0.13f, 0.06f, 1}, dif[4] = {0.85f, 0.45f, 0.2f, 1}, spec[4] = {0.8f, 0.8f, 0.8f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, S, S)) { fprintf(stderr, "OSMesa failed\n"); return 1; }
    GLfloat key[4] = {-1, 1, 1.5f, 0};
    /* Gouraud-shaded sphere, one directional light. */
    setup();
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glShadeModel(GL_SMOOTH);
    sphere(24);
    glFinish(); save(argv[1], "gouraud");
    /* The same, flat. */
    setup();
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glShadeModel(GL_FLAT);
    sphere(12);
    glFinish(); save(argv[1], "flat");
    /* A spotlight on the sphere, with attenuation and a local viewer. */
    setup();
    GLfloat pos[4] = {0.3f, 0.8f, 2.0f, 1}, dir[3] = {-0.1f, -0.4f, -1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 6);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    sphere(40);
    glFinish(); save(argv[1], "spot");
    OSMesaDestroyContext(ctx);
    return 0;
}
