/* Small GLUT programs drawing freeglut's objects, lit and as wires, rendered by Mesa through
 * freeglut (under Xvfb): the references for crates/grafika/tests/gl_programs.rs, which makes the
 * same calls. tests/images/gl/make_references.sh runs it.
 * Usage: glut_programs OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm for each program) */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int w, h;

/* A fresh double-buffered RGB window with depth, drawn into its back buffer. */
static void fresh(int width, int height) {
    static int window;
    if (window) glutDestroyWindow(window);
    w = width; h = height;
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(w, h);
    window = glutCreateWindow("grafika reference");
    glViewport(0, 0, w, h);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
}

static int save(const char *prefix, const char *name) {
    char path[512];
    static unsigned char pixels[512 * 512 * 3];
    glFinish();
    if (glGetError() != GL_NO_ERROR) { fprintf(stderr, "%s: GL error\n", name); return 0; }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    snprintf(path, sizeof path, "%s-%s.ppm", prefix, name);
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--) fwrite(&pixels[y * w * 3], 1, (size_t)w * 3, f);
    fclose(f);
    return 1;
}

/* One light from the upper left front, white specular, a material with shininess 40. */
static void light_scene(void) {
    GLfloat position[] = {-2, 3, 4, 0}, white[] = {1, 1, 1, 1};
    GLfloat diffuse[] = {0.8f, 0.55f, 0.3f, 1}, ambient[] = {0.25f, 0.2f, 0.15f, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
}

/* The objects in a 3 × 3 grid of 80 × 80 viewports, each turned to show three sides. */
static void grid(int wire) {
    for (int k = 0; k < 9; k++) {
        glViewport(80 * (k % 3), 80 * (2 - k / 3), 80, 80);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0, 0, -5);
        glRotated(25, 1, 0, 0);
        glRotated(-35, 0, 1, 0);
        switch (k) {
        case 0: if (wire) glutWireCube(1.5); else glutSolidCube(1.5); break;
        case 1: if (wire) glutWireSphere(1.1, 16, 12); else glutSolidSphere(1.1, 16, 12); break;
        case 2: glRotated(-90, 1, 0, 0); glTranslated(0, 0, -0.7);
                if (wire) glutWireCone(0.9, 1.6, 12, 4); else glutSolidCone(0.9, 1.6, 12, 4); break;
        case 3: if (wire) glutWireTorus(0.3, 0.8, 10, 18); else glutSolidTorus(0.3, 0.8, 10, 18); break;
        case 4: if (wire) glutWireTetrahedron(); else glutSolidTetrahedron(); break;
        case 5: if (wire) glutWireOctahedron(); else glutSolidOctahedron(); break;
        case 6: glScaled(0.6, 0.6, 0.6); if (wire) glutWireDodecahedron(); else glutSolidDodecahedron(); break;
        case 7: if (wire) glutWireIcosahedron(); else glutSolidIcosahedron(); break;
        case 8: glTranslated(0, 0, -0.7);
                if (wire) glutWireCylinder(0.7, 1.4, 14, 3); else glutSolidCylinder(0.7, 1.4, 14, 3); break;
        }
    }
}

static void projection(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, 1, 1, 10);
}

static void glut_solids(void) {
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_scene();
    grid(0);
}

static void glut_wires(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    projection();
    glColor3f(0.9f, 0.9f, 0.5f);
    grid(1);
}

/* Lighting variants on one sphere each: a spotlight with exponent and cutoff; a positional
 * light with attenuation; two coloured lights with a local viewer; glColorMaterial. */
