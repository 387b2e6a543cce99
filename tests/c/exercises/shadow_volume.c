/* Slides 396-397: shadow volumes counted in the stencil buffer (z-pass), the scene drawn twice. */
#include <GL/glut.h>
#include <stdlib.h>
#include "shadows.h"

void display(void) {
    shadow_volume_display();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(200, 200);
    glutCreateWindow("shadow_volume");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
