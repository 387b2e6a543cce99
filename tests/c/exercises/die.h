/* The die of slides 229 and 378, shared by die.c and lit_die.c: a cube of side 2 about the
 * origin, each face a GL_QUADS square in its own colour with its normal, the pips dark 12-sided
 * polygons lifted 0.01 off the face so the depth test keeps them in front. Opposite faces add
 * up to seven. */
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Per face: outward normal, the two axes spanning the face. */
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
    int k;
    for (k = 0; k < 3; k++)
        p[k] = faces[f][0][k] * (1.0 + lift) + faces[f][1][k] * s + faces[f][2][k] * t;
    glVertex3d(p[0], p[1], p[2]);
}

static void draw_die(void) {
    const double D = 0.5;
    static const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const double at[7][6][2] = {
        {{0}}, {{0, 0}}, {{-D, -D}, {D, D}}, {{-D, -D}, {0, 0}, {D, D}},
        {{-D, -D}, {D, -D}, {-D, D}, {D, D}}, {{-D, -D}, {D, -D}, {0, 0}, {-D, D}, {D, D}},
        {{-D, -D}, {D, -D}, {-D, 0}, {D, 0}, {-D, D}, {D, D}},
    };
    int f, i, p, k;
    for (f = 0; f < 6; f++) {
        glNormal3d(faces[f][0][0], faces[f][0][1], faces[f][0][2]);
        glColor3f(face_rgb[f][0], face_rgb[f][1], face_rgb[f][2]);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++) face_vertex(f, corners[i][0], corners[i][1], 0.0);
        glEnd();
        glColor3f(0.1f, 0.1f, 0.1f);
        for (p = 0; p < face_pips[f]; p++) {
            glBegin(GL_POLYGON);
            for (k = 0; k < 12; k++) {
                double a = 2.0 * M_PI * k / 12.0;
                face_vertex(f, at[face_pips[f]][p][0] + 0.17 * cos(a),
                            at[face_pips[f]][p][1] + 0.17 * sin(a), 0.01);
            }
            glEnd();
        }
    }
}

/* The camera: a 30-degree perspective from (4, 3, 5) towards the centre. */
static void die_view(void) {
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}
