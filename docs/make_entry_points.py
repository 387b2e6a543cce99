#!/usr/bin/env python3
"""Writes entry-points.txt: every entry point of OpenGL 1.0-1.3 (core; the ARB_imaging subset of
1.2 marked as such; the GL_ARB_multitexture aliases Debian's libGL exports), GLU 1.3, GLUT
(freeglut_std.h), freeglut's extensions (freeglut_ext.h) and its user-data callbacks
(freeglut_ucall.h), the extensions of EXTENSIONS below (glext.h), GLX 1.0-1.4 (glx.h, up to its extensions, and GLX_ARB_get_proc_address),
one "API SECTION NAME" line each, from Debian's headers (libgl-dev's gl.h and glx.h,
libglu1-mesa-dev's glu.h, freeglut3-dev's freeglut_*.h), and the glut* functions Debian's
libglut.so exports that no header declares (its joystick calls). Only the names are taken. The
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
arb = []
section = "1.0"
for line in open(os.path.join(inc, "gl.h")):
    if section == "ARB_multitexture":
        if line.startswith("#endif /* GL_ARB_multitexture */"):
            break
        m = re.match(r"GLAPI\s.*?\b(gl[A-Z]\w*ARB)\s*\(", line)
        if m:
            arb.append(("GL", "ARB_multitexture", m.group(1)))
        continue
    if re.match(r"\s*\*\s*OpenGL 1\.2\b", line):
        section = "1.2"
    elif re.match(r"\s*\*\s*GL_ARB_imaging\b", line):
        section = "1.2-imaging"
    elif re.match(r"\s*\*\s*OpenGL 1\.3\b", line):
        section = "1.3"
    elif re.match(r"\s*\*\s*GL_ARB_multitexture\b", line):
        section = "ARB_multitexture"  # only its aliases from here on
        continue
    m = re.match(r"GLAPI\s.*?\b(gl[A-Z]\w*)\s*\(", line)
    if m:
        name = m.group(1)
        s = "1.1" if section == "1.0" and name in GL_1_1 else section
        out.append(("GL", s, name))
for line in open(os.path.join(inc, "glu.h")):
    m = re.match(r"GLAPI\s.*?\b(glu[A-Z]\w*)\s*\(", line)
    if m:
        out.append(("GLU", "1.3", m.group(1)))
for header, section in (
    ("freeglut_std.h", "GLUT"),
    ("freeglut_ext.h", "freeglut"),
    ("freeglut_ucall.h", "freeglut-ucall"),
):
    for line in open(os.path.join(inc, header)):
        m = re.match(r"FGAPI\s.*?\b(glut[A-Z]\w*)\s*\(", line)
        if m:
            out.append(("GLUT", section, m.group(1)))
# What libglut exports beyond its headers (a program may still have linked against it).
libglut = "/usr/lib/x86_64-linux-gnu/libglut.so"
if os.path.exists(libglut):
    import subprocess

    listed = {name for _, _, name in out}
    nm = subprocess.run(
        ["nm", "-D", "--defined-only", libglut], capture_output=True, text=True, check=True
    ).stdout
    # Functions only (the font variables are data, declared by the headers' font macros).
    symbols = [f[2] for f in (line.split() for line in nm.splitlines()) if len(f) == 3 and f[1] == "T"]
    for name in sorted(set(symbols)):
        if re.fullmatch(r"glut[A-Z]\w*", name) and name not in listed:
            out.append(("GLUT", "freeglut-undeclared", name))
# GLX: its core versions, and GLX_ARB_get_proc_address (what glx.h declares before its
# extensions).
glx_section, declared = "1.0", False
for line in open(os.path.join(inc, "glx.h")):
    if line.startswith("#ifndef GLX_GLXEXT_LEGACY"):
        break
    # the version comments before the first function head the types' blocks
    m = re.match(r"/\*\s*GLX (1\.\d) and later", line)
    if m and declared:
        glx_section = m.group(1)
    if "GLX_ARB_get_proc_address" in line:
        glx_section = "ARB_get_proc_address"
    m = re.match(r"extern\s.*?\b(glX[A-Z]\w*)\s*\(", line)
    if m:
        declared = True
        out.append(("GLX", glx_section, m.group(1)))
# The extensions grafika advertises beyond OpenGL 1.3's ARB ones (glext.h).
EXTENSIONS = [
    "GL_ARB_window_pos",
    "GL_EXT_vertex_array",
    "GL_EXT_texture3D",
    "GL_ARB_vertex_buffer_object",
]
ext = []
current = None
for line in open(os.path.join(inc, "glext.h")):
    m = re.match(r"#ifndef (GL_\w+)$", line.strip())
    if m and m.group(1) in EXTENSIONS:
        current = m.group(1)[3:]
    elif current and line.startswith(f"#endif /* GL_{current} */"):
        current = None
    m = re.match(r"GLAPI\s.*?\b(gl[A-Z]\w*)\s*\(", line)
    if current and m:
        ext.append(("GL", current, m.group(1)))
# Extensions whose calls glext.h declares only in the core version that took them in (the
# extension's own block is empty): the names are checked against that block.
IN_CORE = {
    "GL_ARB_map_buffer_range": ("GL_VERSION_3_0", ["glMapBufferRange", "glFlushMappedBufferRange"]),
}
for extension, (block, names) in IN_CORE.items():
    declared, current = set(), False
    for line in open(os.path.join(inc, "glext.h")):
        if line.strip() == f"#ifndef {block}":
            current = True
        elif current and line.startswith(f"#endif /* {block} */"):
            current = False
        m = re.match(r"GLAPI\s.*?\b(gl[A-Z]\w*)\s*\(", line)
        if current and m:
            declared.add(m.group(1))
    for name in names:
        assert name in declared, f"{name} is not in glext.h's {block}"
        ext.append(("GL", extension[3:], name))
seen, lines = set(), []
# The aliases come last, after GLUT, as the support matrix lists them.
for api, s, name in out + arb + ext:
    if name not in seen:
        seen.add(name)
        lines.append(f"{api} {s} {name}")
with open(os.path.join(here, "entry-points.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"{len(lines)} entry points")
