/* GLUT menus in a real window (crates/grafika-capi/tests/c_programs.rs): a menu with a submenu
 * on the right button; the menu status callback prints when the pop-up opens and closes, and
 * choosing an item prints its value and ends the program. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static void display(void) {
    glClearColor(0.2f, 0.3f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

static void status(int in_use, int x, int y) {
    printf("%s at %d %d\n", in_use == GLUT_MENU_IN_USE ? "in use" : "not in use", x, y);
}

static void choose(int value) {
    printf("chose %d\n", value);
    fflush(stdout);
    exit(0);
}

int main(int argc, char **argv) {
    int colours;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 150);
    glutCreateWindow("menu_popup");
    glutDisplayFunc(display);
    colours = glutCreateMenu(choose);
    glutAddMenuEntry("Red", 7);
    glutAddMenuEntry("Green", 8);
    glutCreateMenu(choose);
    glutAddMenuEntry("Quit", 1);
    glutAddSubMenu("Colour", colours);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMenuStatusFunc(status);
    glutMainLoop();
    return 0;
}
