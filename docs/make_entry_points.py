#!/usr/bin/env python3
"""Writes entry-points.txt: every entry point of OpenGL 1.0-1.3 (core; the ARB_imaging subset of
1.2 marked as such), GLU 1.3, GLUT (freeglut_std.h) and freeglut's extensions (freeglut_ext.h),
one "API SECTION NAME" line each, from Debian's headers (libgl-dev's gl.h, libglu1-mesa-dev's
glu.h, freeglut3-dev's freeglut_std.h and freeglut_ext.h). Only the names are taken. The
support matrix (docs/gl-support.md) is generated from this list and grafika's C ABI.
Usage: python3 docs/make_entry_points.py [INCLUDE_DIR] (default /usr/include/GL)."""
import os
import re
import sys

inc = sys.argv[1] if len(sys.argv) > 1 else "/usr/include/GL"
here = os.path.dirname(os.path.abspath(__file__))

# The calls OpenGL 1.1 added to 1.0 (the OpenGL 1.1 specification, appendix C).
GL_1_1 = set("""glAreTexturesResident glArrayElement glBindTexture glColorPointer glCopyTexImage1D
glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D glDeleteTextures glDisableClientState
glDrawArrays glDrawElements glEdgeFlagPointer glEnableClientState glGenTextures glGetPointerv
glIndexPointer glIndexub glIndexubv glInterleavedArrays glIsTexture glNormalPointer
glPolygonOffset glPopClientAttrib glPrioritizeTextures glPushClientAttrib glTexCoordPointer
glTexSubImage1D glTexSubImage2D glVertexPointer""".split())

out = []
section = "1.0"
for line in open(os.path.join(inc, "gl.h")):
    if re.match(r"\s*\*\s*OpenGL 1\.2\b", line):
        section = "1.2"
    elif re.match(r"\s*\*\s*GL_ARB_imaging\b", line):
        section = "1.2-imaging"
    elif re.match(r"\s*\*\s*OpenGL 1\.3\b", line):
        section = "1.3"
    elif re.match(r"\s*\*\s*GL_ARB_multitexture\b", line):
        break  # extensions from here on
    m = re.match(r"GLAPI\s.*?\b(gl[A-Z]\w*)\s*\(", line)
    if m:
        name = m.group(1)
        s = "1.1" if section == "1.0" and name in GL_1_1 else section
        out.append(("GL", s, name))
for line in open(os.path.join(inc, "glu.h")):
    m = re.match(r"GLAPI\s.*?\b(glu[A-Z]\w*)\s*\(", line)
    if m:
        out.append(("GLU", "1.3", m.group(1)))
for header, section in (("freeglut_std.h", "GLUT"), ("freeglut_ext.h", "freeglut")):
    for line in open(os.path.join(inc, header)):
        m = re.match(r"FGAPI\s.*?\b(glut[A-Z]\w*)\s*\(", line)
        if m:
            out.append(("GLUT", section, m.group(1)))
seen, lines = set(), []
for api, s, name in out:
    if name not in seen:
        seen.add(name)
        lines.append(f"{api} {s} {name}")
with open(os.path.join(here, "entry-points.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"{len(lines)} entry points")
