#!/usr/bin/env python3
"""Checks glut_bitmap_fonts.rs (freeglut's tables) against the X11 fonts they were made from:
misc-fixed 8x13 and 9x15 from Debian's xfonts-base, Adobe Times and Helvetica at 75 dpi from
xfonts-75dpi (PCF files, SHA-256-checked .debs). For every printable ISO 8859-1 character it
compares the glyph's advance and its ink, placed in freeglut's box (height, x and y origin),
with the PCF glyph's bitmap at its bearings, and prints the number of differences per font.

Result (2026-12-15, Debian 12's xfonts-base 1.0.5+nmu1 and xfonts-75dpi 1.0.5): 191 printable
characters per font, differing — 8x13: 35, 9x15: 10, Times 10: 5, Times 24: 5, Helvetica 10: 6,
12: 4, 18: 6. In every font the apostrophe, hyphen and grave (39, 45, 96) differ: freeglut's
tables come from XFree86 4.3.0's fonts, and X.org has since redrawn those glyphs, a few more
in the 75 dpi fonts (Times 10 'y', Helvetica 12 'f', Helvetica 18 'j', some accented letters)
and more of misc-fixed 8x13. All other glyphs are identical in bits and advance, so the tables
are the X fonts as freeglut took them; grafika keeps freeglut's version, which is what GLUT
programs draw.

Usage: python3 check_bitmap_fonts_against_x11.py   (needs network access to deb.debian.org)
"""
import gzip
import hashlib
import io
import lzma
import os
import re
import struct
import tarfile
import urllib.request

DEBS = {
    "xfonts-base": ("pool/main/x/xfonts-base/xfonts-base_1.0.5+nmu1_all.deb",
                    "24446137c63de94283dc808eef438918e243f518629844289a5af50a8e0aec23"),
    "xfonts-75dpi": ("pool/main/x/xfonts-75dpi/xfonts-75dpi_1.0.5_all.deb",
                     "5f2ba56e3c57e494fab35c4907c4be6026aa6d0e94eecbd37f957c8a6b8746ed"),
}
# Rust name -> (package, PCF file)
FONTS = {
    "FIXED_8_BY_13": ("xfonts-base", "usr/share/fonts/X11/misc/8x13-ISO8859-1.pcf.gz"),
    "FIXED_9_BY_15": ("xfonts-base", "usr/share/fonts/X11/misc/9x15-ISO8859-1.pcf.gz"),
    "TIMES_ROMAN_10": ("xfonts-75dpi", "usr/share/fonts/X11/75dpi/timR10-ISO8859-1.pcf.gz"),
    "TIMES_ROMAN_24": ("xfonts-75dpi", "usr/share/fonts/X11/75dpi/timR24-ISO8859-1.pcf.gz"),
    "HELVETICA_10": ("xfonts-75dpi", "usr/share/fonts/X11/75dpi/helvR10-ISO8859-1.pcf.gz"),
    "HELVETICA_12": ("xfonts-75dpi", "usr/share/fonts/X11/75dpi/helvR12-ISO8859-1.pcf.gz"),
    "HELVETICA_18": ("xfonts-75dpi", "usr/share/fonts/X11/75dpi/helvR18-ISO8859-1.pcf.gz"),
}


def deb_files(package):
    path, sha = DEBS[package]
    deb = urllib.request.urlopen("http://deb.debian.org/debian/" + path).read()
    if hashlib.sha256(deb).hexdigest() != sha:
        raise SystemExit("checksum mismatch for " + path)
    pos, members = 8, {}
    while pos < len(deb):
        h = deb[pos:pos + 60]
        name, size = h[:16].decode().strip().rstrip("/"), int(h[48:58].decode().strip())
        members[name] = deb[pos + 60:pos + 60 + size]
        pos += 60 + size + (size & 1)
    data = next(v for k, v in members.items() if k.startswith("data.tar"))
    raw = lzma.decompress(data) if data[:6] == b"\xfd7zXZ\x00" else gzip.decompress(data)
    return tarfile.open(fileobj=io.BytesIO(raw))


