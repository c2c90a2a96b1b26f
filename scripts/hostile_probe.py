#!/usr/bin/env python3
"""The hostile probe: each case of the file-safety issue run against the built CLI, printed as a
Markdown table (case, exit status, seconds, peak RSS, what happened). By hand, not in ctest:

    python3 scripts/hostile_probe.py [build/phonglab]

Every case runs in a fresh temporary folder with a 60 s limit. A case passes when the tool ends
in time with exit 0, 1 or 2, loses no file, and says what the issue asks."""

import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

EXE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/phonglab")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT = os.path.join(ROOT, "presets", "library", "default.json")
GOLD = os.path.join(ROOT, "presets", "library", "gold.json")
ENV = dict(os.environ, LP_NUM_THREADS="1", MESA_SHADER_CACHE_DISABLE="true", DISPLAY="", WAYLAND_DISPLAY="")
ROWS = []


def run(args, cwd, env=None, timeout=60):
    """(exit, seconds, peak RSS in MiB, stderr) of one run; exit None when it timed out."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err_file:
        proc = subprocess.Popen([EXE] + args, cwd=cwd, env=env or ENV, stdin=subprocess.DEVNULL,
                                stdout=subprocess.DEVNULL, stderr=err_file)
        code = None
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                code = os.waitstatus_to_exitcode(status)
                if code < 0:
                    code = 128 - code
                break
            if time.monotonic() - start > timeout:
                proc.kill()
                _, _, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.005)
        proc.returncode = 0
        seconds = time.monotonic() - start
        err_file.seek(0)
        err = err_file.read().decode("utf-8", "backslashreplace")
    return code, seconds, usage.ru_maxrss / 1024.0, err


def png(width, height, chunks=(), pixel=b"\x80\x80\x80\xff"):
    def chunk(kind, data, crc=None):
        crc = zlib.crc32(kind + data) if crc is None else crc
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + pixel * width for _ in range(height))
    body = chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    for kind, data, crc in chunks:
        body += chunk(kind, data, crc)
    body += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    return b"\x89PNG\r\n\x1a\n" + body


def text_chunk(key, value, crc=None):
    return (b"tEXt", key.encode() + b"\x00" + value, crc)


def write(path, data, mode="wb"):
    with open(path, mode) as f:
        f.write(data)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def row(case, result, verdict):
    code, seconds, rss, err = result
    first = err.strip().splitlines()[0] if err.strip() else ""
    if len(first) > 110:
        first = first[:110] + "..."
    first = first.replace("|", "\\|").replace("\x1b", "\\x1b")
    shown = "timeout" if code is None else str(code)
    ok = verdict and code in (0, 1, 2)
    ROWS.append(f"| {case} | {shown} | {seconds:.2f} | {'ok' if ok else 'FAIL'} | `{first}` |")


def main():
    if not os.path.exists(EXE):
        sys.exit(f"{EXE}: not built")
    preset = read(DEFAULT).decode()
    with tempfile.TemporaryDirectory(prefix="phonglab-probe-") as d:
        os.chdir(d)
        write("a.png", png(4, 4))
        write("b.png", png(4, 4, pixel=b"\x10\x20\x30\xff"))
        before = read("b.png")
        r = run(["diff", "a.png", "b.png", "-o", "b.png"], d)
        row("diff A B -o B", r, r[0] == 2 and read("b.png") == before)
        os.symlink("b.png", "link.png")
        r = run(["diff", "a.png", "b.png", "-o", "link.png"], d)
        row("diff A B -o (symlink to B)", r, r[0] == 2 and read("b.png") == before)

        write("p.json", preset.encode())
        r = run(["export", "p.json", "--format", "mtl", "-o", "./p.json"], d)
        row("export P.json -o ./P.json", r, r[0] == 2 and read("p.json") == preset.encode())

        os.mkdir("lib")
        write("lib/gold.json", b"mine\n")
        write("lib.mtl", b"newmtl gold\nKd 0.8 0.6 0.2\n")
        r = run(["import", "lib.mtl", "-o", "lib"], d)
        row("import over an existing gold.json", r,
            r[0] == 0 and read("lib/gold.json") == b"mine\n" and os.path.exists("lib/gold-2.json"))

        # Interrupted writes: SIGTERM at staggered moments of 8192^2 renders.
        left = 0
        for i in range(12):
            p = subprocess.Popen([EXE, "render", "--size", "4096x4096", "-o", "big.png"], cwd=d, env=ENV,
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(0.3 + 0.15 * i)
            p.send_signal(signal.SIGTERM)
            p.wait()
            left += sum(1 for n in os.listdir(d) if ".tmp-" in n)
        ROWS.append(f"| SIGTERM during 12 renders | - | - | {'ok' if left == 0 else 'FAIL'} | `{left} temp files left` |")

        os.mkfifo("fifo")
        for case, args in [("FIFO as preset", ["render", "fifo", "-o", "x.png"]),
                           ("FIFO as PNG (diff)", ["diff", "fifo", "a.png"]),
                           ("FIFO as --texture", ["render", "--texture", "fifo", "--size", "8x8", "-o", "x.png"]),
                           ("FIFO as --obj", ["render", "--obj", "fifo", "--size", "8x8", "-o", "x.png"])]:
            r = run(args, d, timeout=10)
            row(case, r, r[0] == 2)
        write("fifo-tex.json", preset.replace('"material": {', '"material": {\n "diffuse_texture": "fifo",').encode())
        r = run(["render", "fifo-tex.json", "--size", "8x8", "-o", "x.png"], d, timeout=10)
        row("FIFO named in a preset", r, r[0] == 2)
        # A real screenshot of an OBJ, whose OBJ is then replaced by a FIFO.
        os.mkdir("shot-models")
        write("shot-models/m.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        run(["render", "--obj", "shot-models/m.obj", "--size", "8x8", "-o", "fifo-shot.png"], d)
        os.remove("shot-models/m.obj")
        os.mkfifo("shot-models/m.obj")
        r = run(["render", "fifo-shot.png", "-o", "x.png"], d, timeout=10)
        row("FIFO named in a screenshot", r, r[0] == 2 and "FIFO" in r[3])

        write("zero.obj", b"mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        r = run(["render", "--obj", "zero.obj", "--size", "8x8", "-o", "x.png"], d, timeout=20)
        row("mtllib /dev/zero", r, r[0] in (0, 2) and r[2] < 400)

        with open("big-texture.png", "wb") as f:
            f.truncate(600 << 20)
        r = run(["render", "--texture", "big-texture.png", "--size", "8x8", "-o", "x.png"], d)
        row(f"600 MB texture (peak RSS {r[2]:.0f} MiB)", r, r[0] == 2 and r[1] < 2)

        forged = bytearray(png(4, 4))
        forged[16:24] = struct.pack(">II", 16384, 16384)
        forged[29:33] = struct.pack(">I", zlib.crc32(bytes(forged[12:29])))
        write("forged.png", bytes(forged) + b"\0" * 1700)
        r = run(["diff", "forged.png", "forged.png"], d)
        row(f"1.7 KB PNG claiming 16384^2 (peak RSS {r[2]:.0f} MiB)", r, r[0] == 2 and r[2] < 400)

        for n in (40000, 80000):
            lines = [f"v {0.5 * __import__('math').cos(6.283185307 * k / n)} {0.5 * __import__('math').sin(6.283185307 * k / n)} 0"
                     for k in range(n)]
            write(f"poly{n}.obj", ("\n".join(lines) + "\nf " + " ".join(str(k + 1) for k in range(n)) + "\n").encode())
            r = run(["render", "--obj", f"poly{n}.obj", "--size", "8x8", "-o", "x.png"], d)
            row(f"one face of {n} vertices", r, r[0] == 0 and r[1] < 10)

        write("tall-a.png", png(1, 16384))
        write("tall-b.png", png(1, 16384, pixel=b"\x81\x80\x80\xff"))
        r = run(["diff", "tall-a.png", "tall-b.png", "-o", "heat.png"], d)
        row("diff -o, heat map over 16384 rows", r, r[0] == 2 and not os.path.exists("heat.png"))

        r = run(["render", "--size", "64x64", "--msaa", "4", "-o", "aa.png"], d)
        r = run(["render", "aa.png", "-o", "aa2.png"], d)
        row("render SHOT.png keeps the shot's MSAA", r, r[0] == 0 and read("aa.png") == read("aa2.png"))

        for bad in ("nan", "inf", "abc"):
            write(f"{bad}.obj", f"v {bad} 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".encode())
            r = run(["render", "--obj", f"{bad}.obj", "--size", "8x8", "-o", "x.png"], d)
            row(f"OBJ `v {bad} 0 0`", r, r[0] == 2 and f"{bad}.obj:1" in r[3])

        os.mkdir("models")
        os.mkdir("elsewhere")
        write("models/tri.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        run(["render", "--obj", "models/tri.obj", "--size", "16x16", "-o", "obj-shot.png"], d)
        r = run(["render", os.path.join(d, "obj-shot.png"), "-o", "again.png"], os.path.join(d, "elsewhere"))
        row("screenshot with --obj, re-rendered elsewhere", r, r[0] == 0)

        # Streamed to the file, so that the probe itself holds no 100 MB (a child's peak RSS
        # counts the forked parent's pages until exec).
        small = png(4, 4)
        with open("huge-chunk.png", "wb") as f:
            f.write(small[:33])  # signature and IHDR
            data_len = len(b"phonglab.preset\x00") + (100 << 20) + len(preset.encode())
            f.write(struct.pack(">I", data_len) + b"tEXt")
            crc = zlib.crc32(b"tEXt" + b"phonglab.preset\x00")
            block = b" " * (1 << 20)
            f.write(b"phonglab.preset\x00")
            for _ in range(100):
                f.write(block)
                crc = zlib.crc32(block, crc)
            f.write(preset.encode())
            crc = zlib.crc32(preset.encode(), crc)
            f.write(struct.pack(">I", crc & 0xFFFFFFFF))
            f.write(small[33:])
        r = run(["render", "huge-chunk.png", "-o", "x.png"], d)
        row(f"100 MB phonglab.preset chunk (peak RSS {r[2]:.0f} MiB)", r, r[0] == 2)
        write("bad-crc.png", png(4, 4, [text_chunk("phonglab.preset", preset.encode(), crc=1)]))
        r = run(["render", "bad-crc.png", "-o", "x.png"], d)
        row("text chunk with a bad CRC", r, r[0] == 2 and "damaged" in r[3])
        write("forged-size.png", png(4, 4, [text_chunk("phonglab.preset", preset.encode()),
                                            text_chunk("phonglab.render", b'{"size": [99999, 1]}')]))
        r = run(["render", "forged-size.png", "-o", "x.png"], d)
        row("phonglab.render size [99999, 1]", r, r[0] == 2)

        write("edge.json", preset.replace('"direction": [-1, 1, 1]', '"direction": [1e30, 1, 1]').encode())
        r = run(["render", "edge.json", "--size", "8x8", "-o", "x.png"], d)
        row("direction 1e30 (the documented edge)", r, r[0] == 0)
        write("nul.json", preset.encode() + b"\0garbage")
        r = run(["render", "nul.json", "--size", "8x8", "-o", "x.png"], d)
        row("NUL byte after the document", r, r[0] == 2)
        write("utf16.json", preset.encode("utf-16"))
        r = run(["render", "utf16.json", "--size", "8x8", "-o", "x.png"], d)
        row("UTF-16 preset", r, r[0] == 2 and "UTF-16" in r[3])

        write("esc.mtl", b"newmtl m\n\x1b]0;pwned\x07 1 2 3\n")
        r = run(["import", "esc.mtl", "-o", "lib"], d)
        row("MTL keyword with an escape sequence", r, "\x1b" not in r[3] and "\x07" not in r[3])
        write("long.mtl", b"newmtl m\n" + b"k" * (10 << 20) + b" 1\n")
        r = run(["import", "long.mtl", "-o", "lib"], d)
        row("MTL with a 10 MB keyword", r, max((len(x) for x in r[3].splitlines()), default=0) < 400)
        write("esc.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\n\x1b]0;pwned\x07 1\nf 1 2 3\n")
        r = run(["render", "--obj", "esc.obj", "--size", "8x8", "-o", "x.png"], d)
        row("OBJ statement with an escape sequence", r, "\x1b" not in r[3] and "\x07" not in r[3])

        env = dict(ENV, PHONGLAB_BREAK_SHADER="#define LIGHT_COUNT")
        r = run(["render", "--size", "8x8", "-o", "broken.png"], d, env=env)
        row("PHONGLAB_BREAK_SHADER on the default scene", r, r[0] == 2)

    print("| case | exit | s | verdict | first line of stderr |")
    print("|---|---|---|---|---|")
    print("\n".join(ROWS))


if __name__ == "__main__":
    main()
