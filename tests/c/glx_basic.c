/* GLX on grafika, checked from the program's side: a window from glXChooseVisual and one
 * from glXChooseFBConfig, each cleared and drawn, swapped, and read back from the X server
 * with XGetImage; a single-buffered config shown at glFlush; a pbuffer; glXGetProcAddress;
 * the queries. Prints one line per check; c_programs.rs compares them with
 * tests/data/glx_basic.txt (Mesa llvmpipe prints the same but for its vendor, its depth-32
 * config and a stub address for an unknown function).
 * Usage (under an X server): glx_basic */
#include <GL/glx.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

static Display *dpy;

/* The window's pixel at (x, y) from the top-left, as the X server has it. */
static void probe(Window w, int x, int y, const char *what) {
    XImage *img = XGetImage(dpy, w, x, y, 1, 1, AllPlanes, ZPixmap);
    unsigned long p = XGetPixel(img, 0, 0);
    printf("%s %lu %lu %lu\n", what, (p >> 16) & 255, (p >> 8) & 255, p & 255);
    XDestroyImage(img);
}

static Window window_for(XVisualInfo *vi, int w, int h) {
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.background_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBackPixel, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    return win;
}

static void scene(void) {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 1);
    glRectf(0, -1, 1, 0); /* the bottom-right quarter */
}

int main(void) {
    dpy = XOpenDisplay(NULL);
    if (!dpy) { printf("no display\n"); return 1; }
    int major = 0, minor = 0;
    int version = glXQueryVersion(dpy, &major, &minor);
    printf("extension %d version %d %d.%d\n", glXQueryExtension(dpy, NULL, NULL), version, major, minor);
    printf("vendor %s\n", glXGetClientString(dpy, GLX_VENDOR));
    printf("proc glClear %d glXSwapBuffers %d none %d\n", glXGetProcAddress((const GLubyte *)"glClear") != NULL,
           glXGetProcAddressARB((const GLubyte *)"glXSwapBuffers") != NULL,
           glXGetProcAddress((const GLubyte *)"glNoSuchFunction") != NULL);

    /* GLX 1.2: a double-buffered visual */
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, 1, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    int depth = 0, dbl = 0;
    glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &depth);
    glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &dbl);
    printf("visual depth %d double %d\n", depth, dbl);
    Window win = window_for(vi, 64, 48);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    printf("make current %d direct %d\n", glXMakeCurrent(dpy, win, ctx), glXIsDirect(dpy, ctx));
    printf("current %d\n", glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win && glXGetCurrentDisplay() == dpy);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    scene();
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    probe(win, 5, 5, "top-left");
    probe(win, 60, 40, "bottom-right");
    /* the window grows: the buffers follow at the next swap */
    XResizeWindow(dpy, win, 80, 60);
    XSync(dpy, False);
    glXSwapBuffers(dpy, win);
    glGetIntegerv(GL_VIEWPORT, vp);
    glViewport(0, 0, 80, 60);
    scene();
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    probe(win, 76, 56, "grown bottom-right");
    /* glXUseXFont: "Hi!" in the server's "fixed" font, white on black; its lit pixels */
    Font font = XLoadFont(dpy, "fixed");
    GLuint base = glGenLists(128);
    glXUseXFont(font, 0, 128, base);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 80, 0, 60, -1, 1);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 20);
    glListBase(base);
    glCallLists(3, GL_UNSIGNED_BYTE, "Hi!");
    GLfloat raster[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
    static GLubyte text[80 * 60 * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 80, 60, GL_RGB, GL_UNSIGNED_BYTE, text);
    int lit = 0, top = -1, bottom = 99;
    for (int y = 0; y < 60; y++)
        for (int x = 0; x < 80; x++)
            if (text[3 * (y * 80 + x)] > 128) { lit++; if (y > top) top = y; if (y < bottom) bottom = y; }
    printf("text lit %d rows %d..%d advance %g\n", lit, bottom, top, raster[0] - 4);
    glDeleteLists(base, 128);
    XUnloadFont(dpy, font);
    glXMakeCurrent(dpy, None, NULL);
    printf("released %d\n", glXGetCurrentContext() == NULL);
    glXDestroyContext(dpy, ctx);
    /* a destroyed context is refused (GLXBadContext), destroying it again does nothing */
    printf("destroyed %d\n", glXMakeCurrent(dpy, win, ctx));
    glXDestroyContext(dpy, ctx);
    XFree(vi);

    /* GLX 1.3: a single-buffered config, shown at glFlush */
    int fb_attrs[] = {GLX_DOUBLEBUFFER, False, GLX_DEPTH_SIZE, 24, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, None};
    int n = 0;
    GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attrs, &n);
    int id = 0, d2 = -1, z = 0;
    glXGetFBConfigAttrib(dpy, configs[0], GLX_FBCONFIG_ID, &id);
    glXGetFBConfigAttrib(dpy, configs[0], GLX_DOUBLEBUFFER, &d2);
    glXGetFBConfigAttrib(dpy, configs[0], GLX_DEPTH_SIZE, &z);
    printf("configs %d double %d depth %d id %d\n", n > 0, d2, z, id > 0);
    XVisualInfo *v2 = glXGetVisualFromFBConfig(dpy, configs[0]);
    Window w2 = window_for(v2, 32, 32);
    GLXWindow gw = glXCreateWindow(dpy, configs[0], w2, NULL);
    GLXContext c2 = glXCreateNewContext(dpy, configs[0], GLX_RGBA_TYPE, NULL, True);
    glXMakeContextCurrent(dpy, gw, gw, c2);
    unsigned int width = 0;
    glXQueryDrawable(dpy, gw, GLX_WIDTH, &width);
    printf("drawable width %u\n", width);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    probe(w2, 16, 16, "flushed");

    /* a pbuffer: drawn and read back, nothing shown */
    int pb_attrs[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 8, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, configs[0], pb_attrs);
    glXMakeContextCurrent(dpy, pb, pb, c2);
    unsigned int ph = 0;
    glXQueryDrawable(dpy, pb, GLX_HEIGHT, &ph);
    glClearColor(0.5f, 0.25f, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte px[4];
    glReadPixels(15, 7, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("pbuffer %u %d %d %d\n", ph, px[0], px[1], px[2]);
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyPbuffer(dpy, pb);
    glXDestroyWindow(dpy, gw);
    glXDestroyContext(dpy, c2);
    XFree(v2);
    XFree(configs);
    printf("error %d\n", glGetError());
    XCloseDisplay(dpy);
    return 0;
}
