/* Pixel buffer objects (GL_ARB_pixel_buffer_object) and glMapBufferRange
 * (GL_ARB_map_buffer_range) through the C ABI, for crates/grafika-capi/tests/c_programs/
 * pixel_buffers.rs: glDrawPixels and glTexImage2D read the bound unpack buffer, glReadPixels
 * and glGetTexImage write the bound pack buffer, the pointer an offset into it; ranges outside
 * a buffer and mapped buffers are GL_INVALID_OPERATION. Prints "ok" when every check holds. */
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void expect(const char *what, GLenum want) {
    GLenum got = glGetError();
    if (got != want) {
        fprintf(stderr, "%s: error 0x%04x, expected 0x%04x\n", what, got, want);
        failures++;
    }
}

static void same(const char *what, const unsigned char *a, const unsigned char *b, int n) {
    if (memcmp(a, b, n) != 0) {
        fprintf(stderr, "%s: the bytes differ\n", what);
        failures++;
    }
}

int main(void) {
    static unsigned char frame[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, frame, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    if (!strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_pixel_buffer_object") ||
        !strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_map_buffer_range")) {
        fprintf(stderr, "the extensions are not advertised\n");
        return 1;
    }
    unsigned char image[4 * 4 * 4], back[4 * 4 * 4];
    for (int i = 0; i < (int)sizeof image; i++)
        image[i] = (unsigned char)(i * 7 + 3);
    GLuint b[2];
    glGenBuffersARB(2, b);

    /* glDrawPixels from the unpack buffer, at offset 16. */
    glBindBufferARB(GL_PIXEL_UNPACK_BUFFER, b[0]);
    glBufferDataARB(GL_PIXEL_UNPACK_BUFFER, 16 + sizeof image, NULL, GL_STATIC_DRAW);
    glBufferSubDataARB(GL_PIXEL_UNPACK_BUFFER, 16, sizeof image, image);
    GLint bound = 0;
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &bound);
    if (bound != (GLint)b[0]) {
        fprintf(stderr, "unpack binding %d\n", bound);
        failures++;
    }
    glWindowPos2iARB(0, 0);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)16);
    expect("glDrawPixels from a buffer", GL_NO_ERROR);
    /* Beyond the store: refused. */
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)17);
    expect("glDrawPixels beyond the buffer", GL_INVALID_OPERATION);
    glBindBufferARB(GL_PIXEL_UNPACK_BUFFER, 0);
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, back);
    same("glDrawPixels from a buffer", image, back, sizeof image);

    /* glReadPixels into the pack buffer, read back by glMapBufferRange. */
    glBindBufferARB(GL_PIXEL_PACK_BUFFER, b[1]);
    glBufferDataARB(GL_PIXEL_PACK_BUFFER, 8 + sizeof image, NULL, GL_STREAM_READ);
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (void *)8);
    expect("glReadPixels into a buffer", GL_NO_ERROR);
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (void *)9);
    expect("glReadPixels beyond the buffer", GL_INVALID_OPERATION);
    const unsigned char *mapped =
        glMapBufferRange(GL_PIXEL_PACK_BUFFER, 8, sizeof image, GL_MAP_READ_BIT);
    expect("glMapBufferRange", GL_NO_ERROR);
    if (!mapped) {
        fprintf(stderr, "glMapBufferRange gave null\n");
        return 1;
    }
    same("glReadPixels into a buffer", image, mapped, sizeof image);
    GLint value = 0;
    glGetBufferParameterivARB(GL_PIXEL_PACK_BUFFER, GL_BUFFER_MAP_OFFSET, &value);
    if (value != 8) {
        fprintf(stderr, "map offset %d\n", value);
        failures++;
    }
    /* Packing into a mapped buffer is refused. */
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, (void *)8);
    expect("glReadPixels into a mapped buffer", GL_INVALID_OPERATION);
    glFlushMappedBufferRange(GL_PIXEL_PACK_BUFFER, 0, 4);
    expect("glFlushMappedBufferRange without GL_MAP_FLUSH_EXPLICIT_BIT", GL_INVALID_OPERATION);
    glUnmapBufferARB(GL_PIXEL_PACK_BUFFER);

    /* glTexImage2D from the unpack buffer, glGetTexImage into the pack buffer. */
    glBindBufferARB(GL_PIXEL_UNPACK_BUFFER, b[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, (const void *)16);
    expect("glTexImage2D from a buffer", GL_NO_ERROR);
    glBindBufferARB(GL_PIXEL_UNPACK_BUFFER, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, (void *)0);
    expect("glGetTexImage into a buffer", GL_NO_ERROR);
    memset(back, 0, sizeof back);
    glGetBufferSubDataARB(GL_PIXEL_PACK_BUFFER, 0, sizeof back, back);
    same("glTexImage2D and glGetTexImage through buffers", image, back, sizeof image);

    /* glMapBufferRange's own checks. */
    glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, 4, GL_MAP_READ_BIT | 0x1000);
    expect("an unknown access bit", GL_INVALID_VALUE);
    glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
    expect("reading an invalidated range", GL_INVALID_OPERATION);
    glMapBufferRange(GL_PIXEL_PACK_BUFFER, 60, 16, GL_MAP_WRITE_BIT);
    expect("a range beyond the store", GL_INVALID_VALUE);
    unsigned char *w = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 4, 4,
                                        GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
    if (!w) {
        fprintf(stderr, "glMapBufferRange for writing gave null\n");
        return 1;
    }
    memcpy(w, "abcd", 4);
    glFlushMappedBufferRange(GL_PIXEL_PACK_BUFFER, 0, 4);
    expect("glFlushMappedBufferRange", GL_NO_ERROR);
    glFlushMappedBufferRange(GL_PIXEL_PACK_BUFFER, 2, 4);
    expect("a flush beyond the mapped range", GL_INVALID_VALUE);
    glUnmapBufferARB(GL_PIXEL_PACK_BUFFER);
    glGetBufferSubDataARB(GL_PIXEL_PACK_BUFFER, 4, 4, back);
    same("what was written through the mapping", (const unsigned char *)"abcd", back, 4);
    glDeleteBuffersARB(2, b);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &bound);
    if (bound != 0) {
        fprintf(stderr, "a deleted buffer stays bound\n");
        failures++;
    }
    expect("the end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    if (failures)
        return 1;
    printf("ok\n");
    return 0;
}
