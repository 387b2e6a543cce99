/* Slides 383-384: projected shadows — the shadow matrix through glMultMatrixd, the stencil buffer so that each
 * pixel of the ground darkens once. */
#include <GL/glut.h>
#include <stdlib.h>
#include "shadows.h"

void display(void) {
    projected_shadow_display();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(200, 200);
    glutCreateWindow("projected_shadow");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
