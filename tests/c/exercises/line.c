/* Slides 57-61: a 5-pixel line from a red to a blue end, the colour interpolated along it.
 * (Slide 58 writes glClearColor(GL_COLOR_BUFFER_BIT): the course's slip for glClear.) */
#include <GL/glut.h>
#include <stdlib.h>

void init(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 200.0);
}

void display(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(5.0);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    glColor3d(1.0, 0.0, 0.0);
    glVertex2d(0.0, 0.0);
    glColor3d(0.0, 0.0, 1.0);
    glVertex2d(200.0, 200.0);
    glEnd();
    glFlush();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("line");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