def parse_pcf(data):
    """glyphs[code] = (advance, left bearing, ascent, rows of bits as strings '0'/'1')."""
    assert data[:4] == b"\x01fcp"
    n = struct.unpack("<I", data[4:8])[0]
    toc = {}
    for i in range(n):
        t, fmt, size, off = struct.unpack("<IIII", data[8 + 16 * i:24 + 16 * i])
        toc[t] = (fmt, off)

    def table(t):
        fmt, off = toc[t]
        f = struct.unpack("<I", data[off:off + 4])[0]
        return f, off + 4, ">" if f & 4 else "<"

    f, p, e = table(1 << 2)  # metrics
    metrics = []
    if f & 0x100:  # compressed
        (count,) = struct.unpack(e + "H", data[p:p + 2]); p += 2
        for i in range(count):
            lb, rb, w, a, d = [b - 0x80 for b in data[p:p + 5]]; p += 5
            metrics.append((lb, rb, w, a, d))
    else:
        (count,) = struct.unpack(e + "I", data[p:p + 4]); p += 4
        for i in range(count):
            lb, rb, w, a, d, _ = struct.unpack(e + "hhhhhH", data[p:p + 12]); p += 12
            metrics.append((lb, rb, w, a, d))
    f, p, e = table(1 << 3)  # bitmaps
    (count,) = struct.unpack(e + "I", data[p:p + 4]); p += 4
    offsets = struct.unpack(e + "%dI" % count, data[p:p + 4 * count]); p += 4 * count
    sizes = struct.unpack(e + "4I", data[p:p + 16]); p += 16
    pad = 1 << (f & 3)
    msb_bit = bool(f & 8)
    scan_unit = 1 << ((f >> 4) & 3)
    bits = data[p:p + sizes[f & 3]]
    f, p, e = table(1 << 5)  # encodings
    min_b2, max_b2, min_b1, max_b1, default = struct.unpack(e + "5H", data[p:p + 10]); p += 10
    cols = max_b2 - min_b2 + 1
    glyphs = {}
    for code in range(min_b2, max_b2 + 1):
        (idx,) = struct.unpack(e + "H", data[p + 2 * (code - min_b2):p + 2 * (code - min_b2) + 2])
        if idx == 0xFFFF:
            continue
        lb, rb, w, a, d = metrics[idx]
        width, height = rb - lb, a + d
        stride = ((width + 7) // 8 + pad - 1) // pad * pad
        rows = []
        for r in range(height):
            line = bits[offsets[idx] + r * stride: offsets[idx] + (r + 1) * stride]
            if not msb_bit:
                line = bytes(int("{:08b}".format(b)[::-1], 2) for b in line)
            rows.append("".join("{:08b}".format(b) for b in line)[:width])
        glyphs[code] = (w, lb, a, rows)
    return glyphs


def parse_rust(text):
    fonts = {}
    for m in re.finditer(r"pub\(crate\) static (\w+): BitmapFont = BitmapFont \{(.*?)\n\};", text, re.S):
        body = m.group(2)
        get = lambda k: re.search(r"%s: ([^,]+)," % k, body).group(1)
        offsets = [int(v) for v in re.findall(r"\d+", re.search(r"offsets: &\[([^\]]*)\]", body).group(1))]
        data = [int(v) for v in re.findall(r"\d+", re.search(r"data: &\[([^\]]*)\]", body).group(1))]
        fonts[m.group(1)] = (int(get("height")), float(get("xorig")), float(get("yorig")), offsets, data)
    return fonts


here = os.path.dirname(os.path.abspath(__file__))
ours = parse_rust(open(os.path.join(here, "glut_bitmap_fonts.rs")).read())
tars = {}
for name, (package, member) in FONTS.items():
    tar = tars.setdefault(package, deb_files(package))
    pcf = parse_pcf(gzip.decompress(tar.extractfile("./" + member).read()))
    height, xorig, yorig, offsets, data = ours[name]
    bad = []
    for code in range(32, 256):
        if code in range(127, 160) or code not in pcf:
            continue
        at = offsets[code]
        width = data[at]
        stride = (width + 7) // 8
        rows = data[at + 1:at + 1 + stride * height]
        ink_ours = {(x, y) for y in range(height) for x in range(width)
                    if rows[y * stride + x // 8] & (0x80 >> (x % 8))}
        # Our box: x from −xorig, y from −yorig (bottom row first) relative to the pen.
        ink_ours = {(x - int(xorig), y - int(yorig)) for x, y in ink_ours}
        w, lb, a, prows = pcf[code]
        ink_x11 = {(lb + x, a - 1 - r) for r, row in enumerate(prows) for x, ch in enumerate(row) if ch == "1"}
        if width != w or ink_ours != ink_x11:
            bad.append(code)
    print("%-15s %s: %d of %d characters differ %s" % (name, os.path.basename(member), len(bad),
          len([c for c in range(32, 256) if c not in range(127, 160) and c in pcf]), bad[:10]))
