# Picture and sound agree frame by frame (patches/sweep.toml: a ball 3 m ahead crossing from x = −2.5 m
# at 5 m/s, a camera at the listener with a 60° vertical field of view, 160×90, 10 fps, stereo).
# Picture k is the Scene after step k + 1, so the ball is at x_k = −2.5 + 0.5 (k + 1) m: its pixels'
# centroid sits at 80 + x_k / (3 · tan 30° · 16/9) · 80 (the pinhole projection). Frame k's snapshot is
# stamped with the sample its frame ends at, (k + 1) · 4800, and the sound glides there from x_{k−1}, heard
# d/c later (d the distance, c = 343 m/s); so at the middle of frame k's samples it is at
#     x = x_{k−1} + (½ − d·sr / (c · 4800)) (x_k − x_{k−1}),
# and its left/right balance is stereo's equal-power law there: θ = π/4 (1 − y), y = −x / d (the lateral
# component, left positive), L/R = cot θ.
#   /usr/bin/python3 agree.py <versor> <sweep.toml> <work folder>
import math, os, shutil, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, wav, png, rms, render

versor, patch, work = sys.argv[1:4]
out = os.path.join(work, "agree_%d" % os.getpid())
shutil.rmtree(out, ignore_errors=True)
code, stdout, stderr = render(versor, patch, "--seconds", "1", "--no-video", "--quiet", "--out", out)
check(code == 0, "versor render exits 0 (%s)" % stderr.strip())
rate, channels, (left, right) = wav(os.path.join(out, "audio.wav"))
check(rate == 48000 and channels == 2, "stereo at 48 kHz")
per_frame = rate // 10
pixels_per_metre = 80 / (3 * math.tan(math.radians(30)) * 16 / 9)


def x_of(k):
    return -2.5 + 0.5 * (k + 1)


for k in range(10):
    w, h, rows, bpp = png(os.path.join(out, "frames", "%06d.png" % k))
    lit = [i // bpp for r in rows for i in range(0, len(r), bpp) if r[i] > 0]
    centroid = sum(lit) / len(lit) + 0.5 - w / 2
    expected = x_of(k) * pixels_per_metre
    check(abs(centroid - expected) < 1, "frame %d: the ball is drawn at %+.2f px (projection: %+.2f)" %
          (k, centroid, expected))
    if k == 0:
        continue  # its sound glides from the start, before any picture
    d = math.hypot(x_of(k), 3)
    x = x_of(k - 1) + (0.5 - d * rate / (343 * per_frame)) * (x_of(k) - x_of(k - 1))
    theta = math.pi / 4 * (1 + x / math.hypot(x, 3))
    law = 20 * math.log10(math.cos(theta) / math.sin(theta))
    a, b = k * per_frame, (k + 1) * per_frame
    db = 20 * math.log10(rms(left[a:b]) / rms(right[a:b]))
    check(abs(db - law) < 0.25, "frame %d: heard %+.2f dB left of right (the law at x = %+.3f m: %+.2f dB)" %
          (k, db, x, law))
shutil.rmtree(out, ignore_errors=True)
