#!/usr/bin/env python3
"""Runs piglit's OpenGL 1.0-1.3 groups (`spec@!opengl 1.0` ... `1.3` of Debian's piglit package)
and the groups of the 1.x-era extensions grafika advertises (GROUPS below), without the
multisample `samples=N` variants, on grafika's libGL.so.1 and on Mesa llvmpipe, each
test binary with -auto under its own Xvfb server (PIGLIT_PLATFORM=glx, grafika's library first
on LD_LIBRARY_PATH), and writes tests/piglit/results.md: pass / fail / skip / crash / timeout
per test for both, and the totals. Needs piglit, xvfb and `cargo xtask gl` (run first).

With --check FILE (what `cargo xtask piglit` and CI run): grafika only, each result compared
with FILE, the expected results — every test FILE does not list must pass, every listed one
must give its listed result (one listed as timing out may pass on a faster machine); any
change is printed and the exit status is 1. With
--write-expected FILE the list is written from a run (the reasons of the tests already listed
kept, a skip's reason taken from what piglit printed, a new failure's marked "reason?").

Usage: tests/piglit/run.py [-j N] [--grafika-only] [--check FILE | --write-expected FILE]
       [NAME_REGEX]"""
import argparse
import ast
import concurrent.futures
import gzip
import os
import re
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PIGLIT = "/usr/lib/x86_64-linux-gnu/piglit"
GL_DIR = os.path.join(ROOT, "target", "gl")
RESULTS = ("pass", "fail", "skip", "crash", "timeout")


# The OpenGL 1.0-1.3 groups, and the groups of the 1.x-era extensions grafika advertises that
# piglit has tests for.
GROUPS = (
    r"spec@(!opengl 1\.[0-3]|arb_vertex_buffer_object|arb_pixel_buffer_object"
    r"|arb_map_buffer_range|arb_texture_cube_map|ext_packed_depth_stencil|sgis_generate_mipmap"
    r"|ext_texture_env_combine)@"
)


def tests(pattern):
    """(name, argv) of each test of the groups."""
    profile = ET.parse(gzip.open(os.path.join(PIGLIT, "tests", "opengl.xml.gz"))).getroot()
    out = []
    for t in profile.iter("Test"):
        name = t.get("name")
        if not re.match(GROUPS, name) or "samples=" in name:
            continue
        if pattern and not re.search(pattern, name):
            continue
        options = {o.get("name"): o.get("value") for o in t.iter("option")}
        argv = ast.literal_eval(options["command"])
        out.append((name, argv))
    return out


def run_one(argv, grafika):
    """(result, note) of one test binary: pass, fail, skip, warn, crash or timeout, and the
    last line it printed that says why (for a skip, what it requires)."""
    env = dict(os.environ, PIGLIT_PLATFORM="glx", PIGLIT_NO_FAST_SKIP="1")
    if grafika:
        env["LD_LIBRARY_PATH"] = GL_DIR
    else:
        env.pop("LD_LIBRARY_PATH", None)
        env.update(GALLIUM_DRIVER="llvmpipe", LIBGL_ALWAYS_SOFTWARE="1")
    exe = os.path.join(PIGLIT, "bin", argv[0])
    if not os.path.exists(exe):
        return "missing", ""
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", exe] + argv[1:] + ["-auto"]
    # Its own session, so that a test that times out is killed with its X server (killing
    # xvfb-run alone leaves the test binary running).
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, start_new_session=True)
    try:
        stdout, stderr = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return "timeout", "runs longer than 60 s"
    text = stdout + stderr
    lines = [l.strip() for l in text.splitlines() if l.strip() and "PIGLIT:" not in l]
    why = [l for l in lines if re.search(r"requires|Requested|not supported|Failed to create", l)]
    note = (why or lines or [""])[-1]
    results = re.findall(r'PIGLIT: \{"result": "(\w+)"', stdout)
    if results:
        return results[-1], note
    result = "crash" if p.returncode not in (0, 1) else ("fail" if p.returncode == 1 else "skip")
    return result, note


def read_expected(path):
    """{test name: (result, reason)} of an expected-results file: `RESULT | NAME | REASON`
    lines, `#` comments."""
    out = {}
    for line in open(path):
        if not line.strip() or line.startswith("#"):
            continue
        result, name, reason = (f.strip() for f in line.split(" | ", 2))
        out[name] = (result, reason)
    return out


