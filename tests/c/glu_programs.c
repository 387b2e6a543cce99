/* GLU programs drawn offscreen by Mesa (OSMesa) with Debian's libGLU: the references for
 * crates/grafika/tests/gl_programs/glu_tess.rs and glu_nurbs.rs, which make the same drawings.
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

/* The NURBS surface of nurbs_surface and nurbs_outline: 7 × 5 control points of a bumpy sheet,
 * cubic along u (knots 0 0 0 0 1 2 3 4 4 4 4: four Bézier pieces), quadratic along v (knots
 * 0 0 0 1 2 3 3 3: three pieces), x in [-3, 3], y in [-2, 2]. */
static GLfloat sheet[7][5][3];
static GLfloat sheet_u[11] = {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4};
static GLfloat sheet_v[8] = {0, 0, 0, 1, 2, 3, 3, 3};

static void make_sheet(void) {
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 5; j++) {
            sheet[i][j][0] = -3 + i;
            sheet[i][j][1] = -2 + j;
            sheet[i][j][2] = ((i + j) % 3 == 0 ? 1.2f : -0.6f) * (float)((i * 7 + j * 3) % 5) / 4;
        }
}

/* The trimming loops in the domain [0, 4] × [0, 3]: the border counter-clockwise (a
 * piecewise-linear curve), a rational quadratic circle of radius 0.6 about (1.2, 1.5) clockwise
 * (GLU_MAP1_TRIM_3: a hole) and a triangle clockwise made of a piecewise-linear piece and a
 * cubic NURBS piece. */
static void trims(GLUnurbs *n) {
    static GLfloat border[5][2] = {{0, 0}, {4, 0}, {4, 3}, {0, 3}, {0, 0}};
    static GLfloat circle[9][3];
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static GLfloat tri_line[3][2] = {{3.5f, 0.6f}, {2.5f, 0.6f}, {3.0f, 1.6f}};
    static GLfloat tri_curve[4][2] = {{3.0f, 1.6f}, {3.3f, 1.4f}, {3.6f, 1.0f}, {3.5f, 0.6f}};
    static GLfloat cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    const float s = (float)M_SQRT1_2;
    /* corners and edge midpoints of the square about the circle, clockwise from +x */
    static const float dirs[9][3] = {{1, 0, 1}, {1, -1, 0}, {0, -1, 1}, {-1, -1, 0}, {-1, 0, 1},
                                     {-1, 1, 0}, {0, 1, 1}, {1, 1, 0}, {1, 0, 1}};
    for (int k = 0; k < 9; k++) {
        float wt = dirs[k][2] ? 1 : s;
        circle[k][0] = (1.2f + 0.6f * dirs[k][0]) * wt;
        circle[k][1] = (1.5f + 0.6f * dirs[k][1]) * wt;
        circle[k][2] = wt;
    }
    gluBeginTrim(n);
    gluPwlCurve(n, 5, &border[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluNurbsCurve(n, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluPwlCurve(n, 3, &tri_line[0][0], 2, GLU_MAP1_TRIM_2);
    gluNurbsCurve(n, 8, cubic_knots, 2, &tri_curve[0][0], 4, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
}

static void nurbs_view(void) {
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-1.1, 1.1, -0.75, 0.75, 2, 12);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glTranslatef(0, 0, -7); glRotatef(-50, 1, 0, 0); glRotatef(20, 0, 0, 1);
}

/* The surface, lit (GL_AUTO_NORMAL), sampling tolerance 2 pixels: trimmed (nurbs_surface)
 * or not (nurbs_sheet). */
static void nurbs_surface(int trimmed) {
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1}, specular[4] = {0.6f, 0.6f, 0.6f, 1};
    static const GLfloat light[4] = {1, 2, 3, 0};
    make_sheet();
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    nurbs_view();
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL); glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
    GLUnurbs *n = gluNewNurbsRenderer();
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 2);
    gluBeginSurface(n);
    gluNurbsSurface(n, 11, sheet_u, 8, sheet_v, 5 * 3, 3, &sheet[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    if (trimmed) trims(n);
    gluEndSurface(n);
    gluDeleteNurbsRenderer(n);
}

/* NURBS curves, unlit: a rational circle (GL_MAP1_VERTEX_4) and an open cubic B-spline with
 * a colour curve beside it, at the default tolerance and at 5 pixels; then the sheet untrimmed
 * as GLU_OUTLINE_PATCH, small, in a corner. */
static void nurbs_curves(void) {
    static GLfloat circle[9][4];
    static GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    static GLfloat wave[8][3], wave_colours[8][4];
    static GLfloat wave_knots[12] = {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
    static const float dirs[9][3] = {{1, 0, 1}, {1, 1, 0}, {0, 1, 1}, {-1, 1, 0}, {-1, 0, 1},
                                     {-1, -1, 0}, {0, -1, 1}, {1, -1, 0}, {1, 0, 1}};
    for (int k = 0; k < 9; k++) {
        float wt = dirs[k][2] ? 1 : (float)M_SQRT1_2;
        circle[k][0] = dirs[k][0] * wt; circle[k][1] = dirs[k][1] * wt;
        circle[k][2] = 0; circle[k][3] = wt;
    }
    for (int k = 0; k < 8; k++) {
        wave[k][0] = -1 + 2 * k / 7.0f; wave[k][1] = (k % 2 ? 0.8f : -0.8f) * (k == 0 || k == 7 ? 0.3f : 1);
        wave[k][2] = 0;
        wave_colours[k][0] = k / 7.0f; wave_colours[k][1] = 1 - k / 7.0f; wave_colours[k][2] = 0.5f; wave_colours[k][3] = 1;
    }
    make_sheet();
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-4, 4, -3, 3, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    GLUnurbs *n = gluNewNurbsRenderer();
    for (int pass = 0; pass < 2; pass++) {
        if (pass) gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 5);
        glPushMatrix();
        glTranslatef(-2.6f + 2.4f * pass, 1.6f, 0);
        glColor3f(1, 1, 0.4f);
        gluBeginCurve(n);
        gluNurbsCurve(n, 12, circle_knots, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
        gluEndCurve(n);
        glTranslatef(0, -3, 0); glScalef(1.1f, 1, 1);
        gluBeginCurve(n);
        gluNurbsCurve(n, 12, wave_knots, 4, &wave_colours[0][0], 4, GL_MAP1_COLOR_4);
        gluNurbsCurve(n, 12, wave_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
        gluEndCurve(n);
        glPopMatrix();
    }
    glColor3f(0.6f, 0.9f, 1);
    glPushMatrix();
    glTranslatef(2.7f, 0, 0); glScalef(0.35f, 0.6f, 1);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    gluBeginSurface(n);
    gluNurbsSurface(n, 11, sheet_u, 8, sheet_v, 5 * 3, 3, &sheet[0][0][0], 4, 3, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    glPopMatrix();
    gluDeleteNurbsRenderer(n);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(300, 120)) return 1;
    tess_star();
    if (!save(argv[1], "tess_star")) return 1;
    if (!fresh(256, 176)) return 1;
    nurbs_surface(1);
    if (!save(argv[1], "nurbs_surface")) return 1;
    if (!fresh(256, 176)) return 1;
    nurbs_surface(0);
    if (!save(argv[1], "nurbs_sheet")) return 1;
    if (!fresh(256, 192)) return 1;
    nurbs_curves();
    if (!save(argv[1], "nurbs_curves")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
