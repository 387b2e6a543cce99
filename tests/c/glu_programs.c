/* GLU programs drawn offscreen by Mesa (OSMesa) with Debian's libGLU: the references for
 * crates/grafika/tests/gl_programs/glu_tess.rs, which makes the same drawing.
 * tests/images/gl/make_references.sh runs it.
 * Usage: glu_programs OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each program) */
#include <GL/glu.h>
#include <math.h>
#include "osmesa_frame.h"

#ifndef CALLBACK
#define CALLBACK
#endif

static GLdouble made[64][3];
static int nmade;

static void CALLBACK combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out) {
    (void)data; (void)weight;
    GLdouble *v = made[nmade++ % 64];
    v[0] = coords[0]; v[1] = coords[1]; v[2] = coords[2];
    *out = v;
}

static void CALLBACK error(GLenum e) { fprintf(stderr, "tess error %s\n", gluErrorString(e)); }

/* One contour of `n` vertices. */
static void contour(GLUtesselator *t, GLdouble (*v)[3], int n) {
    gluTessBeginContour(t);
    for (int i = 0; i < n; i++) gluTessVertex(t, v[i], v[i]);
    gluTessEndContour(t);
}

/* A five-pointed star in one stroke (its centre winds twice) at (cx, cy), and a square with a
 * square hole, under each winding rule, filled; then the star's boundary only; then GLU 1.0's
 * calls for a polygon with a hole. */
static void tess_star(void) {
    static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                                    GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE,
                                    GLU_TESS_WINDING_ABS_GEQ_TWO};
    static const GLfloat colours[5][3] = {{1, 0.3f, 0.3f}, {0.3f, 1, 0.3f}, {0.3f, 0.5f, 1},
                                          {1, 1, 0.3f}, {1, 0.3f, 1}};
    static GLdouble star[5][5][3], box[5][8][3], outline[5][3];
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 300, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)glEnd);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)combine);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)error);
    for (int r = 0; r < 5; r++) {
        double cx = 30 + 60 * r, cy = 85;
        for (int k = 0; k < 5; k++) {
            double a = M_PI / 2 + k * 4 * M_PI / 5;
            star[r][k][0] = cx + 27.3 * cos(a); star[r][k][1] = cy + 27.3 * sin(a); star[r][k][2] = 0;
        }
        static const double sq[8][2] = {{-25, -25}, {25, -25}, {25, 25}, {-25, 25},
                                        {-12, -12}, {-12, 12}, {12, 12}, {12, -12}};
        for (int k = 0; k < 8; k++) {
            box[r][k][0] = cx + sq[k][0] + 0.3; box[r][k][1] = 30 + sq[k][1] + 0.3; box[r][k][2] = 0;
        }
        /* the hole's contour runs the other way for NEGATIVE to keep something: reversed */
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
        glColor3fv(colours[r]);
        gluTessBeginPolygon(t, NULL);
        contour(t, star[r], 5);
        gluTessEndPolygon(t);
        gluTessBeginPolygon(t, NULL);
        contour(t, box[r], 4);
        contour(t, box[r] + 4, 4);
        gluTessEndPolygon(t);
    }
    /* The boundary of the NONZERO star, as line loops, over it. */
    for (int k = 0; k < 5; k++) {
        outline[k][0] = star[1][k][0]; outline[k][1] = star[1][k][1]; outline[k][2] = 0;
    }
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    glColor3f(1, 1, 1);
    gluTessBeginPolygon(t, NULL);
    contour(t, outline, 5);
    gluTessEndPolygon(t);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    gluDeleteTess(t);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(300, 120)) return 1;
    tess_star();
    if (!save(argv[1], "tess_star")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
