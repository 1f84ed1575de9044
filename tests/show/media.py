# Reading what `versor render` writes with Python's standard library only (struct, zlib), an independent
# reader of the files: a float WAV's channels (RIFF chunks, WAVE_FORMAT_IEEE_FLOAT or EXTENSIBLE) and a
# PNG's pixels (its IHDR, IDAT inflated by zlib, the five row filters of the PNG specification undone).
import math, os, signal, struct, subprocess, sys, zlib


def check(ok, what):
    if not ok:
        print("FAIL: " + what)
        sys.exit(1)
    print("ok: " + what)


def wav(path):
    """(rate, channels, frames as a list of per-channel lists) of a 32-bit float WAV; checks its sizes."""
    raw = open(path, "rb").read()
    check(raw[:4] == b"RIFF" and raw[8:12] == b"WAVE", "%s is a RIFF WAVE file" % path)
    check(struct.unpack("<I", raw[4:8])[0] == len(raw) - 8, "%s: the RIFF size is the file's" % path)
    at, rate, channels, data = 12, 0, 0, None
    while at + 8 <= len(raw):
        cid, size = raw[at:at + 4], struct.unpack("<I", raw[at + 4:at + 8])[0]
        if cid == b"fmt ":
            tag, channels, rate = struct.unpack("<HHI", raw[at + 8:at + 16])
            bits = struct.unpack("<H", raw[at + 22:at + 24])[0]
            check(bits == 32 and tag in (3, 0xFFFE), "%s holds 32-bit float samples" % path)
        elif cid == b"data":
            data = raw[at + 8:at + 8 + size]
            check(len(data) == size, "%s: the data chunk is whole" % path)
        at += 8 + size + (size & 1)
    n = len(data) // (4 * channels)
    flat = struct.unpack("<%df" % (n * channels), data[:n * channels * 4])
    return rate, channels, [list(flat[c::channels]) for c in range(channels)]


def rms(x):
    return math.sqrt(sum(v * v for v in x) / max(1, len(x)))


def finite(x):
    return all(math.isfinite(v) for v in x)


def png(path):
    """(width, height, rows of bytes, bytes per pixel) of an 8-bit RGB or RGBA PNG."""
    raw = open(path, "rb").read()
    if raw[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + " is not a PNG")
    at, idat, w, h, bpp = 8, b"", 0, 0, 0
    while at < len(raw):
        size = struct.unpack(">I", raw[at:at + 4])[0]
        kind, body = raw[at + 4:at + 8], raw[at + 8:at + 8 + size]
        if zlib.crc32(kind + body) != struct.unpack(">I", raw[at + 8 + size:at + 12 + size])[0]:
            raise ValueError(path + ": bad CRC in " + kind.decode())
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(path + ": not 8-bit RGB/RGBA")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + size
    data = zlib.decompress(idat)
    stride, rows, prev = w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = data[y * (stride + 1)], bytearray(data[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, rows, bpp


def whole_png(path):
    """Whether the file is a PNG whose chunks all pass their CRC and whose pixels inflate."""
    try:
        png(path)
        return True
    except (ValueError, zlib.error, struct.error, IndexError):
        return False


def lit(rows, bpp, background=(0, 0, 0)):
    """How many pixels differ from the background."""
    n = 0
    for r in rows:
        for i in range(0, len(r), bpp):
            if tuple(r[i:i + 3]) != background:
                n += 1
    return n


def differing(a, b, bpp):
    return sum(1 for ra, rb in zip(a, b) for i in range(0, len(ra), bpp) if ra[i:i + 3] != rb[i:i + 3])


def render(versor, *args, timeout=60):
    r = subprocess.run([versor, "render", *args], capture_output=True, text=True, timeout=timeout)
    return r.returncode, r.stdout, r.stderr
