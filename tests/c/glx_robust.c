/* GLX under misuse and hostile conditions, one case per run (argv[1]); each prints what it
 * saw, one line per check, and c_programs.rs checks the lines and the exit status:
 *   destroyed  glXMakeCurrent with a destroyed context (refused: False) and with a destroyed
 *              window (refused, an X error the program's handler hears), and drawing on after;
 *   threads    two contexts on two windows, each made current and drawn on its own thread at
 *              the same time; the windows read back from the X server;
 *   closed     the window destroyed by another client while the program draws and swaps into
 *              it: X errors the handler hears, and the program runs on;
 *   lost       the program's X connection killed by another client: Xlib's I/O error handler
 *              ends the program (status 3 here), which must not crash first.
 * Usage (under an X server): glx_robust destroyed|threads|closed|lost */
#include <GL/glx.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static Display *dpy;
static int x_errors;

static int on_error(Display *d, XErrorEvent *e) {
    (void)d;
    (void)e;
    x_errors++;
    return 0;
}

static int on_io_error(Display *d) {
    (void)d;
    printf("connection lost\n");
    fflush(stdout);
    exit(3);
}

static XVisualInfo *visual(void) {
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 16, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        printf("no visual\n");
        exit(1);
    }
    return vi;
}

static Window window_for(XVisualInfo *vi, int x) {
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.background_pixel = 0;
    Window win = XCreateWindow(dpy, root, x, 0, 64, 64, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBackPixel, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    return win;
}

/* The window's pixel at (8, 40) from the top-left as "r g b", as the X server has it. */
static void probe(Window w, const char *what) {
    XImage *img = XGetImage(dpy, w, 8, 40, 1, 1, AllPlanes, ZPixmap);
    unsigned long p = XGetPixel(img, 0, 0);
    printf("%s %lu %lu %lu\n", what, (p >> 16) & 255, (p >> 8) & 255, p & 255);
    XDestroyImage(img);
}

static void clear_to(float r, float g, float b) {
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

static int destroyed(void) {
    XVisualInfo *vi = visual();
    Window win = window_for(vi, 0);
    GLXContext gone = glXCreateContext(dpy, vi, NULL, True);
    glXDestroyContext(dpy, gone);
    printf("make current with a destroyed context: %d\n", glXMakeCurrent(dpy, win, gone));
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    printf("make current: %d\n", glXMakeCurrent(dpy, win, ctx));
    clear_to(0, 1, 0);
    glXSwapBuffers(dpy, win);
    probe(win, "drawn");
    glXMakeCurrent(dpy, None, NULL);
    XDestroyWindow(dpy, win);
    XSync(dpy, False);
    int before = x_errors;
    printf("make current with a destroyed window: %d\n", glXMakeCurrent(dpy, win, ctx));
    XSync(dpy, False);
    printf("an X error was reported: %d\n", x_errors > before);
    printf("current context after the refusal: %s\n", glXGetCurrentContext() ? "set" : "none");
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    return 0;
}

struct job {
    GLXContext ctx;
    Window win;
    float rgb[3];
    int ok;
};

static void *draw_job(void *arg) {
    struct job *j = arg;
    j->ok = glXMakeCurrent(dpy, j->win, j->ctx);
    for (int frame = 0; frame < 20 && j->ok; frame++) {
        clear_to(j->rgb[0], j->rgb[1], j->rgb[2]);
        glColor3f(1, 1, 1);
        glRectf(-0.1f, -0.1f, 0.1f, 0.1f);
        glXSwapBuffers(dpy, j->win);
        /* the current context is this thread's own */
        j->ok = j->ok && glXGetCurrentContext() == j->ctx && glXGetCurrentDrawable() == j->win;
    }
    glXMakeCurrent(dpy, None, NULL);
    return NULL;
}

static int threads(void) {
    XVisualInfo *vi = visual();
    struct job jobs[2] = {
        {glXCreateContext(dpy, vi, NULL, True), window_for(vi, 0), {1, 0, 0}, 0},
        {glXCreateContext(dpy, vi, NULL, True), window_for(vi, 80), {0, 0, 1}, 0},
    };
    pthread_t t[2];
    for (int k = 0; k < 2; k++)
        pthread_create(&t[k], NULL, draw_job, &jobs[k]);
    for (int k = 0; k < 2; k++)
        pthread_join(t[k], NULL);
    XSync(dpy, False);
    printf("both threads drew: %d %d\n", jobs[0].ok, jobs[1].ok);
    probe(jobs[0].win, "first window");
    probe(jobs[1].win, "second window");
    XImage *img = XGetImage(dpy, jobs[0].win, 32, 32, 1, 1, AllPlanes, ZPixmap);
    printf("first window's centre is white: %d\n", (XGetPixel(img, 0, 0) & 0xffffff) == 0xffffff);
    XDestroyImage(img);
    for (int k = 0; k < 2; k++)
        glXDestroyContext(dpy, jobs[k].ctx);
    XFree(vi);
    return 0;
}

static int closed(void) {
    XVisualInfo *vi = visual();
    Window win = window_for(vi, 0);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    printf("make current: %d\n", glXMakeCurrent(dpy, win, ctx));
    clear_to(1, 0, 0);
    glXSwapBuffers(dpy, win);
    Display *other = XOpenDisplay(NULL);
    XDestroyWindow(other, win);
    XSync(other, False);
    XCloseDisplay(other);
    for (int frame = 0; frame < 3; frame++) {
        clear_to(0, 1, 0);
        glXSwapBuffers(dpy, win);
        glFinish();
    }
    XSync(dpy, False);
    printf("X errors were reported: %d\n", x_errors > 0);
    printf("still running: 1\n");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    return 0;
}

static int lost(void) {
    XVisualInfo *vi = visual();
    Window win = window_for(vi, 0);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    printf("make current: %d\n", glXMakeCurrent(dpy, win, ctx));
    fflush(stdout);
    Display *other = XOpenDisplay(NULL);
    XKillClient(other, win);
    XSync(other, False);
    XCloseDisplay(other);
    for (int frame = 0; frame < 1000; frame++) {
        clear_to(0, 0, 1);
        glXSwapBuffers(dpy, win);
    }
    printf("the connection outlived its killing\n");
    return 1;
}

int main(int argc, char **argv) {
    if (argc < 2)
        return 2;
    XInitThreads();
    dpy = XOpenDisplay(NULL);
    if (!dpy) {
        printf("no display\n");
        return 1;
    }
    XSetErrorHandler(on_error);
    XSetIOErrorHandler(on_io_error);
    int status = 2;
    if (!strcmp(argv[1], "destroyed"))
        status = destroyed();
    else if (!strcmp(argv[1], "threads"))
        status = threads();
    else if (!strcmp(argv[1], "closed"))
        status = closed();
    else if (!strcmp(argv[1], "lost"))
        status = lost();
    XCloseDisplay(dpy);
    return status;
}
