#!/usr/bin/env python3
"""Runs piglit's OpenGL 1.0-1.3 groups (`spec@!opengl 1.0` ... `1.3` of Debian's piglit package,
without the multisample `samples=N` variants) on grafika's libGL.so.1 and on Mesa llvmpipe, each
test binary with -auto under its own Xvfb server (PIGLIT_PLATFORM=glx, grafika's library first
on LD_LIBRARY_PATH), and writes tests/piglit/results.md: pass / fail / skip / crash / timeout
per test for both, and the totals. Needs piglit, xvfb and `cargo xtask gl` (run first).
Usage: tests/piglit/run.py [-j N] [NAME_REGEX]"""
import argparse
import ast
import concurrent.futures
import gzip
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PIGLIT = "/usr/lib/x86_64-linux-gnu/piglit"
GL_DIR = os.path.join(ROOT, "target", "gl")


def tests(pattern):
    """(name, argv) of each test of the groups."""
    profile = ET.parse(gzip.open(os.path.join(PIGLIT, "tests", "opengl.xml.gz"))).getroot()
    out = []
    for t in profile.iter("Test"):
        name = t.get("name")
        if not re.match(r"spec@!opengl 1\.[0-3]@", name) or "samples=" in name:
            continue
        if pattern and not re.search(pattern, name):
            continue
        options = {o.get("name"): o.get("value") for o in t.iter("option")}
        argv = ast.literal_eval(options["command"])
        out.append((name, argv))
    return out


def run_one(argv, grafika):
    """The result of one test binary: pass, fail, skip, warn, crash or timeout."""
    env = dict(os.environ, PIGLIT_PLATFORM="glx", PIGLIT_NO_FAST_SKIP="1")
    if grafika:
        env["LD_LIBRARY_PATH"] = GL_DIR
    else:
        env.pop("LD_LIBRARY_PATH", None)
        env.update(GALLIUM_DRIVER="llvmpipe", LIBGL_ALWAYS_SOFTWARE="1")
    exe = os.path.join(PIGLIT, "bin", argv[0])
    if not os.path.exists(exe):
        return "missing"
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", exe] + argv[1:] + ["-auto"]
    try:
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return "timeout"
    results = re.findall(r'PIGLIT: \{"result": "(\w+)"', p.stdout)
    if results:
        return results[-1]
    return "crash" if p.returncode not in (0, 1) else ("fail" if p.returncode == 1 else "skip")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("pattern", nargs="?")
    a = ap.parse_args()
    if not os.path.exists(os.path.join(GL_DIR, "libGL.so.1")):
        sys.exit("run `cargo xtask gl` first")
    todo = tests(a.pattern)
    with concurrent.futures.ThreadPoolExecutor(a.j) as pool:
        ours = list(pool.map(lambda t: run_one(t[1], True), todo))
        mesa = list(pool.map(lambda t: run_one(t[1], False), todo))
    rows = sorted(zip((t[0] for t in todo), ours, mesa))
    count = lambda col, r: sum(1 for x in col if x == r)
    both = sum(1 for _, o, m in rows if o == "pass" and m == "pass")
    lines = [
        "# piglit: OpenGL 1.0-1.3 on grafika and on Mesa llvmpipe",
        "",
        "Written by `tests/piglit/run.py` (Debian 12's piglit, GLX under Xvfb, `-auto`; the",
        "`samples=N` variants left out). grafika: its libGL.so.1 from `cargo xtask gl`; Mesa:",
        "22.3.6 llvmpipe.",
        "",
        "| | pass | fail | skip | crash | timeout |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for label, col in (("grafika", ours), ("llvmpipe", mesa)):
        lines.append(f"| {label} | " + " | ".join(str(count(col, r)) for r in ("pass", "fail", "skip", "crash", "timeout")) + " |")
    skipped = sum(1 for _, o, m in rows if o == "skip" and m == "pass")
    lines += ["", f"Passing on both: {both} of {sum(1 for m in mesa if m == 'pass')} that llvmpipe passes.",
              f"{skipped} skip on grafika where llvmpipe (a GL 4.5 compatibility context) passes: they",
              "ask for more than OpenGL 1.3 (GLSL, GL 1.4's glWindowPos, extensions grafika does not",
              "advertise), which piglit checks before it runs them.", "",
              "| test | grafika | llvmpipe |", "| --- | --- | --- |"]
    lines += [f"| `{n}` | {o} | {m} |" for n, o, m in rows]
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines[6:11]))
    print(f"passing on both: {both}")


if __name__ == "__main__":
    main()
