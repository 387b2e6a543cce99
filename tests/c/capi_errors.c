/* Invalid use of the C ABI (tests for crates/grafika-capi/tests/c_programs.rs): null pointers,
 * bad enums, calls outside glBegin/glEnd rules, calls with no current context, and GLUT misuse.
 * Usage: capi_errors CASE — "gl" checks the GL errors and prints "ok"; the GLUT cases end the
 * program as freeglut does (a message and exit status 1), or exit 0 where the call is fine. */
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void expect(const char *what, GLenum want) {
    GLenum got = glGetError();
    if (got != want) {
        fprintf(stderr, "%s: error 0x%04x, expected 0x%04x\n", what, got, want);
        failures++;
    }
}

static void display(void) {}
static void menu_choice(int value) { (void)value; }

/* GLUT menus: made before and after the window, edited, current menu as GLUT defines it. */
static int menus(void) {
    int sub = glutCreateMenu(menu_choice), main_menu;
    glutAddMenuEntry("red", 1);
    glutAddMenuEntry("green", 2);
    glutInitWindowSize(32, 32);
    glutCreateWindow("menus");
    main_menu = glutCreateMenu(menu_choice);
    glutAddSubMenu("colour", sub);
    glutAddMenuEntry("quit", 27);
    glutChangeToMenuEntry(2, "exit", 99);
    glutRemoveMenuItem(7); /* no such item: nothing */
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    if (sub != 1 || main_menu != 2 || glutGetMenu() != main_menu) {
        fprintf(stderr, "menu ids %d %d, current %d\n", sub, main_menu, glutGetMenu());
        return 1;
    }
    glutSetMenu(sub);
    glutRemoveMenuItem(1);
    glutSetMenu(42); /* no such menu: the current one stays */
    if (glutGetMenu() != sub) return 1;
    glutDetachMenu(GLUT_RIGHT_BUTTON);
    glutDestroyMenu(sub);
    if (glutGetMenu() != 0) return 1;
    printf("menus ok\n");
    return 0;
}

