/* freeglut's extensions, as a program uses them: the order in which the callbacks of a new
 * window come (reshape, visibility, display; glutVisibilityFunc takes the place of
 * glutWindowStatusFunc's callback), the user-data (Ucall) forms, timers, glutMainLoopEvent
 * driving the loop (without the idle callback, which only glutMainLoop calls), an idle callback
 * started from the visibility callback (as classic GLUT demos start their animation) leaving
 * glutMainLoop, which returns under GLUT_ACTION_CONTINUE_EXECUTION having destroyed the window
 * (its close callback called) and ended the session, window and menu data, the
 * menu-destroy and close callbacks, glutGetProcAddress, glutExtensionSupported, glutDeviceGet
 * and glutLayerGet. It prints a transcript on stdout; run on Debian's freeglut
 * under Xvfb it is the reference (tests/data/make_glut_freeglut.sh writes
 * tests/data/glut_freeglut.txt), and crates/grafika-capi/tests/c_programs.rs compares grafika's
 * run with it, headless. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static int frames, idles, window, timed;
static int tag = 7;

static void display_u(void *data) {
    frames++;
    printf("display %d data %d\n", frames, *(int *)data);
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void reshape_u(int w, int h, void *data) { printf("reshape %d %d data %d\n", w, h, *(int *)data); }
static void status(int s) { printf("window status %d\n", s); }
static void idle(void) {
    idles++;
    printf("idle %d\n", idles);
    if (idles == 3) { glutIdleFunc(NULL); glutLeaveMainLoop(); }
}
static void visible(int v) {
    printf("visibility %d\n", v);
    if (v == GLUT_VISIBLE) glutIdleFunc(idle);
}
static void timer_u(int value, void *data) { printf("timer %d data %d\n", value, *(int *)data); timed = 1; }
static void menu(int value) { (void)value; }
static void menu_gone(void *data) { printf("menu destroyed data %d\n", *(int *)data); }
static void closed(void) { printf("close callback\n"); }

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(120, 80);
    window = glutCreateWindow("freeglut extensions");
    glutDisplayFuncUcall(display_u, &tag);
    glutReshapeFuncUcall(reshape_u, &tag);
    glutWindowStatusFunc(status);
    glutVisibilityFunc(visible);
    glutCloseFunc(closed);
    glutTimerFuncUcall(30, timer_u, 5, &tag);
    glutSetWindowData(&tag);
    printf("window data %s\n", glutGetWindowData() == &tag ? "kept" : "lost");
    int m = glutCreateMenu(menu);
    glutSetMenuData(&tag);
    glutMenuDestroyFuncUcall(menu_gone, &tag);
    printf("menu data %s\n", glutGetMenuData() == &tag ? "kept" : "lost");
    glutDestroyMenu(m);
    printf("proc glutSwapBuffers %s, glVertex3f %s\n",
           glutGetProcAddress("glutSwapBuffers") == (void *)glutSwapBuffers ? "same" : "other",
           glutGetProcAddress("glVertex3f") ? "found" : "null");
    printf("extension GL_ARB_multitexture %d, GL_NV_nothing %d\n",
           glutExtensionSupported("GL_ARB_multitexture"), glutExtensionSupported("GL_NV_nothing"));
    printf("keyboard %d mouse %d joystick %d spaceball %d tablet %d\n",
           glutDeviceGet(GLUT_HAS_KEYBOARD), glutDeviceGet(GLUT_HAS_MOUSE),
           glutDeviceGet(GLUT_HAS_JOYSTICK),
           glutDeviceGet(GLUT_HAS_SPACEBALL), glutDeviceGet(GLUT_HAS_TABLET));
    printf("overlay possible %d, layer in use %d\n", glutLayerGet(GLUT_OVERLAY_POSSIBLE),
           glutLayerGet(GLUT_LAYER_IN_USE));
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    /* The program's own loop, until the timer has run. */
    for (int turns = 0; turns < 100000 && !timed; turns++) glutMainLoopEvent();
    printf("frames %d idles %d\n", frames, idles);
    /* glutMainLoop: the idle callback the visibility callback set runs until it leaves. */
    glutMainLoop();
    /* Its end ended the session: the window is gone (its close callback was called). */
    printf("left the main loop: idles %d\n", idles);
    printf("done\n");
    return 0;
}
