/* Line and polygon stipples, rendered offscreen by Mesa (OSMesa) into a binary PPM.
 * The reference for grafika's raster::style and raster::pattern stipples:
 * tests/images/raster/make_references.sh builds and runs it, grafika's test
 * crates/grafika/tests/stipple_reference.rs draws the same geometry and compares.
 * Every vertex sits on a pixel centre and every line is horizontal, vertical or
 * diagonal, so OpenGL's rasterization rules leave no choice of pixels.
 * Usage: stipple OUT.ppm */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#define W 128
#define H 128

static void strip(GLenum mode, const float *xy, int n) {
    glBegin(mode);
    for (int i = 0; i < n; i++) glVertex2f(xy[2 * i] + 0.5f, xy[2 * i + 1] + 0.5f);
    glEnd();
}

int main(int argc, char **argv) {
    if (argc != 2) { fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]); return 2; }
    static GLubyte buffer[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesa context failed\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 0);

    glEnable(GL_LINE_STIPPLE);
    /* A strip: the counter runs on round the corner. */
    glLineStipple(1, 0x3F07);
    const float a[] = {4, 120, 100, 120, 100, 70};
    strip(GL_LINE_STRIP, a, 3);
    /* Factor 3, with a diagonal. */
    glLineStipple(3, 0x1C47);
    const float b[] = {4, 110, 60, 110, 90, 80};
    strip(GL_LINE_STRIP, b, 3);
    /* Separate segments: the counter restarts for each. */
    glLineStipple(1, 0x00FF);
    const float c[] = {4, 100, 40, 100, 44, 100, 80, 100};
    strip(GL_LINES, c, 4);
    /* A loop. */
    glLineStipple(2, 0xAAAA);
    const float d[] = {110, 60, 124, 60, 124, 96, 110, 96};
    strip(GL_LINE_LOOP, d, 4);
    glDisable(GL_LINE_STIPPLE);

    /* A polygon stipple whose every row differs and which is not symmetric in any bit order. */
    GLubyte mask[128];
    for (int j = 0; j < 32; j++) {
        mask[4 * j + 0] = (GLubyte)(0x80 >> (j % 8));
        mask[4 * j + 1] = (GLubyte)(j * 7 + 1);
        mask[4 * j + 2] = (GLubyte)(j < 16 ? 0xF0 : 0x0C);
        mask[4 * j + 3] = (GLubyte)(0x01 << (j % 5));
    }
    glPolygonStipple(mask);
    glEnable(GL_POLYGON_STIPPLE);
    glRectf(6, 6, 70, 60);
    glBegin(GL_TRIANGLES);
    glVertex2f(74, 6);
    glVertex2f(122, 6);
    glVertex2f(98, 54);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glFinish();

    FILE *f = fopen(argv[1], "wb");
    if (!f) { perror(argv[1]); return 1; }
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--) /* PPM is top row first; OSMesa's row 0 is the bottom */
        for (int x = 0; x < W; x++) fwrite(&buffer[(y * W + x) * 4], 1, 3, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    return 0;
}
