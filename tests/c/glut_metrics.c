/* freeglut's bitmap font metrics, printed for crates/grafika/tests/glut_text.rs:
 * for each GLUT bitmap font, "font NAME height H", then "width C W" for every code 1-255, then
 * "length W STRING" for a few strings (with newlines as \n). tests/data/make_glut_metrics.sh
 * runs it under Xvfb (glutInit needs a display) and writes tests/data/glut_bitmap_metrics.txt. */
#include <GL/freeglut.h>
#include <stdio.h>

int main(int argc, char **argv) {
    struct { const char *name; void *font; } fonts[] = {
        {"GLUT_BITMAP_8_BY_13", GLUT_BITMAP_8_BY_13}, {"GLUT_BITMAP_9_BY_15", GLUT_BITMAP_9_BY_15},
        {"GLUT_BITMAP_TIMES_ROMAN_10", GLUT_BITMAP_TIMES_ROMAN_10},
        {"GLUT_BITMAP_TIMES_ROMAN_24", GLUT_BITMAP_TIMES_ROMAN_24},
        {"GLUT_BITMAP_HELVETICA_10", GLUT_BITMAP_HELVETICA_10},
        {"GLUT_BITMAP_HELVETICA_12", GLUT_BITMAP_HELVETICA_12},
        {"GLUT_BITMAP_HELVETICA_18", GLUT_BITMAP_HELVETICA_18},
    };
    const char *strings[] = {"Hello, world!", "The quick brown fox\njumps over", "\n", "", "AVAWii"};
    glutInit(&argc, argv);
    for (int f = 0; f < 7; f++) {
        printf("font %s height %d\n", fonts[f].name, glutBitmapHeight(fonts[f].font));
        for (int c = 1; c < 256; c++) printf("width %d %d\n", c, glutBitmapWidth(fonts[f].font, c));
        for (int s = 0; s < 5; s++) {
            printf("length %d ", glutBitmapLength(fonts[f].font, (const unsigned char *)strings[s]));
            for (const char *p = strings[s]; *p; p++) {
                if (*p == '\n') printf("\\n"); else putchar(*p);
            }
            printf("\n");
        }
    }
    return 0;
}
