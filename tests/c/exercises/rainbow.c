/* Slide 447: a rainbow of twelve smooth-shaded GL_QUAD_STRIP rings, hue from red outside to
 * violet inside, each vertex colour converted from HSV by slide 446's hexcone formulas. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Slide 446: HSV to RGB, h in degrees, s and v in [0, 1]. */
void hsv_to_rgb(double h, double s, double v, double rgb[3]) {
    double sector, f, p, q, t;
    int k, i;
    if (s == 0.0) {
        rgb[0] = rgb[1] = rgb[2] = v;
        return;
    }
    h = fmod(h, 360.0) / 60.0;
    sector = floor(h);
    f = h - sector;
    p = v * (1 - s);
    q = v * (1 - s * f);
    t = v * (1 - s * (1 - f));
    {
        double table[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
        i = (int)sector % 6;
        for (k = 0; k < 3; k++) rgb[k] = table[i][k];
    }
}

void init(void) {
    glClearColor(0.55, 0.75, 0.95, 0.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 200.0, 0.0, 200.0);
}

void display(void) {
    int i, j, k;
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    for (i = 0; i < 12; i++) {
        double r[2], rgb[2][3];
        for (j = 0; j < 2; j++) {
            double t = (double)(i + j) / 12.0;
            r[j] = 95.0 + (55.0 - 95.0) * t;
            hsv_to_rgb(270.0 * t, 1.0, 1.0, rgb[j]);
        }
        glBegin(GL_QUAD_STRIP);
        for (k = 0; k <= 36; k++) {
            double a = M_PI * k / 36.0;
            for (j = 0; j < 2; j++) {
                glColor3f((float)rgb[j][0], (float)rgb[j][1], (float)rgb[j][2]);
                glVertex2d(100.0 + r[j] * cos(a), 20.0 + r[j] * sin(a));
            }
        }
        glEnd();
    }
    glFlush();
}

void keyboard(unsigned char key, int x, int y) {
    if (key == 27) exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("rainbow");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
