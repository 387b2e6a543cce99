/* GL contexts on threads (tests for crates/grafika-capi/tests/c_programs.rs, issue 23).
 *
 * 1. Eight OSMesa contexts current on eight threads at once, each drawing its own program for
 *    FRAMES frames (depth-tested, some lit, each frame turned further): every frame's bytes are
 *    those the same program gives when the eight run one after another on this thread.
 * 2. One context used by two threads in turn, as GL allows: the first makes it current, draws
 *    the first half of the frames and lets go of it (OSMesaMakeCurrent(NULL, NULL, ...)); the
 *    second makes it current and draws the rest; the state set by the first (its lights, its
 *    matrices) carries over. The frames are those one thread draws with one context.
 *
 * Prints "ok" and exits 0, or says which program and frame differ. Runs on Mesa's libOSMesa
 * too. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 64
#define THREADS 8
#define FRAMES 24

/* FNV-1a of a frame's bytes. */
static unsigned long long fnv(const unsigned char *p, size_t n) {
    unsigned long long h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3ULL;
    return h;
}

/* Program k's state, set once per context. */
static void setup(int k) {
    glViewport(0, 0, W, H);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -0.8, 0.8, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    if (k % 2) {
        GLfloat position[4] = {0.5f, 1.0f, 1.0f, 0.0f};
        GLfloat diffuse[4] = {0.9f, 0.8f - 0.1f * k, 0.3f + 0.05f * k, 1.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
        glEnable(GL_NORMALIZE);
    }
    if (k % 3 == 0) glShadeModel(GL_FLAT);
}

/* Frame f of program k. */
static void frame(int k, int f) {
    glClearColor(0.05f * k, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(7.0f * k + 5.0f * f, 0.3f, 0.6f + 0.05f * k, 1.0f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 16; i++) {
        float a = i * 0.3926991f, b = a + 0.3926991f, z = 0.1f * ((i + k) % 5) - 0.2f;
        glColor3f((i % 3) / 2.0f, ((i + k) % 4) / 3.0f, 1.0f - (i % 5) / 4.0f);
        glNormal3f(0.2f * (i % 3), 0.3f, 1.0f);
        glVertex3f(0.0f, 0.0f, z);
        glVertex3f(0.9f * __builtin_cosf(a), 0.7f * __builtin_sinf(a), -z);
        glVertex3f(0.9f * __builtin_cosf(b), 0.7f * __builtin_sinf(b), z);
    }
    glEnd();
    glFinish();
}

struct job {
    int program, first, last;
    OSMesaContext ctx;
    unsigned char *buffer;
    unsigned long long sums[FRAMES];
    pthread_barrier_t *start;
    int ok;
};

/* Frames first..last of the job's program on its context (made current here, let go of at
 * the end). */
static void *run(void *arg) {
    struct job *j = arg;
    if (j->start) pthread_barrier_wait(j->start);
    j->ok = OSMesaMakeCurrent(j->ctx, j->buffer, GL_UNSIGNED_BYTE, W, H);
    if (!j->ok) return NULL;
    if (j->first == 0) setup(j->program);
    for (int f = j->first; f <= j->last; f++) {
        frame(j->program, f);
        j->sums[f] = fnv(j->buffer, W * H * 4);
    }
    /* Let go of the context, so that another thread may make it current. */
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    return NULL;
}

int main(void) {
    static unsigned char buffers[THREADS][W * H * 4];
    struct job alone[THREADS], together[THREADS];
    int failures = 0;
    /* The eight programs one after another on this thread. */
    for (int k = 0; k < THREADS; k++) {
        alone[k] = (struct job){k, 0, FRAMES - 1, OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL), buffers[k], {0}, NULL, 0};
        run(&alone[k]);
        if (!alone[k].ok) { fprintf(stderr, "program %d: no context\n", k); return 1; }
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    /* All eight at once, each on its thread. */
    pthread_barrier_t start;
    pthread_barrier_init(&start, NULL, THREADS);
    pthread_t threads[THREADS];
    static unsigned char own[THREADS][W * H * 4];
    for (int k = 0; k < THREADS; k++) {
        together[k] = (struct job){k, 0, FRAMES - 1, OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL), own[k], {0}, &start, 0};
        pthread_create(&threads[k], NULL, run, &together[k]);
    }
    for (int k = 0; k < THREADS; k++) pthread_join(threads[k], NULL);
    for (int k = 0; k < THREADS; k++) {
        if (!together[k].ok) { fprintf(stderr, "thread %d: no context\n", k); failures++; continue; }
        for (int f = 0; f < FRAMES; f++) {
            if (together[k].sums[f] != alone[k].sums[f]) {
                fprintf(stderr, "program %d frame %d: on its thread %016llx, alone %016llx\n", k, f, together[k].sums[f], alone[k].sums[f]);
                failures++;
                break;
            }
        }
    }
    /* The frames differ from each other and between programs (the test could not pass on a
     * blank picture). */
    if (alone[0].sums[0] == alone[0].sums[1] || alone[0].sums[0] == alone[1].sums[0]) {
        fprintf(stderr, "the frames do not differ\n");
        failures++;
    }
    /* One context, two threads in turn: program 5 (lit), frames split at the middle. */
    static unsigned char shared[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    struct job first = {5, 0, FRAMES / 2 - 1, ctx, shared, {0}, NULL, 0};
    struct job second = {5, FRAMES / 2, FRAMES - 1, ctx, shared, {0}, NULL, 0};
    pthread_t t;
    pthread_create(&t, NULL, run, &first);
    pthread_join(t, NULL);
    pthread_create(&t, NULL, run, &second);
    pthread_join(t, NULL);
    if (!first.ok || !second.ok) { fprintf(stderr, "the shared context could not be made current\n"); failures++; }
    for (int f = 0; f < FRAMES; f++) {
        unsigned long long s = f < FRAMES / 2 ? first.sums[f] : second.sums[f];
        if (s != alone[5].sums[f]) {
            fprintf(stderr, "shared context frame %d: %016llx, one thread %016llx\n", f, s, alone[5].sums[f]);
            failures++;
            break;
        }
    }
    if (OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) != GL_TRUE) { fprintf(stderr, "letting go of no context failed\n"); failures++; }
    if (OSMesaGetCurrentContext() != NULL) { fprintf(stderr, "a context is still current\n"); failures++; }
    for (int k = 0; k < THREADS; k++) {
        OSMesaDestroyContext(alone[k].ctx);
        OSMesaDestroyContext(together[k].ctx);
    }
    OSMesaDestroyContext(ctx);
    if (failures) return 1;
    printf("ok\n");
    return 0;
}