static void lighting(void) {
    GLfloat white[] = {1, 1, 1, 1}, grey[] = {0.6f, 0.6f, 0.6f, 1}, none[] = {0, 0, 0, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    /* Spotlight. */
    glViewport(0, 80, 80, 80);
    {
        GLfloat pos[] = {0, 0, 0, 1}, dir[] = {0.1f, -0.15f, -1};
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 12);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
        glLoadIdentity(); glTranslated(0, 0, -5);
        glutSolidSphere(1.2, 32, 24);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
    }
    /* Attenuation: a light close to the surface. */
    glViewport(80, 80, 80, 80);
    {
        GLfloat pos[] = {0.9f, 0.9f, -3.2f, 1};
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.8f);
        glTranslated(0, 0, -5);
        glutSolidSphere(1.2, 32, 24);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
    }
    /* Two coloured directional lights, local viewer. */
    glViewport(0, 0, 80, 80);
    {
        GLfloat p0[] = {-1, 1, 1, 0}, p1[] = {1, -0.5f, 1, 0};
        GLfloat red[] = {1, 0.2f, 0.2f, 1}, blue[] = {0.2f, 0.4f, 1, 1};
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, p0);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
        glLightfv(GL_LIGHT0, GL_SPECULAR, red);
        glEnable(GL_LIGHT1);
        glLightfv(GL_LIGHT1, GL_POSITION, p1);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
        glLightfv(GL_LIGHT1, GL_SPECULAR, blue);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        glTranslated(0, 0, -5);
        glutSolidTorus(0.4, 0.8, 16, 24);
        glDisable(GL_LIGHT1);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
        glLightfv(GL_LIGHT0, GL_SPECULAR, white);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    }
    /* glColorMaterial: the diffuse colour follows glColor, face by face. */
    glViewport(80, 0, 80, 80);
    {
        GLfloat p0[] = {-1, 2, 2, 0};
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, p0);
        glEnable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT, GL_DIFFUSE);
        glColor3f(0.2f, 0.8f, 0.3f);
        glTranslated(0, 0, -5);
        glRotated(30, 1, 1, 0);
        glScaled(0.7, 0.7, 0.7);
        glEnable(GL_NORMALIZE);
        glutSolidDodecahedron();
    }
}

/* The teapot: solid and lit on the left, wire on the right. */
static void glut_teapot(void) {
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_scene();
    glViewport(0, 0, 120, 120);
    glTranslated(0, 0, -4);
    glRotated(20, 1, 0, 0);
    glRotated(-30, 0, 1, 0);
    glutSolidTeapot(0.8);
    glDisable(GL_LIGHTING);
    glViewport(120, 0, 120, 120);
    glColor3f(0.9f, 0.9f, 0.5f);
    glutWireTeapot(0.8);
}

/* Sphere-mapped teapots: glTexGen(GL_SPHERE_MAP) from freeglut's normals on a 32 × 32
 * environment texture (a gradient under a checker), replacing the colour on the left and
 * modulating the lit colour on the right. */
static void teapot_sphere_map(void) {
    static GLubyte env[32 * 32 * 3];
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++) {
            GLubyte *p = env + 3 * (32 * j + i);
            int on = (i / 4 + j / 4) % 2;
            p[0] = (GLubyte)(i * 8); p[1] = (GLubyte)(j * 8); p[2] = on ? 255 : 60;
        }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, env);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 2; k++) {
        glViewport(120 * k, 0, 120, 120);
        glLoadIdentity();
        if (k) light_scene();
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, k ? GL_MODULATE : GL_REPLACE);
        glTranslated(0, 0, -4);
        glRotated(20, 1, 0, 0);
        glRotated(-30 + 60 * k, 0, 1, 0);
        glutSolidTeapot(0.8);
    }
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_LIGHTING);
    glDeleteTextures(1, &tex);
}

/* freeglut's other objects in 80 × 80 viewports, lit on top and as wires below: the teacup,
 * the teaspoon, the rhombic dodecahedron and a Sierpinski sponge of three levels. */
