/* What leaves the pipeline and what enters it, drawn offscreen by Mesa (OSMesa): feedback mode
 * (the buffer's tokens printed as text) and pixel transfer (glPixelTransfer scales, biases and
 * maps on glDrawPixels, glReadPixels and glTexImage). The references for
 * crates/grafika/tests/gl_programs/transfer.rs, which makes the same calls.
 * tests/images/gl/make_references.sh runs it.
 * Usage: gl_transfer OUT_PREFIX   (writes OUT_PREFIX-NAME.ppm, and NAME.txt for feedback) */
#include <GL/glu.h>
#include "osmesa_frame.h"

/* Prints the feedback buffer's `n` values token by token, each vertex with the values `type`
 * gives it, one primitive a line. */
static void print_feedback(FILE *f, GLenum type, const GLfloat *b, GLint n) {
    int k = type == GL_2D ? 2 : type == GL_3D ? 3 : type == GL_3D_COLOR ? 7 : type == GL_3D_COLOR_TEXTURE ? 11 : 12;
    for (GLint i = 0; i < n;) {
        GLenum token = (GLenum)b[i++];
        int vertices = 0;
        switch (token) {
        case GL_POINT_TOKEN: fprintf(f, "point"); vertices = 1; break;
        case GL_LINE_TOKEN: fprintf(f, "line"); vertices = 2; break;
        case GL_LINE_RESET_TOKEN: fprintf(f, "line-reset"); vertices = 2; break;
        case GL_POLYGON_TOKEN: vertices = (int)b[i++]; fprintf(f, "polygon %d", vertices); break;
        case GL_BITMAP_TOKEN: fprintf(f, "bitmap"); vertices = 1; break;
        case GL_DRAW_PIXEL_TOKEN: fprintf(f, "draw-pixel"); vertices = 1; break;
        case GL_COPY_PIXEL_TOKEN: fprintf(f, "copy-pixel"); vertices = 1; break;
        case GL_PASS_THROUGH_TOKEN: fprintf(f, "pass-through %.3f\n", b[i++]); continue;
        default: fprintf(f, "unknown token %.3f\n", (double)token); return;
        }
        for (int v = 0; v < vertices && i + k <= n; v++, i += k) {
            fprintf(f, " |");
            for (int j = 0; j < k; j++) fprintf(f, " %.3f", b[i + j]);
        }
        fprintf(f, "\n");
    }
}

/* Everything feedback reports, in the order drawn: smooth triangles and a quad, a culled
 * triangle, a strip and separate lines (one clipped), points (one outside), pass-through
 * markers, and the raster-position tokens of glBitmap, glDrawPixels and glCopyPixels. */
