/* Slides 230-233: a double-buffered animation. A smooth-shaded square turns 5 degrees every
 * 40 ms: the timer callback advances the global angle, asks for a redisplay and re-arms itself;
 * display draws between glPushMatrix and glPopMatrix and swaps the buffers; reshape keeps the
 * square square in any window shape. */
#include <GL/glut.h>
#include <stdlib.h>

static GLdouble angle = 0.0;

void display(void) {
    glClearColor(0.1, 0.1, 0.2, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glRotated(angle, 0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex2d(-60.0, -60.0);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex2d(60.0, -60.0);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2d(60.0, 60.0);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2d(-60.0, 60.0);
    glEnd();
    glPopMatrix();
    glutSwapBuffers();
}

void reshape(int w, int h) {
    double aspect;
    if (h == 0) h = 1;
    if (w == 0) w = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    aspect = (double)w / (double)h;
    if (w >= h)
        gluOrtho2D(-100.0 * aspect, 100.0 * aspect, -100.0, 100.0);
    else
        gluOrtho2D(-100.0, 100.0, -100.0 / aspect, 100.0 / aspect);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void timer(int value) {
    angle += 5.0;
    if (angle >= 360.0) angle -= 360.0;
    glutPostRedisplay();
    glutTimerFunc(40, timer, value);
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(240, 200);
    glutCreateWindow("animation");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutTimerFunc(40, timer, 0);
    glutMainLoop();
    return 0;
}