static void glut_teaset(void) {
    static double offset[3] = {0, 0, 0};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    projection();
    light_scene();
    for (int k = 0; k < 8; k++) {
        int wire = k >= 4;
        if (wire) glDisable(GL_LIGHTING); else glEnable(GL_LIGHTING);
        glColor3f(0.9f, 0.9f, 0.5f);
        glViewport(80 * (k % 4), wire ? 0 : 80, 80, 80);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0, 0, -4);
        glRotated(25, 1, 0, 0);
        glRotated(-35, 0, 1, 0);
        switch (k % 4) {
        case 0: if (wire) glutWireTeacup(1.6); else glutSolidTeacup(1.6); break;
        case 1: if (wire) glutWireTeaspoon(2.2); else glutSolidTeaspoon(2.2); break;
        case 2: if (wire) glutWireRhombicDodecahedron(); else glutSolidRhombicDodecahedron(); break;
        case 3: if (wire) glutWireSierpinskiSponge(3, offset, 1.2);
                else glutSolidSierpinskiSponge(3, offset, 1.2); break;
        }
    }
}

/* The seven GLUT bitmap fonts: a line each by glutBitmapString, one two-line string, and a
 * coloured run of glutBitmapCharacter calls, in a 320 x 200 window. */
static void bitmap_text(void) {
    void *fonts[7] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                      GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
                      GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18};
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 320, 0, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int k = 0; k < 7; k++) {
        glColor3f(1.0f, 1.0f - 0.1f * k, 0.6f + 0.05f * k);
        glRasterPos2i(4, 186 - 22 * k);
        glutBitmapString(fonts[k], (const unsigned char *)"Grafika: AVWijg 0123 {[(&)]}");
    }
    glColor3f(0.4f, 1.0f, 0.4f);
    glRasterPos2f(180.5f, 40.25f);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"two\nlines");
    glRasterPos2i(230, 10);
    for (int c = 'a'; c <= 'h'; c++) {
        glColor3f((c - 'a') / 7.0f, 0.5f, 1.0f - (c - 'a') / 7.0f);
        glRasterPos2i(230 + 10 * (c - 'a'), 10);
        glutBitmapCharacter(GLUT_BITMAP_9_BY_15, c);
    }
}

/* GLUT's stroke fonts through the modelview matrix: scaled, rotated, two lines, a
 * glutStrokeCharacter run, at line widths 1 and 2, in a 320 x 200 window. */
static void stroke_text(void) {
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 320, 0, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.9f, 0.6f);
    glPushMatrix();
    glTranslatef(8, 168, 0);
    glScalef(0.16f, 0.16f, 1);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Grafika AVW {&}");
    glPopMatrix();
    glColor3f(0.6f, 0.9f, 1.0f);
    glLineWidth(2);
    glPushMatrix();
    glTranslatef(20, 70, 0);
    glRotatef(15, 0, 0, 1);
    glScalef(0.12f, 0.12f, 1);
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"mono 0123\nsecond line");
    glPopMatrix();
    glLineWidth(1);
    glPushMatrix();
    glTranslatef(200, 12, 0);
    glScalef(0.2f, 0.3f, 1);
    for (int c = 'a'; c <= 'e'; c++) {
        glColor3f((c - 'a') / 4.0f, 1.0f, 0.5f);
        glutStrokeCharacter(GLUT_STROKE_ROMAN, c);
    }
    glPopMatrix();
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    glutInit(&argc, argv);
    fresh(240, 240); glut_solids(); if (!save(argv[1], "glut_solids")) return 1;
    fresh(240, 240); glut_wires(); if (!save(argv[1], "glut_wires")) return 1;
    fresh(160, 160); lighting(); if (!save(argv[1], "lighting")) return 1;
    fresh(240, 120); glut_teapot(); if (!save(argv[1], "glut_teapot")) return 1;
    fresh(320, 160); glut_teaset(); if (!save(argv[1], "glut_teaset")) return 1;
    fresh(240, 120); teapot_sphere_map(); if (!save(argv[1], "teapot_sphere_map")) return 1;
    fresh(320, 200); bitmap_text(); if (!save(argv[1], "bitmap_text")) return 1;
    fresh(320, 200); stroke_text(); if (!save(argv[1], "stroke_text")) return 1;
    return 0;
}