def write_expected(path, rows, old):
    """The expected-results file of `rows` (name, result, note)."""
    lines = [
        "# piglit's OpenGL 1.0-1.3 and extension tests (tests/piglit/run.py) that do not pass on grafika,",
        "# one `RESULT | TEST | REASON` line each; every test not listed must pass. `cargo xtask",
        "# piglit` (and CI) fails on any change: a new failure, or a listed test that now passes",
        "# (take it off the list). Skips are the tests that ask for more than OpenGL 1.3 — piglit",
        "# checks the version and extensions first; the reason is what piglit printed.",
    ]
    for name, result, note in rows:
        if result == "pass":
            continue
        reason = old.get(name, (None, None))[1] if old.get(name, (None,))[0] == result else None
        if not reason:
            reason = note if result in ("skip", "timeout") and note else "reason?"
        lines.append(f"{result} | {name} | {reason}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def results_md(rows):
    """tests/piglit/results.md from `rows` (name, grafika's result, llvmpipe's result)."""
    ours = [o for _, o, _ in rows]
    mesa = [m for _, _, m in rows]
    count = lambda col, r: sum(1 for x in col if x == r)
    both = sum(1 for _, o, m in rows if o == "pass" and m == "pass")
    lines = [
        "# piglit: OpenGL 1.0-1.3 and its era's extensions on grafika and on Mesa llvmpipe",
        "",
        "Written by `tests/piglit/run.py` (Debian 12's piglit, GLX under Xvfb, `-auto`; the",
        "`samples=N` variants left out). grafika: its libGL.so.1 from `cargo xtask gl`; Mesa:",
        "22.3.6 llvmpipe. Why each test that does not pass on grafika does not:",
        "`tests/piglit/expected.txt`.",
        "",
        "| | pass | fail | skip | crash | timeout |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for label, col in (("grafika", ours), ("llvmpipe", mesa)):
        lines.append(f"| {label} | " + " | ".join(str(count(col, r)) for r in RESULTS) + " |")
    skipped = sum(1 for _, o, m in rows if o == "skip" and m == "pass")
    core = [(n, o, m) for n, o, m in rows if n.startswith("spec@!opengl")]
    core_both = sum(1 for _, o, m in core if o == "pass" and m == "pass")
    core_mesa = sum(1 for _, _, m in core if m == "pass")
    lines += ["", f"Passing on both: {both} of {count(mesa, 'pass')} that llvmpipe passes — in the "
              f"OpenGL 1.0-1.3 groups {core_both} of {core_mesa}, in the extension groups "
              f"{both - core_both} of {count(mesa, 'pass') - core_mesa}.",
              f"{skipped} skip on grafika where llvmpipe (a GL 4.5 compatibility context) passes: they",
              "ask for more than OpenGL 1.3 (GLSL, a newer GL version, extensions grafika does not",
              "advertise), which piglit checks before it runs them.", "",
              "| test | grafika | llvmpipe |", "| --- | --- | --- |"]
    lines += [f"| `{n}` | {o} | {m} |" for n, o, m in rows]
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines[7:11]))
    print(f"passing on both: {both} (OpenGL 1.0-1.3 groups: {core_both} of {core_mesa})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--grafika-only", action="store_true")
    ap.add_argument("--check")
    ap.add_argument("--write-expected")
    ap.add_argument("pattern", nargs="?")
    a = ap.parse_args()
    if not os.path.exists(os.path.join(GL_DIR, "libGL.so.1")):
        sys.exit("run `cargo xtask gl` first")
    if not os.path.exists(os.path.join(PIGLIT, "bin")):
        sys.exit("piglit is not installed (Debian's package piglit)")
    todo = tests(a.pattern)
    with concurrent.futures.ThreadPoolExecutor(a.j) as pool:
        ours = list(pool.map(lambda t: run_one(t[1], True), todo))
        mesa = None
        if not (a.grafika_only or a.check):
            mesa = list(pool.map(lambda t: run_one(t[1], False), todo))
    names = [t[0] for t in todo]
    if a.write_expected:
        old = read_expected(a.write_expected) if os.path.exists(a.write_expected) else {}
        rows = sorted((n, r, note) for n, (r, note) in zip(names, ours))
        write_expected(a.write_expected, rows, old)
    if mesa is not None:
        results_md(sorted(zip(names, (r for r, _ in ours), (r for r, _ in mesa))))
    if a.check:
        expected = read_expected(a.check)
        changes = []
        for n, (r, note) in sorted(zip(names, ours)):
            want = expected.get(n, ("pass", ""))[0]
            # A test listed as timing out may finish in time on a faster machine.
            if r != want and not (want == "timeout" and r == "pass"):
                changes.append(f"{n}: {r} (expected {want}){': ' + note if note else ''}")
        passed = sum(1 for r, _ in ours if r == "pass")
        print(f"piglit on grafika: {passed} of {len(ours)} pass; {len(changes)} change(s) from "
              f"{os.path.relpath(a.check, ROOT)}")
        for c in changes:
            print("  " + c)
        sys.exit(1 if changes else 0)


if __name__ == "__main__":
    main()
