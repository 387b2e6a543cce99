/* A capture shim for making Mesa's references of the GLUT exercises: preloaded into a program
 * running on Mesa and freeglut (under Xvfb), it counts presented frames — glFlush or glFinish
 * for a single-buffered window, glutSwapBuffers for a double-buffered one, as grafika's
 * GRAFIKA_OUTPUT/GRAFIKA_FRAMES do — and writes frame CAPTURE_FRAME (default 1) to CAPTURE_OUTPUT
 * as PPM, then exits with status 0. tests/images/gl/make_references.sh uses it.
 * Build: cc -shared -fPIC -o mesa_capture.so mesa_capture.c -ldl -lGL -lglut */
#define _GNU_SOURCE
#include <GL/freeglut.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

static int frames;

static void capture(GLenum buffer) {
    const char *out = getenv("CAPTURE_OUTPUT");
    const char *want = getenv("CAPTURE_FRAME");
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT), y;
    unsigned char *pixels;
    FILE *f;
    if (++frames < (want ? atoi(want) : 1) || !out) return;
    pixels = malloc((size_t)w * h * 3);
    glReadBuffer(buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    f = fopen(out, "wb");
    if (!f) exit(1);
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--) fwrite(pixels + (size_t)y * w * 3, 1, (size_t)w * 3, f);
    fclose(f);
    exit(0);
}

static int double_buffered(void) { return glutGet(GLUT_WINDOW_DOUBLEBUFFER); }

void glFlush(void) {
    void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glFlush");
    real();
    if (!double_buffered()) capture(GL_FRONT);
}

void glFinish(void) {
    void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glFinish");
    real();
    if (!double_buffered()) capture(GL_FRONT);
}

void glutSwapBuffers(void) {
    void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
    if (double_buffered()) capture(GL_BACK);
    real();
}
