/* Slide 378: the die lit by one directional light, its faces in their own colours through
 * glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE). */
#include <GL/glut.h>
#include <stdlib.h>
#include "die.h"

void init(void) {
    GLfloat position[] = {2.0f, 5.0f, 3.0f, 0.0f};
    GLfloat ambient[] = {0.3f, 0.3f, 0.3f, 1.0f};
    die_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
}

void display(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_die();
    glFlush();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("lit die");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
