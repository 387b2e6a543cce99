#!/usr/bin/env python3
"""Fetches grafika's embedded default outline font: Go Regular (Go-Regular.ttf, 140 KB) from
Debian's fonts-go package, checked against the SHA-256 Debian's archive lists for it, and writes
it with its licence beside this script.

The Go fonts are by Bigelow & Holmes for the Go project, under the BSD 3-clause licence (written
to LICENSE-Go-fonts.txt from the package's copyright file).

Usage: python3 make_default_font.py   (needs network access to deb.debian.org)
"""
import hashlib
import io
import lzma
import os
import tarfile
import urllib.request

URL = "http://deb.debian.org/debian/pool/main/f/fonts-go/fonts-go_0~20170330-1_all.deb"
SHA256 = "6d1f3b1ee1e3d5a25be14137a5c47a732d4c02f7282ea6babf697a002479aa88"  # Debian 12's Packages
FONT = "./usr/share/fonts/fonts-go/Go-Regular.ttf"
COPYRIGHT = "./usr/share/doc/fonts-go/copyright"

deb = urllib.request.urlopen(URL).read()
if hashlib.sha256(deb).hexdigest() != SHA256:
    raise SystemExit("checksum mismatch for " + URL)
# A .deb is an ar archive: "!<arch>\n", then 60-byte member headers.
assert deb[:8] == b"!<arch>\n"
pos, members = 8, {}
while pos < len(deb):
    header = deb[pos:pos + 60]
    name = header[:16].decode().strip().rstrip("/")
    size = int(header[48:58].decode().strip())
    members[name] = deb[pos + 60:pos + 60 + size]
    pos += 60 + size + (size & 1)
data = members["data.tar.xz"]
with tarfile.open(fileobj=io.BytesIO(lzma.decompress(data))) as tar:
    font = tar.extractfile(FONT).read()
    copyright_text = tar.extractfile(COPYRIGHT).read().decode()
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "Go-Regular.ttf"), "wb") as f:
    f.write(font)
with open(os.path.join(here, "LICENSE-Go-fonts.txt"), "w") as f:
    f.write(copyright_text)
print("wrote Go-Regular.ttf (%d bytes) and LICENSE-Go-fonts.txt" % len(font))
