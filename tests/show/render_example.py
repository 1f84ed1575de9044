# `versor render` of one example patch (or of the default piece: "default"), short and small: 1 s of
# sound and 10 frames of 160×90. The sound is as long as asked (round(s · rate) samples), finite and not
# silent; there is one frame per step (⌈s · fps⌉), each a 160×90 PNG; the first shows something, and the
# last differs from the first where the patch moves things ("moves"), or is the same picture where
# nothing drawn moves by itself ("still": moved from outside, by OSC or a device server, or only in the
# sound), read back by Python's zlib.
#   /usr/bin/python3 render_example.py <versor> <patch | default> <work folder> <moves | still>
import math, os, shutil, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, wav, rms, finite, png, lit, differing, render

versor, patch, work, motion = sys.argv[1:5]
name = "default" if patch == "default" else os.path.splitext(os.path.basename(patch))[0]
out = os.path.join(work, "example_%s_%d" % (name, os.getpid()))
shutil.rmtree(out, ignore_errors=True)
seconds, fps = 1.0, 10
args = ([] if patch == "default" else [patch]) + ["--seconds", "1", "--fps", str(fps), "--size", "160x90",
                                                  "--out", out, "--no-video", "--quiet"]
code, stdout, stderr = render(versor, *args)
print(stdout + stderr)
check(code == 0, "%s: versor render exits 0" % name)

rate, channels, data = wav(os.path.join(out, "audio.wav"))
check(all(len(c) == round(seconds * rate) for c in data),
      "%s: %d samples at %d Hz" % (name, round(seconds * rate), rate))
check(all(finite(c) for c in data), "%s: every sample finite" % name)
loudness = max(rms(c) for c in data)
check(loudness > 1e-4, "%s: not silent (the loudest channel's RMS %.2e)" % (name, loudness))

frames = sorted(f for f in os.listdir(os.path.join(out, "frames")))
check(frames == ["%06d.png" % k for k in range(math.ceil(seconds * fps))],
      "%s: frames 000000.png … %06d.png, one per step" % (name, math.ceil(seconds * fps) - 1))
first = png(os.path.join(out, "frames", frames[0]))
last = png(os.path.join(out, "frames", frames[-1]))
check(first[:2] == (160, 90) and last[:2] == (160, 90), "%s: the frames are 160x90" % name)
background = tuple(first[2][0][0:3])  # the top-left corner: the patch's background
shown = lit(first[2], first[3], background)
check(shown > 20, "%s: the first frame shows something (%d pixels)" % (name, shown))
moved = differing(first[2], last[2], first[3])
if motion == "moves":
    check(moved > 20, "%s: the last frame differs from the first where things moved (%d pixels)" % (name, moved))
else:
    check(moved == 0, "%s: nothing drawn moves by itself, and the last frame is the first (%d pixels)" % (name, moved))
shutil.rmtree(out, ignore_errors=True)
