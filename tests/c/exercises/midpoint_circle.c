/* Slide 78: a circle of radius 80 drawn through GL_POINTS, its pixels chosen by the midpoint
 * algorithm of slides 70-74 (eight-way symmetry, decision variable d = 1 - R). */
#include <GL/glut.h>
#include <stdlib.h>

void circle_points(int cx, int cy, int x, int y) {
    glVertex2i(cx + x, cy + y);
    glVertex2i(cx + y, cy + x);
    glVertex2i(cx + y, cy - x);
    glVertex2i(cx + x, cy - y);
    glVertex2i(cx - x, cy - y);
    glVertex2i(cx - y, cy - x);
    glVertex2i(cx - y, cy + x);
    glVertex2i(cx - x, cy + y);
}

void midpoint_circle(int cx, int cy, int r) {
    int x = 0, y = r, d = 1 - r;
    circle_points(cx, cy, x, y);
    while (y > x) {
        if (d < 0) {
            d += 2 * x + 3;
            x++;
        } else {
            d += 2 * (x - y) + 5;
            x++;
            y--;
        }
        circle_points(cx, cy, x, y);
    }
}

void init(void) {
    glClearColor(1.0, 1.0, 1.0, 0.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 200.0);
}

void display(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 0.0, 0.0);
    glBegin(GL_POINTS);
    midpoint_circle(100, 100, 80);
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
    glutCreateWindow("midpoint circle");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