static int gl_errors(void) {
    static GLubyte buffer[16 * 16 * 4];
    GLfloat f[16];
    GLUquadric *q;
    OSMesaContext ctx;
    /* No context: calls do nothing, queries answer zero. */
    glVertex3fv(NULL);
    glBegin(GL_TRIANGLES);
    glEnd();
    if (glGetError() != GL_NO_ERROR || glGetString(GL_VENDOR) != NULL || glIsEnabled(GL_LIGHTING)) {
        fprintf(stderr, "no context: a call had an effect\n");
        failures++;
    }
    if (OSMesaMakeCurrent(NULL, buffer, GL_UNSIGNED_BYTE, 16, 16) ||
        OSMesaCreateContext(0x1234, NULL) != NULL) {
        fprintf(stderr, "OSMesa accepted a null context or a bad format\n");
        failures++;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || OSMesaMakeCurrent(ctx, buffer, GL_FLOAT, 16, 16) ||
        OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, 16, 16) ||
        !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "OSMesaMakeCurrent misjudged its arguments\n");
        return 1;
    }
    if (strcmp((const char *)glGetString(GL_VENDOR), "grafika") != 0) {
        fprintf(stderr, "vendor is %s\n", glGetString(GL_VENDOR));
        failures++;
    }
    /* Null pointers. */
    glVertex3fv(NULL); expect("glVertex3fv(NULL)", GL_INVALID_VALUE);
    glColor4ubv(NULL); expect("glColor4ubv(NULL)", GL_INVALID_VALUE);
    glLightfv(GL_LIGHT0, GL_POSITION, NULL); expect("glLightfv(NULL)", GL_INVALID_VALUE);
    glMaterialiv(GL_FRONT, GL_DIFFUSE, NULL); expect("glMaterialiv(NULL)", GL_INVALID_VALUE);
    glLoadMatrixd(NULL); expect("glLoadMatrixd(NULL)", GL_INVALID_VALUE);
    glGetFloatv(GL_MODELVIEW_MATRIX, NULL); expect("glGetFloatv(NULL)", GL_INVALID_VALUE);
    glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_BYTE, NULL); expect("glDrawPixels(NULL)", GL_INVALID_VALUE);
    glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, NULL); expect("glReadPixels(NULL)", GL_INVALID_VALUE);
    glCallLists(3, GL_UNSIGNED_BYTE, NULL); expect("glCallLists(NULL)", GL_INVALID_VALUE);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL); expect("glDrawElements(NULL)", GL_INVALID_VALUE);
    glClipPlane(GL_CLIP_PLANE0, NULL); expect("glClipPlane(NULL)", GL_INVALID_VALUE);
    glRectfv(NULL, NULL); expect("glRectfv(NULL)", GL_INVALID_VALUE);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, NULL); expect("glGetMaterialfv(NULL)", GL_INVALID_VALUE);
    glGetLightiv(GL_LIGHT0, GL_POSITION, NULL); expect("glGetLightiv(NULL)", GL_INVALID_VALUE);
    glGetPolygonStipple(NULL); expect("glGetPolygonStipple(NULL)", GL_INVALID_VALUE);
    glLoadTransposeMatrixf(NULL); expect("glLoadTransposeMatrixf(NULL)", GL_INVALID_VALUE);
    glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_INT, NULL); expect("glDrawRangeElements(NULL)", GL_INVALID_VALUE);
    /* glBitmap(0, 0, ..., NULL) only moves the raster position: no error. */
    glBitmap(0, 0, 0, 0, 1, 0, NULL); expect("glBitmap(0, 0, NULL)", GL_NO_ERROR);
    /* Bad enums and values. */
    glEnable(0x1234); expect("glEnable(bad)", GL_INVALID_ENUM);
    glBegin(0x99); expect("glBegin(bad)", GL_INVALID_ENUM);
    glVertexPointer(5, GL_FLOAT, 0, f); expect("glVertexPointer(size 5)", GL_INVALID_VALUE);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, f); expect("glVertexPointer(ubyte)", GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, f); expect("glDrawElements(float)", GL_INVALID_ENUM);
    glCallLists(1, 0x1234, f); expect("glCallLists(bad type)", GL_INVALID_ENUM);
    glEnableClientState(GL_LIGHTING); expect("glEnableClientState(bad)", GL_INVALID_ENUM);
    glLineWidth(-1.0f); expect("glLineWidth(-1)", GL_INVALID_VALUE);
    glHint(GL_FOG_HINT, GL_LESS); expect("glHint(bad mode)", GL_INVALID_ENUM);
    glLogicOp(GL_LESS); expect("glLogicOp(bad)", GL_INVALID_ENUM);
    glPopAttrib(); expect("glPopAttrib on an empty stack", GL_STACK_UNDERFLOW);
    glPopClientAttrib(); expect("glPopClientAttrib on an empty stack", GL_STACK_UNDERFLOW);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); glPopClientAttrib(); expect("glPush/PopClientAttrib", GL_NO_ERROR);
    glBlendEquation(GL_ONE); expect("glBlendEquation(bad)", GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f); expect("glGetMaterialfv(FRONT_AND_BACK)", GL_INVALID_ENUM);
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f); expect("glGetLightfv(LIGHT8)", GL_INVALID_ENUM);
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 0, GL_UNSIGNED_INT, f); expect("glDrawRangeElements(end < start)", GL_INVALID_VALUE);
    /* glBegin/glEnd rules. */
    glEnd(); expect("glEnd without glBegin", GL_INVALID_OPERATION);
    /* glGetError itself is refused between glBegin and glEnd: it answers GL_NO_ERROR and
     * leaves GL_INVALID_OPERATION, read after glEnd. */
    glBegin(GL_POINTS); glBegin(GL_POINTS); glEnd(); expect("glBegin in glBegin", GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glGetFloatv(GL_CURRENT_COLOR, f); glEnd(); expect("glGet in glBegin", GL_INVALID_OPERATION);
    glBegin(GL_POINTS); expect("glGetError in glBegin", GL_NO_ERROR); glEnd();
    expect("after glGetError in glBegin", GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glEnd(); expect("glEnd", GL_NO_ERROR);
    /* Stacks. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix(); glPushMatrix(); expect("projection push beyond 2", GL_STACK_OVERFLOW);
    glPopMatrix(); glPopMatrix(); expect("projection pop below 1", GL_STACK_UNDERFLOW);
    /* GLU with a null quadric does nothing. */
    gluSphere(NULL, 1.0, 8, 8);
    gluQuadricDrawStyle(NULL, GLU_LINE);
    gluDeleteQuadric(NULL);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, 0x1234);
    gluSphere(q, 1.0, 8, 8);
    gluDeleteQuadric(q);
    expect("GLU calls", GL_NO_ERROR);
    if (gluProject(0, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL) != GL_FALSE) {
        fprintf(stderr, "gluProject accepted null matrices\n");
        failures++;
    }
    OSMesaDestroyContext(ctx);
    /* The context is gone: back to no-ops. */
    glVertex3f(0, 0, 0);
    if (glGetError() != GL_NO_ERROR || OSMesaGetCurrentContext() != NULL) {
        fprintf(stderr, "destroyed context still current\n");
        failures++;
    }
    if (failures) return 1;
    printf("ok\n");
    return 0;
}

int main(int argc, char **argv) {
    const char *c = argc > 1 ? argv[1] : "";
    if (!strcmp(c, "gl")) return gl_errors();
    if (!strcmp(c, "no-init")) { glutCreateWindow("x"); return 0; }
    glutInit(&argc, argv);
    if (!strcmp(c, "menus")) return menus();
    if (!strcmp(c, "no-window")) { glutMainLoop(); return 0; }
    if (!strcmp(c, "callback-without-window")) { glutDisplayFunc(display); return 0; }
    glutInitWindowSize(32, 32);
    glutCreateWindow("capi_errors");
    if (!strcmp(c, "null-display")) { glutDisplayFunc(NULL); return 0; }
    if (!strcmp(c, "no-display-callback")) { glutMainLoop(); return 0; }
    if (!strcmp(c, "returns")) {
        /* With GLUT_ACTION_GLUTMAINLOOP_RETURNS and glutLeaveMainLoop, glutMainLoop returns (in
         * a real window; headless the program ends with its frame, status 0). */
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
        glutDisplayFunc(display);
        glutMainLoop();
        printf("returned\n");
        return 3;
    }
    return 0;
}
