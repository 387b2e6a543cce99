/* Shadows in OpenGL (slides 383-384 and 396-397), shared by projected_shadow.c and
 * shadow_volume.c (and tests/c/gl_exercises.c, which draws the same on OSMesa): a slab held up
 * over a ground of 10 x 10 quads, a cube on the ground under it, one positional light. */
#include <math.h>

/* The light, in world coordinates (w = 1: a point light). */
static const GLfloat shadow_light[4] = {-2.0f, 6.0f, 1.5f, 1.0f};

/* The two boxes: centre and half sizes. */
static const double shadow_boxes[2][2][3] = {
    {{0.0, 2.2, 0.0}, {1.0, 0.12, 0.7}},
    {{1.2, 0.45, -0.6}, {0.45, 0.45, 0.45}},
};
static const float shadow_box_rgb[2][3] = {{0.9f, 0.75f, 0.35f}, {0.4f, 0.6f, 0.9f}};

/* A box's corners: bit 0 of the index is x, bit 1 y, bit 2 z (0 the low side). Its faces,
 * counter-clockwise seen from outside, with their outward normals. */
static const int box_face[6][4] = {
    {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6},
};
static const double box_normal[6][3] = {
    {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1},
};

static void box_corner(int b, int i, double p[3]) {
    int k;
    for (k = 0; k < 3; k++)
        p[k] = shadow_boxes[b][0][k] + ((i >> k) & 1 ? 1.0 : -1.0) * shadow_boxes[b][1][k];
}

static void draw_box(int b) {
    int f, i;
    double p[3];
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        glNormal3d(box_normal[f][0], box_normal[f][1], box_normal[f][2]);
        for (i = 0; i < 4; i++) {
            box_corner(b, box_face[f][i], p);
            glVertex3d(p[0], p[1], p[2]);
        }
    }
    glEnd();
}

/* The ground y = 0 from -4 to 4, in 10 x 10 quads so that the lighting varies over it. */
static void draw_ground(void) {
    int i, j;
    glNormal3d(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (i = 0; i < 10; i++)
        for (j = 0; j < 10; j++) {
            double x0 = -4.0 + 0.8 * i, x1 = x0 + 0.8, z0 = -4.0 + 0.8 * j, z1 = z0 + 0.8;
            glVertex3d(x0, 0.0, z1);
            glVertex3d(x1, 0.0, z1);
            glVertex3d(x1, 0.0, z0);
            glVertex3d(x0, 0.0, z0);
        }
    glEnd();
}

/* The boxes in their colours. */
static void draw_boxes(void) {
    int b;
    for (b = 0; b < 2; b++) {
        glColor3f(shadow_box_rgb[b][0], shadow_box_rgb[b][1], shadow_box_rgb[b][2]);
        draw_box(b);
    }
}

/* The camera, the light and the colour material: a 35-degree perspective from (5, 5.5, 7). */
static void shadow_view(void) {
    static const GLfloat ambient[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    glClearColor(0.85, 0.9, 1.0, 0.0);
    glClearStencil(0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, 1.0, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(5.0, 5.5, 7.0, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, shadow_light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/* Blinn's shadow matrix (slide 384): projects from the light l onto the plane
 * p[0] x + p[1] y + p[2] z + p[3] = 0 — M = (p . l) I - l p^T, column by column as
 * glMultMatrixd takes it. With l[3] = 0 the light is at infinity and the projection parallel. */
static void shadow_matrix(double m[16], const double p[4], const GLfloat l[4]) {
    double dot = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    int row, col;
    for (col = 0; col < 4; col++)
        for (row = 0; row < 4; row++)
            m[col * 4 + row] = (row == col ? dot : 0.0) - (double)l[row] * p[col];
}

/* Slides 383-384: the ground marked 1 in the stencil buffer where it is seen; the boxes
 * squashed onto it by the shadow matrix, drawn half-transparent black with the depth test off
 * where the stencil is 1 and setting it to 0, so each pixel darkens once however many shadow
 * polygons cover it; then the boxes themselves. */
static void projected_shadow_display(void) {
    static const double ground[4] = {0.0, 1.0, 0.0, 0.0};
    double m[16];
    shadow_view();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.75f, 0.78f, 0.72f);
    draw_ground();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glColor4f(0.0f, 0.0f, 0.0f, 0.5f);
    shadow_matrix(m, ground, shadow_light);
    glPushMatrix();
    glMultMatrixd(m);
    draw_box(0);
    draw_box(1);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    draw_boxes();
    glFlush();
}

/* Box b's shadow volume from the light: each silhouette edge (between a face turned away from
 * the light and one turned towards it) extruded away from the light 20 times its distance, as
 * a quad turned out of the volume. */
static void draw_volume(int b) {
    int f, g, e, k, lit[6];
    double p[3];
    for (f = 0; f < 6; f++) {
        box_corner(b, box_face[f][0], p);
        lit[f] = box_normal[f][0] * (shadow_light[0] - p[0]) +
                     box_normal[f][1] * (shadow_light[1] - p[1]) +
                     box_normal[f][2] * (shadow_light[2] - p[2]) > 0.0;
    }
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        if (lit[f]) continue;
        for (e = 0; e < 4; e++) {
            int u = box_face[f][e], v = box_face[f][(e + 1) % 4], across = -1;
            /* The other face with both corners. */
            for (g = 0; g < 6; g++) {
                int has = 0;
                if (g == f) continue;
                for (k = 0; k < 4; k++) has += box_face[g][k] == u || box_face[g][k] == v;
                if (has == 2) across = g;
            }
            if (!lit[across]) continue;
            {
                double a[3], c[3], fa[3], fc[3];
                box_corner(b, u, a);
                box_corner(b, v, c);
                for (k = 0; k < 3; k++) {
                    fa[k] = a[k] + 20.0 * (a[k] - shadow_light[k]);
                    fc[k] = c[k] + 20.0 * (c[k] - shadow_light[k]);
                }
                glVertex3d(a[0], a[1], a[2]);
                glVertex3d(c[0], c[1], c[2]);
                glVertex3d(fc[0], fc[1], fc[2]);
                glVertex3d(fa[0], fa[1], fa[2]);
            }
        }
    }
    glEnd();
}

/* Slides 396-397: the scene by ambient light alone; then, colour and depth writes off, the
 * volumes' front faces add 1 to the stencil where they are in front of the scene and their
 * back faces take 1 away (z-pass: the eye is outside every volume); then the scene again, lit,
 * where the count is 0 and the depth equal to the first pass's. */
static void shadow_volume_display(void) {
    shadow_view();
    glDisable(GL_LIGHT0);
    glColor3f(0.75f, 0.78f, 0.72f);
    draw_ground();
    draw_boxes();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    draw_volume(0);
    draw_volume(1);
    glCullFace(GL_FRONT);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    draw_volume(0);
    draw_volume(1);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_EQUAL);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_LIGHT0);
    glColor3f(0.75f, 0.78f, 0.72f);
    draw_ground();
    draw_boxes();
    glDepthFunc(GL_LESS);
    glDisable(GL_STENCIL_TEST);
    glFlush();
}
