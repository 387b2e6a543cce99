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

/* Pixel transfer as llvmpipe does it as the specification says: scale and bias on
 * glDrawPixels, glCopyPixels and glReadPixels, colour maps on glTexImage2D, colour indices
 * drawn through the I_TO_* maps; stencil indices drawn and depth copied as they are; the maps
 * read back (also as integers) printed to OUT_PREFIX-pixel_transfer.txt. */
static void pixel_transfer(const char *prefix) {
    static GLubyte ramp[32 * 16 * 3], index[16 * 16], stencil[16 * 16], back[24 * 24 * 4];
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 32; i++) {
            GLubyte *p = ramp + 3 * (j * 32 + i);
            p[0] = (GLubyte)(i * 8); p[1] = (GLubyte)(j * 16); p[2] = (GLubyte)(255 - i * 8);
        }
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            index[j * 16 + i] = (GLubyte)((i / 4 + j / 4) % 4);
            stencil[j * 16 + i] = (GLubyte)((i + j) / 8);
        }
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClearStencil(0);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* 1. The ramp as it is, then scaled and biased. */
    glRasterPos2i(4, 80); glDrawPixels(32, 16, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glPixelTransferf(GL_RED_SCALE, 0.5f); glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2); glPixelTransferf(GL_BLUE_BIAS, -0.5f);
    glRasterPos2i(40, 80); glDrawPixels(32, 16, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_BLUE_BIAS, 0);
    /* 2, 3. A texture made under colour maps — red reversed in 8 steps, green in 2, blue a
     * 256-entry ramp — and drawn without them. (The maps apply to glDrawPixels too, but
     * llvmpipe looks them up there in a 32-texel resampling that is not the specification's
     * entry round(c · (size − 1)), and not for blue: unit-tested, not compared. Its texture
     * uploads look them up exactly.) */
    GLfloat red[8], green[2] = {0.2f, 0.9f}, blue[256];
    for (int i = 0; i < 8; i++) red[i] = 1.0f - i / 7.0f;
    for (int i = 0; i < 256; i++) blue[i] = i / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, red);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, green);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, blue);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(112.1f, 80.1f);
    glTexCoord2f(1, 0); glVertex2f(144.1f, 80.1f);
    glTexCoord2f(1, 1); glVertex2f(144.1f, 96.1f);
    glTexCoord2f(0, 1); glVertex2f(112.1f, 96.1f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    /* 4. Colour indices through a four-colour palette. (GL_INDEX_SHIFT and _OFFSET apply to
     * them too, but llvmpipe's glDrawPixels ignores them: unit-tested, not compared.) */
    GLfloat ir[4] = {1, 0, 0, 1}, ig[4] = {0, 1, 0, 1}, ib[4] = {0, 0, 1, 0}, ia[4] = {1, 1, 1, 1};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, ia);
    glRasterPos2i(150, 80); glDrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
    /* 5. Stencil indices (0 to 3), then a quad where the stencil is 3. (The shift, offset and
     * GL_MAP_STENCIL apply to them too, but Mesa's llvmpipe ignores them for glDrawPixels: that
     * is unit-tested, not compared.) */
    GLuint s_to_s[8] = {0, 3, 0, 3, 1, 1, 1, 1};
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 8, s_to_s);
    glRasterPos2i(4, 50); glDrawPixels(16, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glColor3f(1, 0.8f, 0.2f);
    glRecti(0, 45, 30, 70);
    glDisable(GL_STENCIL_TEST);
    /* 6. glCopyPixels of the first ramp with a red scale. */
    glPixelTransferf(GL_RED_SCALE, 3);
    glRasterPos2i(40, 50); glCopyPixels(4, 80, 32, 16, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1);
    /* 7. glReadPixels of the second ramp with a green scale, drawn back as it was read. */
    glPixelTransferf(GL_GREEN_SCALE, 0);
    glPixelTransferf(GL_ALPHA_BIAS, -0.5f);
    glReadPixels(40, 80, 24, 24, GL_RGBA, GL_UNSIGNED_BYTE, back);
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_ALPHA_BIAS, 0);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(76, 45); glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, back);
    glDisable(GL_BLEND);
    /* 8. glCopyPixels of depth: a triangle's depths copied through the depth test (what is
     * nearer than the cleared 1 shows in the raster colour). (GL_DEPTH_SCALE and _BIAS apply
     * to the copy too, but Mesa's llvmpipe ignores them there: unit-tested, not compared.) */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.8f);
    glBegin(GL_TRIANGLES); glVertex3f(110, 10, 0.5f); glVertex3f(150, 10, -0.5f); glVertex3f(130, 40, 0); glEnd();
    glColor3f(0.9f, 0.3f, 0.6f);
    glRasterPos2i(155, 10); glCopyPixels(110, 10, 40, 32, GL_DEPTH);
    glDisable(GL_DEPTH_TEST);

    char path[512];
    snprintf(path, sizeof path, "%s-pixel_transfer.txt", prefix);
    FILE *f = fopen(path, "w");
    if (!f) return;
    GLuint ui[8]; GLushort us[8]; GLfloat fv[8];
    GLint size;
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
    glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, ui);
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
    fprintf(f, "R_TO_R %d:", size);
    for (int i = 0; i < size; i++) fprintf(f, " %u/%u", ui[i], (unsigned)us[i]);
    glGetIntegerv(GL_PIXEL_MAP_S_TO_S_SIZE, &size);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, fv);
    glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
    fprintf(f, "\nS_TO_S %d:", size);
    for (int i = 0; i < size; i++) fprintf(f, " %.3f/%u", fv[i], (unsigned)us[i]);
    GLushort half[2] = {0, 32768};
    glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 2, half);
    glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, fv);
    fprintf(f, "\nA_TO_A from ushorts: %.4f %.4f\n", fv[0], fv[1]);
    GLint max; glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
    GLfloat scale; glGetFloatv(GL_RED_SCALE, &scale);
    fprintf(f, "max %d, red scale %.3f\n", max, scale);
    /* Errors: a size not a power of two for an index map, a size of 0, a bad map, a bad
     * transfer parameter. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, ir);
    fprintf(f, "errors: %#x", glGetError());
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, red);
    fprintf(f, " %#x", glGetError());
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R + 4, 1, red);
    fprintf(f, " %#x", glGetError());
    glPixelTransferi(GL_ZOOM_X, 1);
    fprintf(f, " %#x\n", glGetError());
    fclose(f);
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT_PREFIX\n", argv[0]); return 2; }
    if (!fresh(200, 100)) return 1;
    feedback(argv[1]);
    if (!save(argv[1], "feedback")) return 1;
    if (!fresh(200, 100)) return 1;
    pixel_transfer(argv[1]);
    if (!save(argv[1], "pixel_transfer")) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
