#!/usr/bin/env python3
"""Prints how far two 8-bit RGB/RGBA PNGs of one size are apart: the largest channel difference
and how many pixels differ by more than a threshold (default 2). Standard library only."""
import struct
import sys
import zlib


def read(path):
    data = open(path, "rb").read()
    pos, chunks = 8, []
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        chunks.append((data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]))
        pos += 12 + n
    w, h, depth, ctype = struct.unpack(">IIBB", chunks[0][1][:10])
    if depth != 8 or ctype not in (2, 6):
        raise SystemExit("%s: only 8-bit RGB/RGBA" % path)
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(b"".join(c for t, c in chunks if t == b"IDAT"))
    stride, rows, prev = w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)][f]
            line[i] = (line[i] + pred) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, rows


a, b = read(sys.argv[1]), read(sys.argv[2])
limit = int(sys.argv[3]) if len(sys.argv) > 3 else 2
worst = max(max(abs(p - q) for p, q in zip(pa, pb)) for ra, rb in zip(a[2], b[2]) for pa, pb in zip(ra, rb))
bad = sum(1 for ra, rb in zip(a[2], b[2]) for pa, pb in zip(ra, rb) if max(abs(p - q) for p, q in zip(pa, pb)) > limit)
print("max channel difference %d, %d pixels differ by more than %d" % (worst, bad, limit))
