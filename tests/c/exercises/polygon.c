/* Slide 111: a convex GL_POLYGON of five vertices in the default white. */
#include <GL/glut.h>
#include <stdlib.h>

void init(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 200.0);
}

void display(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    glVertex3d(0.0, 100.0, 0.0);
    glVertex3d(50.0, 100.0, 0.0);
    glVertex3d(100.0, 50.0, 0.0);
    glVertex3d(100.0, 0.0, 0.0);
    glVertex3d(0.0, 0.0, 0.0);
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
    glutCreateWindow("polygon");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
