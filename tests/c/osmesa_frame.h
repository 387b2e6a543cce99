/* The offscreen frame of the OSMesa test programs (gl_programs.c, gl_textures.c): a fresh
 * drawable per picture in GL's initial state, saved as OUT_PREFIX-NAME.ppm after glFinish
 * (failing on a pending GL error). */
#ifndef OSMESA_FRAME_H
#define OSMESA_FRAME_H
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

static GLubyte buffer[256 * 256 * 4];
static int w, h;
static OSMesaContext ctx;

/* A fresh width × height drawable (24-bit depth, 8-bit stencil) in GL's initial state. */
static int fresh_accum(int width, int height, int accum_bits) {
    if (ctx) OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum_bits, NULL);
    w = width; h = height;
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, w, h)) { fprintf(stderr, "OSMesa failed\n"); return 0; }
    glViewport(0, 0, w, h);
    return 1;
}

static int fresh(int width, int height) { return fresh_accum(width, height, 0); }

static int save(const char *prefix, const char *name) {
    char path[512];
    glFinish();
    if (glGetError() != GL_NO_ERROR) { fprintf(stderr, "%s: GL error\n", name); return 0; }
    snprintf(path, sizeof path, "%s-%s.ppm", prefix, name);
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        for (int x = 0; x < w; x++) fwrite(&buffer[(y * w + x) * 4], 1, 3, f);
    fclose(f);
    return 1;
}

#endif
