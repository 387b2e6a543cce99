/* OSMesa's colour buffer formats (tests for crates/grafika-capi/tests/c_programs.rs): for each of
 * OSMESA_RGBA, BGRA, ARGB, RGB and BGR, a 4 x 2 buffer cleared to one colour with one pixel
 * scissored to another, and after glFinish every byte where the format puts it (rows bottom
 * first). `osmesa_formats [NAME...]` checks the named formats (default all five). Prints "ok"
 * and exits 0, or names the format, the byte and both values. Mesa's libOSMesa passes it for
 * RGBA, BGRA and ARGB, which is how its expectations are checked (Mesa 22's gallium OSMesa
 * refuses BGR and misplaces RGB's scissored clear, so those two are checked on grafika only). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#define W 4
#define H 2

int main(int argc, char **argv) {
    struct { GLenum format; const char *name; int order[4]; int n; } formats[] = {
        {OSMESA_RGBA, "RGBA", {0, 1, 2, 3}, 4},
        {OSMESA_BGRA, "BGRA", {2, 1, 0, 3}, 4},
        {OSMESA_ARGB, "ARGB", {3, 0, 1, 2}, 4},
        {OSMESA_RGB, "RGB", {0, 1, 2, -1}, 3},
        {OSMESA_BGR, "BGR", {2, 1, 0, -1}, 3},
    };
    /* Exactly representable in 8 bits: k / 255. */
    const GLubyte clear[4] = {51, 102, 153, 204}, mark[4] = {255, 0, 17, 34};
    int failures = 0;
    for (unsigned f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        int named = argc == 1;
        for (int a = 1; a < argc; a++) named |= !strcmp(argv[a], formats[f].name);
        if (!named) continue;
        GLubyte buffer[W * H * 4 + 8];
        memset(buffer, 0xAB, sizeof buffer);
        OSMesaContext ctx = OSMesaCreateContextExt(formats[f].format, 0, 0, 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
            fprintf(stderr, "%s: no context\n", formats[f].name);
            return 1;
        }
        glClearColor(clear[0] / 255.0f, clear[1] / 255.0f, clear[2] / 255.0f, clear[3] / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        /* pixel (2, 1), in the top row */
        glEnable(GL_SCISSOR_TEST);
        glScissor(2, 1, 1, 1);
        glClearColor(mark[0] / 255.0f, mark[1] / 255.0f, mark[2] / 255.0f, mark[3] / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        int n = formats[f].n;
        for (int p = 0; p < W * H; p++) {
            const GLubyte *want = p == 1 * W + 2 ? mark : clear;
            for (int k = 0; k < n; k++) {
                GLubyte got = buffer[p * n + k], w = want[formats[f].order[k]];
                if (got != w) {
                    fprintf(stderr, "%s: pixel %d byte %d is %d, not %d\n", formats[f].name, p, k, got, w);
                    failures++;
                }
            }
        }
        /* Nothing written past the buffer's W x H pixels. */
        for (int b = W * H * n; b < (int)sizeof buffer; b++) {
            if (buffer[b] != 0xAB) {
                fprintf(stderr, "%s: byte %d past the buffer written\n", formats[f].name, b);
                failures++;
            }
        }
        OSMesaDestroyContext(ctx);
    }
    if (failures) return 1;
    printf("ok\n");
    return 0;
}
