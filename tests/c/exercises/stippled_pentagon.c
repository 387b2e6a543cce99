/* Slide 149: a regular pentagon of 2-pixel lines, each side with its own glLineStipple. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void init(void) {
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 200.0);
}

void display(void) {
    static const int factor[5] = {1, 1, 1, 2, 3};
    static const GLushort pattern[5] = {0x0101, 0x00FF, 0x1C47, 0x3F07, 0xAAAA};
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 0.0, 0.0);
    glLineWidth(2.0);
    glEnable(GL_LINE_STIPPLE);
    for (i = 0; i < 5; i++) {
        double a0 = M_PI / 2 + 2.0 * M_PI * i / 5.0, a1 = M_PI / 2 + 2.0 * M_PI * (i + 1) / 5.0;
        glLineStipple(factor[i], pattern[i]);
        glBegin(GL_LINES);
        glVertex2d(100.0 + 80.0 * cos(a0), 100.0 + 80.0 * sin(a0));
        glVertex2d(100.0 + 80.0 * cos(a1), 100.0 + 80.0 * sin(a1));
        glEnd();
    }
    glDisable(GL_LINE_STIPPLE);
    glFlush();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("stippled pentagon");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
