#!/usr/bin/env python3
"""Writes colorsys_vectors.txt: colour-model conversions computed independently of grafika, by
Python's standard `colorsys` module (HSV, HLS) and the slides' formulas (CMY, CMYK, slides 443 and
445), for tests/color_models.rs. Run from anywhere: python3 colorsys_vectors.py

Line formats (hue in degrees = colorsys hue x 360; all other components in [0, 1]):
  rgb R G B  hsv H S V  hls H L S  cmyk C M Y K      (from RGB)
  hsv H S V  rgb R G B                                (colorsys.hsv_to_rgb)
  hls H L S  rgb R G B                                (colorsys.hls_to_rgb)
"""
import colorsys
import os
import random

rng = random.Random(438)
levels = [0.0, 0.2, 0.4, 0.5, 0.6, 0.8, 1.0]
rgbs = [(r, g, b) for r in levels for g in levels for b in levels]
rgbs += [(rng.random(), rng.random(), rng.random()) for _ in range(300)]

lines = []
for r, g, b in rgbs:
    h, s, v = colorsys.rgb_to_hsv(r, g, b)
    hh, l, ss = colorsys.rgb_to_hls(r, g, b)
    c, m, y = 1 - r, 1 - g, 1 - b
    k = min(c, m, y)
    lines.append(
        "rgb %.17g %.17g %.17g hsv %.17g %.17g %.17g hls %.17g %.17g %.17g cmyk %.17g %.17g %.17g %.17g"
        % (r, g, b, h * 360, s, v, hh * 360, l, ss, c - k, m - k, y - k, k)
    )
for _ in range(300):
    h, s, v = rng.random(), rng.random(), rng.random()
    lines.append("hsv %.17g %.17g %.17g rgb %.17g %.17g %.17g" % ((h * 360, s, v) + colorsys.hsv_to_rgb(h, s, v)))
for _ in range(300):
    h, l, s = rng.random(), rng.random(), rng.random()
    lines.append("hls %.17g %.17g %.17g rgb %.17g %.17g %.17g" % ((h * 360, l, s) + colorsys.hls_to_rgb(h, l, s)))

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "colorsys_vectors.txt")
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
print("wrote %d vectors to %s" % (len(lines), out))
