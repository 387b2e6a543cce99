/* A soak run through the C ABI (tests for crates/grafika-capi/tests/c_programs.rs, issue 23):
 * `soak FRAMES` animates a small lit scene headless in an OSMesa context for FRAMES frames —
 * each frame cleared, turned and drawn from a display list and in immediate mode, every 50th
 * frame a texture and a display list made, used and deleted, every 10th frame read back — and
 * every FRAMES/10 frames prints `frame F rss KB fds N threads T` (from /proc/self). The test
 * checks that memory, descriptors and threads stay flat after the first tenth. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

/* A field of /proc/self/status, in its unit (kB for VmRSS). */
static long status(const char *key) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long v = -1;
    size_t n = strlen(key);
    while (f && fgets(line, sizeof line, f)) {
        if (!strncmp(line, key, n) && line[n] == ':') v = atol(line + n + 1);
    }
    if (f) fclose(f);
    return v;
}

static int descriptors(void) {
    DIR *d = opendir("/proc/self/fd");
    int n = 0;
    while (d && readdir(d)) n++;
    if (d) closedir(d);
    return n - 2; /* . and .. */
}

static void triangles(float phase) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 24; i++) {
        float a = i * 0.2617994f + phase;
        glNormal3f(0.0f, 0.3f, 1.0f);
        glColor3f((i % 3) / 2.0f, 0.5f, 1.0f - (i % 4) / 3.0f);
        glTexCoord2f(0.0f, 0.0f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        glTexCoord2f(1.0f, 0.0f);
        glVertex3f(0.8f * __builtin_cosf(a), 0.8f * __builtin_sinf(a), 0.2f);
        glTexCoord2f(0.0f, 1.0f);
        glVertex3f(0.8f * __builtin_cosf(a + 0.26f), 0.8f * __builtin_sinf(a + 0.26f), -0.2f);
    }
    glEnd();
}

int main(int argc, char **argv) {
    long frames = argc > 1 ? atol(argv[1]) : 100000;
    static unsigned char buffer[W * H * 4], back[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    GLfloat position[4] = {0.5f, 1.0f, 1.0f, 0.0f};
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    GLuint fan = glGenLists(1);
    glNewList(fan, GL_COMPILE);
    triangles(0.0f);
    glEndList();
    unsigned long long sum = 0;
    for (long f = 0; f < frames; f++) {
        glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glRotatef((float)(f % 360), 0.3f, 0.5f, 1.0f);
        glCallList(fan);
        triangles(f * 0.01f);
        if (f % 50 == 0) {
            /* Things made and deleted: a texture and a list. */
            GLuint tex, list = glGenLists(1);
            unsigned char texels[16 * 16 * 4];
            for (int i = 0; i < 16 * 16 * 4; i++) texels[i] = (unsigned char)(i * 7 + f);
            glGenTextures(1, &tex);
            glBindTexture(GL_TEXTURE_2D, tex);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
            glNewList(list, GL_COMPILE_AND_EXECUTE);
            glEnable(GL_TEXTURE_2D);
            triangles(1.0f);
            glDisable(GL_TEXTURE_2D);
            glEndList();
            glDeleteLists(list, 1);
            glDeleteTextures(1, &tex);
        }
        glFinish();
        if (f % 10 == 0) {
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, back);
            sum += back[(f * 97) % (W * H * 4)];
        }
        if (glGetError() != GL_NO_ERROR) {
            fprintf(stderr, "frame %ld: a GL error\n", f);
            return 1;
        }
        if ((f + 1) % (frames / 10 > 0 ? frames / 10 : 1) == 0) {
            printf("frame %ld rss %ld fds %d threads %ld\n", f + 1, status("VmRSS"), descriptors(), status("Threads"));
            fflush(stdout);
        }
    }
    glDeleteLists(fan, 1);
    OSMesaDestroyContext(ctx);
    /* (the read-back sum keeps the reads from being optimized away) */
    printf("done %llu\n", sum);
    return 0;
}
