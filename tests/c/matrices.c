/* OpenGL's and GLU's matrices as Mesa builds them: for many parameter sets, each call on an
 * identity matrix, read back with glGetDoublev. Output, one line per call:
 *   NAME p1 p2 ... : m0 m1 ... m15        (column-major, as glGetDoublev returns them)
 * tests/data/make_gl_matrices.sh runs it (OSMesa); crates/grafika/tests/gl_matrices.rs compares.
 * The parameter sets come from a fixed list and a small LCG, so the output is reproducible. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>

static unsigned long long state = 20261213ULL;
static double uniform(double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(state >> 11) / 9007199254740992.0;
}

static void dump(const char *name, const double *p, int n) {
    double m[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, m);
    printf("%s", name);
    for (int i = 0; i < n; i++) printf(" %.17g", p[i]);
    printf(" :");
    for (int i = 0; i < 16; i++) printf(" %.17g", m[i]);
    printf("\n");
}

int main(void) {
    static GLubyte buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "OSMesa context failed\n");
        return 1;
    }
    glMatrixMode(GL_MODELVIEW);
    for (int k = 0; k < 40; k++) {
        double l = uniform(-50, 0), r = l + uniform(0.5, 100), b = uniform(-50, 0), t = b + uniform(0.5, 100);
        double n = uniform(0.1, 10), f = n + uniform(0.5, 500);
        double p[6] = {l, r, b, t, n, f};
        glLoadIdentity(); glOrtho(l, r, b, t, -n, f); p[4] = -n; dump("ortho", p, 6); p[4] = n;
        glLoadIdentity(); glFrustum(l, r, b, t, n, f); dump("frustum", p, 6);
        glLoadIdentity(); gluOrtho2D(l, r, b, t); dump("ortho2d", p, 4);
        double q[4] = {uniform(5, 170), uniform(0.2, 4), n, f};
        glLoadIdentity(); gluPerspective(q[0], q[1], q[2], q[3]); dump("perspective", q, 4);
        double e[9] = {uniform(-20, 20), uniform(-20, 20), uniform(-20, 20), uniform(-5, 5), uniform(-5, 5), uniform(-5, 5),
                       uniform(-1, 1), uniform(0.2, 1), uniform(-1, 1)};
        glLoadIdentity(); gluLookAt(e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8]); dump("lookat", e, 9);
        double a[4] = {uniform(-720, 720), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        glLoadIdentity(); glRotated(a[0], a[1], a[2], a[3]); dump("rotate", a, 4);
        double d[3] = {uniform(-100, 100), uniform(-100, 100), uniform(-100, 100)};
        glLoadIdentity(); glTranslated(d[0], d[1], d[2]); dump("translate", d, 3);
        glLoadIdentity(); glScaled(d[0], d[1], d[2]); dump("scale", d, 3);
    }
    /* The course's and the red book's own examples. */
    double p1[4] = {60, 1.5, 1, 400};
    glLoadIdentity(); gluPerspective(60, 1.5, 1, 400); dump("perspective", p1, 4);
    double e1[9] = {0, 0, 2, 0, 0, 0, 0, 1, 0};
    glLoadIdentity(); gluLookAt(0, 0, 2, 0, 0, 0, 0, 1, 0); dump("lookat", e1, 9);
    double o1[4] = {0, 200, 0, 200};
    glLoadIdentity(); gluOrtho2D(0, 200, 0, 200); dump("ortho2d", o1, 4);
    double r1[4] = {90, 0, 0, 1};
    glLoadIdentity(); glRotated(90, 0, 0, 1); dump("rotate", r1, 4);
    OSMesaDestroyContext(ctx);
    return 0;
}
