# Bad input to `versor render` gives one clear message and renders nothing: an output folder that cannot
# be made (under a regular file) or written (read-only, when not root), an unknown entity or parameter in a
# mapping (named, with the patch's file:line), a score line with an error (named by its line), and options
# out of range, a spatialiser that cannot be had (an order above 3, vbap without a layout, an unknown
# layout). Each exits 1 with one line on stderr, and no audio.wav is left behind.
#   /usr/bin/python3 bad_input.py <versor> <tests/show folder> <work folder> <parts built: e.g. osc,render>
import os, shutil, stat, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, render

versor, here, work, parts = sys.argv[1:5]
has_osc, has_render = "osc" in parts.split(","), "render" in parts.split(",")
base = os.path.join(work, "bad_input_%d" % os.getpid())
shutil.rmtree(base, ignore_errors=True)
os.makedirs(base)
side = os.path.join(here, "patches", "side.toml")
a_file = os.path.join(base, "a_file")
open(a_file, "w").write("not a folder\n")


def refused(what, args, *words, out=None):
    out = out or os.path.join(base, "out")
    code, stdout, stderr = render(versor, *args, "--quiet", "--seconds", "0.5", "--out", out)
    lines = [l for l in stderr.splitlines() if l.strip()]
    print(stderr)
    check(code == 1, "%s: exit 1 (%d)" % (what, code))
    check(len(lines) == 1, "%s: one message (%d lines)" % (what, len(lines)))
    check(all(w in lines[0] for w in words), "%s: the message names %s" % (what, ", ".join(words)))
    check(not os.path.exists(os.path.join(out, "audio.wav")), "%s: nothing rendered" % what)


refused("output under a file", [side, "--audio-only"], "cannot make the output folder", "a_file",
        out=os.path.join(a_file, "out"))
if os.geteuid() != 0:  # root writes anywhere
    ro = os.path.join(base, "read_only")
    os.makedirs(ro)
    os.chmod(ro, stat.S_IRUSR | stat.S_IXUSR)
    refused("read-only output", [side, "--audio-only"], "cannot be written", out=ro)
    os.chmod(ro, stat.S_IRWXU)
refused("unknown entity", [os.path.join(here, "patches", "ghost_entity.toml"), "--audio-only"],
        "ghost_entity.toml:13", "ghost")
refused("unknown parameter", [os.path.join(here, "patches", "typo_parameter.toml"), "--audio-only"],
        "typo_parameter.toml:14", "frequncy", "tone.frequency")
if has_osc:  # scores are read by osc/
    refused("a score line", [side, "--audio-only", "--score", os.path.join(here, "bad_line.score")],
            "bad_line.score:3", "frequncy")
if has_render:  # the pictures' sizes are render/'s
    refused("size", [side, "--size", "8x8"], "8x8", "out of range")
refused("size spelling", [side, "--size", "big"], "--size", "WxH")
refused("spatialiser", [side, "--spatialiser", "surround"], "--spatialiser", "surround")
refused("ambisonic order", [side, "--audio-only", "--spatialiser", "hoa4"], "--spatialiser", "hoa4", "hoa1 ... hoa3")
refused("vbap without a layout", [side, "--audio-only", "--spatialiser", "vbap"], "vbap:LAYOUT")
refused("an unknown layout", [side, "--audio-only", "--spatialiser", "vbap:nowhere"], "nowhere", "layout")
refused("fps", [side, "--fps", "0.5"], "--fps")
refused("sound file with frames", [side], "frames", out=os.path.join(base, "x.wav"))
shutil.rmtree(base, ignore_errors=True)
