# A score drives the pictures and the sound from the same steps (versor render --score, the default
# piece, 1 s, 30 frames of 160×90): a score that only lowers a voice at 0.5 s leaves every picture as
# without it and changes the sound only from its sample on; a score that moves the ring at 0.5 s leaves the
# pictures before frame 15 (t = 15/30 s) as without it, and changes the ones after. With --fps 12 and
# --spatialiser hoa3 the score's session takes both: 12 pictures, 3rd-order AmbiX ((3 + 1)² = 16 channels),
# and the lowered voice heard from its sample on, as in a render of the same options without the score.
#   /usr/bin/python3 score.py <versor> <work folder>
import os, shutil, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, wav, render

versor, work = sys.argv[1:3]
base = os.path.join(work, "score_%d" % os.getpid())
shutil.rmtree(base, ignore_errors=True)
os.makedirs(base)
scores = {"quieter": "0.5 /voice/ring_tone/gain_db -40.0\n", "moved": "0.5 /scene/ring/position ,fff 1.5 1.2 -3\n"}
outs = {}
scores["quieter_hoa3"] = scores["quieter"]
for name in ("plain", "quieter", "moved", "plain_hoa3", "quieter_hoa3"):
    out = outs[name] = os.path.join(base, name)
    args = ["--seconds", "1", "--size", "160x90", "--no-video", "--quiet", "--out", out]
    if name.endswith("hoa3"):
        args += ["--fps", "12", "--spatialiser", "hoa3"]
    if name in scores:
        path = os.path.join(base, name + ".score")
        open(path, "w").write(scores[name])
        args += ["--score", path]
    code, stdout, stderr = render(versor, *args)
    check(code == 0, "%s: versor render exits 0 (%s)" % (name, stderr.strip()))


def picture(name, k):
    return open(os.path.join(outs[name], "frames", "%06d.png" % k), "rb").read()


check(all(picture("quieter", k) == picture("plain", k) for k in range(30)),
      "a score that changes a voice's gain leaves all 30 pictures as they were")
rate, _, plain = wav(os.path.join(outs["plain"], "audio.wav"))
_, _, quieter = wav(os.path.join(outs["quieter"], "audio.wav"))
first = next((i for i in range(len(plain[0])) if plain[0][i] != quieter[0][i]), None)
check(first is not None and round(0.5 * rate) <= first < round(0.5 * rate) + rate // 30,
      "the sound changes from the message's sample on, within a frame (first difference at %r, message at %d)" %
      (first, round(0.5 * rate)))
same = [picture("moved", k) == picture("plain", k) for k in range(30)]
check(all(same[:15]) and not any(same[16:]), "moving the ring at 0.5 s changes the pictures from frame 15 on (%s)" %
      "".join("=" if s else "x" for s in same))

pictures = sorted(os.listdir(os.path.join(outs["quieter_hoa3"], "frames")))
check(pictures == ["%06d.png" % k for k in range(12)], "--score with --fps 12: 12 pictures (%d)" % len(pictures))
_, channels, hoa_plain = wav(os.path.join(outs["plain_hoa3"], "audio.wav"))
_, score_channels, hoa_quieter = wav(os.path.join(outs["quieter_hoa3"], "audio.wav"))
check(channels == 16 and score_channels == 16, "--score with --spatialiser hoa3: 16 channels (%d)" % score_channels)
first = next((i for i in range(len(hoa_plain[0])) if hoa_plain[0][i] != hoa_quieter[0][i]), None)
check(first is not None and round(0.5 * rate) <= first < round(0.5 * rate) + rate // 12,
      "hoa3 at 12 fps: W changes from the message's sample on, within a frame (first difference at %r)" % (first,))
shutil.rmtree(base, ignore_errors=True)
