/* freeglut's font metrics, printed for crates/grafika/tests/glut_text.rs:
 * for each GLUT bitmap font, "font NAME height H", then "width C W" for every code 1-255, then
 * "length W STRING" for a few strings (with newlines as \n); for each stroke font, "stroke NAME
 * height H", "swidth C W WF" for every code 0-127 (glutStrokeWidth and glutStrokeWidthf), and
 * "slength L LF STRING". tests/data/make_glut_metrics.sh
 * runs it under Xvfb (glutInit needs a display) and writes tests/data/glut_font_metrics.txt. */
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
    struct { const char *name; void *font; } strokes[] = {
        {"GLUT_STROKE_ROMAN", GLUT_STROKE_ROMAN}, {"GLUT_STROKE_MONO_ROMAN", GLUT_STROKE_MONO_ROMAN},
    };
    for (int f = 0; f < 2; f++) {
        printf("stroke %s height %.4f\n", strokes[f].name, glutStrokeHeight(strokes[f].font));
        for (int c = 0; c < 128; c++)
            printf("swidth %d %d %.4f\n", c, glutStrokeWidth(strokes[f].font, c),
                   glutStrokeWidthf(strokes[f].font, c));
        for (int s = 0; s < 5; s++) {
            printf("slength %d %.4f ", glutStrokeLength(strokes[f].font, (const unsigned char *)strings[s]),
                   glutStrokeLengthf(strokes[f].font, (const unsigned char *)strings[s]));
            for (const char *p = strings[s]; *p; p++) {
                if (*p == '\n') printf("\\n"); else putchar(*p);
            }
            printf("\n");
        }
    }
    return 0;
}
