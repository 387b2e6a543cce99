/* The issue-5 pipeline benchmark on Mesa, through OSMesa: the scenes of
 * crates/grafika/benches/pipeline.rs (same formulas, same LCG), 1024x768:
 *   (a) a lit, smooth-shaded, depth-tested sphere of 199,712 triangles (glDrawArrays),
 *   (b) 200 large overlapping smooth triangles, (c) 100,000 one-pixel lines, (d) the sphere in
 *   immediate mode, (e) from a display list, (f) the triangles of (b) with a 256 x 256
 *   mipmapped texture, trilinear (GL_LINEAR_MIPMAP_LINEAR), modulating their colours,
 *   (g) 20,000 smooth-coloured long (400-pixel) lines in every direction, (h) the triangles of
 *   (b) depth-tested and drawn front to back (all but the first rejected where they overlap).
 * Prints, per scene, the median of FRAMES frames (each ended by glFinish): `pipeline [FRAMES
 * [SCENES]]`, SCENES the letters of the scenes to run (default all, e.g. "bh" for two). With
 * PIPELINE_DUMP=PREFIX in the environment each scene's last frame is written as PREFIX-x.ppm
 * (benches/compare-pictures.sh compares them before and after a change).
 * Run with GALLIUM_DRIVER=llvmpipe (LP_NUM_THREADS=1 or 2) or GALLIUM_DRIVER=softpipe;
 * benches/compare-mesa.sh does that next to grafika. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define W 1024
#define H 768

static unsigned long long state = 20261213ULL;
static double next(void) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(state >> 11) / 9007199254740992.0;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    int frames = argc > 1 ? atoi(argv[1]) : 7;
    if (frames < 1 || frames > 100) frames = 7;
    const char *only = argc > 2 ? argv[2] : "abcdefgh";
    GLubyte *buffer = malloc(W * H * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "OSMesa context failed\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    /* (a) the sphere */
    const int n = 316;
    int count = 6 * n * n;
    float *pos = malloc(sizeof(float) * 3 * count), *col = malloc(sizeof(float) * 4 * count);
    int k = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            int ii[6] = {i, i + 1, i + 1, i, i + 1, i}, jj[6] = {j, j, j + 1, j, j + 1, j + 1};
            for (int v = 0; v < 6; v++) {
                double t = M_PI * ii[v] / n, f = 2 * M_PI * jj[v] / n;
                pos[3 * k] = sin(t) * cos(f); pos[3 * k + 1] = cos(t); pos[3 * k + 2] = sin(t) * sin(f);
                col[4 * k] = col[4 * k + 1] = col[4 * k + 2] = 0.8f; col[4 * k + 3] = 1;
                k++;
            }
        }
    /* (b) 200 triangles and (c) 100,000 lines, from one LCG as in the Rust benchmark */
    float big[200 * 3 * 2], bigc[200 * 3 * 3];
    double area = 0;
    for (int t = 0; t < 200; t++) {
        for (int v = 0; v < 3; v++) {
            big[6 * t + 2 * v] = next() * W; big[6 * t + 2 * v + 1] = next() * H;
            for (int c = 0; c < 3; c++) bigc[9 * t + 3 * v + c] = next();
        }
        float *p = &big[6 * t];
        area += fabs((p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1])) / 2;
    }
    float *lines = malloc(sizeof(float) * 100000 * 4), *linec = malloc(sizeof(float) * 100000 * 6);
    for (int l = 0; l < 100000; l++) {
        double x = next() * W, y = next() * H, dx = next() * 40 - 20, dy = next() * 40 - 20;
        double r = next(), g = next(), b = next();
        lines[4 * l] = x; lines[4 * l + 1] = y; lines[4 * l + 2] = x + dx; lines[4 * l + 3] = y + dy;
        for (int e = 0; e < 2; e++) { linec[6 * l + 3 * e] = r; linec[6 * l + 3 * e + 1] = g; linec[6 * l + 3 * e + 2] = b; }
    }
    /* (g) 20,000 long lines, after (c) from the same LCG; (h) the triangles of (b), the t-th at
     * eye z 0.9 - 1.8 t / 199 (in glOrtho(..., -1, 1) window depth grows with t) */
    float *longl = malloc(sizeof(float) * 20000 * 4), *longc = malloc(sizeof(float) * 20000 * 6);
    for (int l = 0; l < 20000; l++) {
        double x = next() * W, y = next() * H, angle = next() * 2 * M_PI;
        double dx = 400 * cos(angle), dy = 400 * sin(angle);
        double r = next(), g = next(), b = next();
        longl[4 * l] = x - dx / 2; longl[4 * l + 1] = y - dy / 2;
        longl[4 * l + 2] = x + dx / 2; longl[4 * l + 3] = y + dy / 2;
        longc[6 * l] = r; longc[6 * l + 1] = g; longc[6 * l + 2] = b;
        longc[6 * l + 3] = b; longc[6 * l + 4] = r; longc[6 * l + 5] = g;
    }
    float deep[200 * 3 * 3];
    for (int v = 0; v < 600; v++) {
        deep[3 * v] = big[2 * v]; deep[3 * v + 1] = big[2 * v + 1];
        deep[3 * v + 2] = 0.9 - 1.8 * (v / 3) / 199.0;
    }
    /* (e) the sphere of (a) as a display list, compiled once (when it runs) */
    GLuint list = glGenLists(1);
    if (strchr(only, 'e')) {
        glNewList(list, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        for (int v = 0; v < count; v++) { glColor4fv(&col[4 * v]); glNormal3fv(&pos[3 * v]); glVertex3fv(&pos[3 * v]); }
        glEnd();
        glEndList();
    }
    /* (f) the texture: every level of a 256 x 256 checkerboard of 8 x 8 cells, and the
     * triangles' texture coordinates, their positions over 128 pixels */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    float *texels = malloc(sizeof(float) * 4 * 256 * 256);
    for (int level = 0, size = 256; size >= 1; level++, size /= 2) {
        int cell = size / 8 > 1 ? size / 8 : 1;
        for (int j = 0; j < size; j++)
            for (int i = 0; i < size; i++) {
                int on = ((i / cell) + (j / cell)) % 2;
                float *t = &texels[4 * (j * size + i)];
                t[0] = on ? 0.9f : 0.2f; t[1] = on ? 0.8f : 0.3f; t[2] = on ? 0.3f : 0.6f; t[3] = 1;
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, size, size, 0, GL_RGBA, GL_FLOAT, texels);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    float bigt[200 * 3 * 2];
    for (int v = 0; v < 600 * 2; v++) bigt[v] = big[v] / 128.0f;
    printf("scene  median ms  per second\n");
    for (int scene = 0; scene < 8; scene++) {
        if (!strchr(only, 'a' + scene)) continue;
        double times[100];
        for (int f = 0; f < frames; f++) {
            glViewport(0, 0, W, H);
            glClearColor(0, 0, 0, 1);
            glMatrixMode(GL_PROJECTION); glLoadIdentity();
            glMatrixMode(GL_MODELVIEW); glLoadIdentity();
            glDisable(GL_LIGHTING); glDisable(GL_DEPTH_TEST); glDisable(GL_NORMALIZE);
            glDisableClientState(GL_NORMAL_ARRAY);
            glFinish();
            double start = now();
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            if (scene == 0 || scene == 3 || scene == 4) {
                glMatrixMode(GL_PROJECTION); gluPerspective(45, (double)W / H, 1, 10);
                glMatrixMode(GL_MODELVIEW); glTranslated(0, 0, -3);
                glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS); glShadeModel(GL_SMOOTH);
                glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_NORMALIZE);
                GLfloat lp[4] = {1, 1, 1, 0}, one[4] = {1, 1, 1, 1}, spec[4] = {0.5, 0.5, 0.5, 1};
                glLightfv(GL_LIGHT0, GL_POSITION, lp); glLightfv(GL_LIGHT0, GL_SPECULAR, one);
                glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
                if (scene == 0) {
                    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY); glEnableClientState(GL_COLOR_ARRAY);
                    glVertexPointer(3, GL_FLOAT, 0, pos); glNormalPointer(GL_FLOAT, 0, pos); glColorPointer(4, GL_FLOAT, 0, col);
                    glDrawArrays(GL_TRIANGLES, 0, count);
                } else if (scene == 3) {
                    glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_COLOR_ARRAY);
                    glBegin(GL_TRIANGLES);
                    for (int v = 0; v < count; v++) { glColor4fv(&col[4 * v]); glNormal3fv(&pos[3 * v]); glVertex3fv(&pos[3 * v]); }
                    glEnd();
                } else {
                    glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_COLOR_ARRAY);
                    glCallList(list);
                }
            } else {
                glMatrixMode(GL_PROJECTION); glOrtho(0, W, 0, H, -1, 1);
                glMatrixMode(GL_MODELVIEW);
                glShadeModel(GL_SMOOTH);
                glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY);
                if (scene == 1) {
                    glVertexPointer(2, GL_FLOAT, 0, big); glColorPointer(3, GL_FLOAT, 0, bigc);
                    glDrawArrays(GL_TRIANGLES, 0, 600);
                } else if (scene == 5) {
                    glEnable(GL_TEXTURE_2D); glEnableClientState(GL_TEXTURE_COORD_ARRAY);
                    glVertexPointer(2, GL_FLOAT, 0, big); glColorPointer(3, GL_FLOAT, 0, bigc);
                    glTexCoordPointer(2, GL_FLOAT, 0, bigt);
                    glDrawArrays(GL_TRIANGLES, 0, 600);
                    glDisable(GL_TEXTURE_2D); glDisableClientState(GL_TEXTURE_COORD_ARRAY);
                } else if (scene == 6) {
                    glVertexPointer(2, GL_FLOAT, 0, longl); glColorPointer(3, GL_FLOAT, 0, longc);
                    glDrawArrays(GL_LINES, 0, 40000);
                } else if (scene == 7) {
                    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_LESS);
                    glVertexPointer(3, GL_FLOAT, 0, deep); glColorPointer(3, GL_FLOAT, 0, bigc);
                    glDrawArrays(GL_TRIANGLES, 0, 600);
                } else {
                    glVertexPointer(2, GL_FLOAT, 0, lines); glColorPointer(3, GL_FLOAT, 0, linec);
                    glDrawArrays(GL_LINES, 0, 200000);
                }
            }
            glFinish();
            times[f] = now() - start;
        }
        const char *dump = getenv("PIPELINE_DUMP");
        if (dump) {
            char path[4096];
            snprintf(path, sizeof path, "%s-%c.ppm", dump, 'a' + scene);
            FILE *out = fopen(path, "wb");
            if (!out) { fprintf(stderr, "cannot write %s\n", path); return 1; }
            fprintf(out, "P6\n%d %d\n255\n", W, H);
            for (int i = 0; i < W * H; i++) fwrite(&buffer[4 * i], 1, 3, out);
            fclose(out);
        }
        qsort(times, frames, sizeof(double), cmp);
        double m = times[frames / 2];
        if (scene == 0) printf("(a) lit sphere, 199,712 triangles  %9.2f  %.2f M triangles/s\n", m * 1e3, count / 3 / m / 1e6);
        if (scene == 1) printf("(b) 200 large triangles            %9.2f  %.1f Mpixels/s (%.1f M fragments)\n", m * 1e3, area / m / 1e6, area / 1e6);
        if (scene == 2) printf("(c) 100,000 lines                  %9.2f  %.2f M lines/s\n", m * 1e3, 100000 / m / 1e6);
        if (scene == 3) printf("(d) 199,712 triangles, immediate  %9.2f  %.2f M triangles/s\n", m * 1e3, count / 3 / m / 1e6);
        if (scene == 4) printf("(e) 199,712 triangles, list       %9.2f  %.2f M triangles/s\n", m * 1e3, count / 3 / m / 1e6);
        if (scene == 5) printf("(f) 200 textured triangles         %9.2f  %.1f Mpixels/s (%.1f M fragments)\n", m * 1e3, area / m / 1e6, area / 1e6);
        if (scene == 6) printf("(g) 20,000 long lines              %9.2f  %.2f M lines/s\n", m * 1e3, 20000 / m / 1e6);
        if (scene == 7) printf("(h) 200 triangles, front to back   %9.2f  %.1f Mpixels/s (%.1f M fragments)\n", m * 1e3, area / m / 1e6, area / 1e6);
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
