/* Slide 23: the event-driven loop of an interactive program in GLUT — the initial screen, then
 * wait for the user's choice and act on it: a click selects one of three squares (OpenGL's
 * selection mode, glRenderMode(GL_SELECT) with gluPickMatrix about the pointer), the arrow keys
 * move the selected square, the model changes and the picture is redrawn; q or ESC exits(0).
 * crates/grafika/examples/select_loop.rs is the same program in Rust. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define W 300
#define H 200
#define SIDE 60.0

static double corners[3][2] = {{30, 70}, {120, 70}, {210, 70}};
static const float colors[3][3] = {{0.91f, 0.12f, 0.12f}, {0.12f, 0.81f, 0.22f}, {0.22f, 0.32f, 0.92f}};
static const char *names[3] = {"red", "green", "blue"};
static int selected = -1;

static void squares(void) {
    int k;
    for (k = 0; k < 3; k++) {
        glLoadName(k + 1);
        glColor3f(colors[k][0], colors[k][1], colors[k][2]);
        glRectd(corners[k][0], corners[k][1], corners[k][0] + SIDE, corners[k][1] + SIDE);
    }
}

static void display(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glInitNames();
    glPushName(0);
    squares();
    if (selected >= 0) {
        double x = corners[selected][0], y = corners[selected][1];
        glColor3f(1, 1, 1);
        glLineWidth(3);
        glBegin(GL_LINE_LOOP);
        glVertex2d(x, y);
        glVertex2d(x + SIDE, y);
        glVertex2d(x + SIDE, y + SIDE);
        glVertex2d(x, y + SIDE);
        glEnd();
        glLineWidth(1);
    }
    glFlush();
}

/* The square under the pointer: the squares drawn again through a 3 x 3 pick matrix; the last
 * name drawn wins. */
static int select_at(int x, int y) {
    GLuint records[64];
    GLint viewport[4] = {0, 0, W, H};
    GLint hits, i, at = 0, chosen = -1;
    glSelectBuffer(64, records);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix(x, viewport[3] - y, 3, 3, viewport);
    gluOrtho2D(0, W, 0, H);
    squares();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    hits = glRenderMode(GL_RENDER);
    for (i = 0; i < hits; i++) {
        GLuint n = records[at];
        if (n > 0 && records[at + 2 + n] > 0) chosen = (int)records[at + 2 + n] - 1;
        at += 3 + n;
    }
    return chosen;
}

static void mouse(int button, int state, int x, int y) {
    if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN) return;
    selected = select_at(x, y);
    if (selected >= 0)
        printf("selected %s\n", names[selected]);
    else
        printf("selected nothing\n");
    fflush(stdout);
    glutPostRedisplay();
}

static void special(int key, int x, int y) {
    double dx = 0, dy = 0;
    (void)x;
    (void)y;
    if (selected < 0) return;
    switch (key) {
    case GLUT_KEY_LEFT: dx = -10; break;
    case GLUT_KEY_RIGHT: dx = 10; break;
    case GLUT_KEY_UP: dy = 10; break;
    case GLUT_KEY_DOWN: dy = -10; break;
    default: return;
    }
    corners[selected][0] += dx;
    corners[selected][1] += dy;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y) {
    (void)x;
    (void)y;
    if (key == 'q' || key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(W, H);
    glutCreateWindow("select_loop");
    glClearColor(0.15f, 0.15f, 0.2f, 0.0f);
    glDisable(GL_DITHER); /* the same bytes on every implementation */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, W, 0, H);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutSpecialFunc(special);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