static void feedback_scene(void) {
    static const GLubyte bits[8] = {0xff, 0, 0, 0, 0xff, 0, 0, 0}; /* rows padded to 4 bytes */
    static const GLubyte pixel[4] = {255, 0, 0, 255};
    glPassThrough(1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glTexCoord2f(0, 0); glVertex3f(10, 10, 0.5f);
    glColor3f(0, 1, 0); glTexCoord2f(1, 0); glVertex3f(60, 12, 0);
    glColor3f(0, 0, 1); glTexCoord2f(0, 1); glVertex3f(30, 50, -0.5f);
    /* clockwise: culled */
    glVertex3f(10, 60, 0); glVertex3f(30, 90, 0); glVertex3f(50, 60, 0);
    glEnd();
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glBegin(GL_QUADS);
    glTexCoord4f(0.5f, 0.25f, 0, 2); glVertex2f(70, 10);
    glVertex2f(100, 10); glVertex2f(100, 40); glVertex2f(70, 40);
    glEnd();
    glPassThrough(2.5f);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 0); glVertex2f(110, 10);
    glColor3f(0, 1, 1); glVertex2f(150, 20);
    glColor3f(1, 0, 1); glVertex2f(130, 50);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(160, 10); glVertex2f(190, 40);
    glVertex2f(180, 60); glVertex2f(260, 90); /* leaves the window: clipped at x = 200 */
    glVertex2f(-50, 5); glVertex2f(-10, 5);   /* outside: no token, the next line resets */
    glVertex2f(160, 80); glVertex2f(190, 70);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(20, 70); glVertex2f(40, 70); glVertex2f(30, 85);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(120, 80, 0.25f); glVertex2f(300, 50); glVertex2f(140, 90);
    glEnd();
    glColor3f(0.5f, 0.5f, 0.5f);
    glTexCoord2f(0.75f, 0.5f);
    glRasterPos2f(60, 70);
    glBitmap(8, 2, 0, 0, 10, 0, bits);
    glRasterPos3f(80, 75, 0.5f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glRasterPos2f(90, 60);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glRasterPos2f(500, 60); /* invalid: no tokens */
    glBitmap(8, 2, 0, 0, 10, 0, bits);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
}

/* The scene through each feedback type (an orthographic window, culling back faces), a lit
 * perspective triangle with texture coordinates from glTexGen and the texture matrix in
 * 4D_COLOR_TEXTURE, a back face under two-sided lighting, and a buffer too small (glRenderMode
 * returns -1); the scene drawn in GL_RENDER mode after is the picture. Mesa reports every line
 * as GL_LINE_TOKEN, where the specification (and grafika) report GL_LINE_RESET_TOKEN for a
 * segment that restarts the stipple: the comparison reads both as "line". (Mesa also reports
 * each vertex's own colour under flat shading, where the specification gives the provoking
 * vertex's: that is tested in grafika's unit tests, not here.) */
static void feedback(const char *prefix) {
    static GLfloat values[4096];
    static const GLenum types[5] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    static const char *names[5] = {"2D", "3D", "3D_COLOR", "3D_COLOR_TEXTURE", "4D_COLOR_TEXTURE"};
    char path[512];
    snprintf(path, sizeof path, "%s-feedback.txt", prefix);
    FILE *f = fopen(path, "w");
    if (!f) return;
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glEnable(GL_CULL_FACE);
    for (int t = 0; t < 5; t++) {
        glFeedbackBuffer(4096, types[t], values);
        glRenderMode(GL_FEEDBACK);
        if (t == 1) glEnable(GL_LINE_STIPPLE); /* a stipple reports where it restarts */
        feedback_scene();
        glDisable(GL_LINE_STIPPLE);
        GLint n = glRenderMode(GL_RENDER);
        fprintf(f, "%s: %d values\n", names[t], n);
        print_feedback(f, types[t], values, n);
    }
    glDisable(GL_CULL_FACE);

    /* Lit, perspective, generated and transformed texture coordinates. */
    static const GLfloat plane_s[4] = {0.5f, 0, 0, 0.5f}, plane_t[4] = {0, 0.25f, 0.25f, 0};
    static const GLubyte texel[4] = {255, 255, 255, 255};
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, values);
    glRenderMode(GL_FEEDBACK);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(50, 2, 1, 10);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glTranslatef(0.25f, 0, 0); glScalef(2, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR); glTexGenfv(GL_T, GL_EYE_PLANE, plane_t);
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex3f(-1, -1, 0);
    glNormal3f(0.6f, 0, 0.8f); glVertex3f(1, -1, -1);
    glNormal3f(0, 0.6f, 0.8f); glVertex3f(0, 1, 0.5f);
    glEnd();
    glDisable(GL_TEXTURE_GEN_S); glDisable(GL_TEXTURE_GEN_T); glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE); glLoadIdentity(); glMatrixMode(GL_MODELVIEW);
    /* Two-sided lighting: a back face takes the back colour. */
    static const GLfloat back[4] = {0.1f, 0.9f, 0.2f, 1};
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex3f(-1, 0, 0); glVertex3f(-1, 1, 0); glVertex3f(0, 0, 0);
    glEnd();
    glDisable(GL_LIGHTING);
    GLint n = glRenderMode(GL_RENDER);
    fprintf(f, "lit: %d values\n", n);
    print_feedback(f, GL_4D_COLOR_TEXTURE, values, n);

    /* Too small a buffer: -1, and what fits is written. */
    for (int i = 0; i < 16; i++) values[i] = -7;
    glFeedbackBuffer(10, GL_2D, values);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0); glVertex3f(1, -1, 0); glVertex3f(0, 1, 0);
    glVertex3f(-1, -1, 0); glVertex3f(1, -1, 0); glVertex3f(0, 1, 0);
    glEnd();
    n = glRenderMode(GL_RENDER);
    fprintf(f, "overflow: %d\n", n);
    for (int i = 0; i < 12; i++) fprintf(f, " %.3f", values[i]);
    fprintf(f, "\n");
    /* glPassThrough outside feedback mode is ignored. */
    glPassThrough(9);
    fclose(f);

    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    feedback_scene();
    glDisable(GL_CULL_FACE);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(200, 100)) return 1;
    feedback(argv[1]);
    if (!save(argv[1], "feedback")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
