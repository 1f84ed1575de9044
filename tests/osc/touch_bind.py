# A stock TouchOSC "Simple" layout drives patches/touch_surface.toml through its [[osc.bind]] table: each
# control's message, sent by liblo's oscsend as the surface sends it (a float from 0 to 1, the XY pad's
# two in one message), lands on its node as y = out₀ + x·(out₁ − out₀) (read back with /get from a
# python-liblo client); a value outside 0 … 1 is refused naming the control and its range; an unbound
# control of the layout (/2/push1) is an unknown address; a patch whose binding names no node does not
# start, with one message naming its file, the [osc] table's line, the binding and the address. SIGTERM: exit 0.
#   /usr/bin/python3 touch_bind.py <versor> <touch_surface.toml> <work folder>
import os, shutil, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check  # noqa: E402

versor, patch, work = sys.argv[1:4]
# control → (its message's values, [(node, expected value)]): the patch's out ranges, by the formula
cases = [
    ("/1/fader1", [0.5], [("/voice/lead/frequency", 110 + 0.5 * 770)]),
    ("/1/fader1", [1.0], [("/voice/lead/frequency", 880)]),
    ("/1/fader2", [0.25], [("/voice/lead/fm_index", 1.5)]),
    ("/1/fader3", [0.0], [("/scene/glider/twist/speed", -2)]),
    ("/1/fader5", [0.75], [("/output/gain_db", -10)]),
    ("/1/toggle1", [0.0], [("/voice/pad/gain_db", -120)]),
    ("/1/toggle1", [1.0], [("/voice/pad/gain_db", -20)]),
    ("/1/toggle2", [0.0], [("/scene/ring/visible", 0)]),
    ("/1/toggle3", [1.0], [("/voice/lead/directivity", 1)]),
    ("/3/xy", [0.25, 0.8], [("/scene/glider/twist/pitch", -0.15), ("/voice/lead/spread", 0.8)]),
]
with Server(versor, patch) as s:
    c = Client(s.port)
    for address, values, expect in cases:
        subprocess.run(["oscsend", "localhost", str(s.port), address, "f" * len(values)] + ["%g" % v for v in values],
                       check=True)
        time.sleep(0.1)  # two frames: applied by the render thread
        for node, want in expect:
            c.send("/get", node)
            got = c.wait_for("/get.reply")
            check(got[0] == node and abs(got[1] - want) < 1e-4 * max(1, abs(want)),
                  "oscsend %s %s: %s = %g (%g)" % (address, " ".join("%g" % v for v in values), node, got[1], want))
    c.send("/1/fader2", 1.5)
    f = c.wait_for("/fail")
    check(f[0] == "/1/fader2" and f[1].startswith("out_of_range") and "[0, 1]" in f[1], "1.5 refused: %s" % f[1])
    c.send("/2/push1", 1.0)
    f = c.wait_for("/fail")
    check(f[0] == "/2/push1" and f[1].startswith("unknown_address"), "an unbound control: %s" % f[1])
    c.send("/status")
    st = c.wait_for("/status.reply")
    code = s.stop()
check(code == 0, "SIGTERM: exit 0")
n = sum(len(v) for _, v, _ in cases)
check(st[7] == len(cases) + n + 3 and st[8] == 2,
      "/status.reply: one message each received (%d: %d controls, %d /get, 2 refused, /status), 2 rejected"
      % (st[7], len(cases), n))

# a binding to a node the patch does not have: no start, one message
tmp = os.path.join(work, "touch_bind_%d" % os.getpid())
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
bad = os.path.join(tmp, "bad.toml")
text = open(patch).read().replace('to = "/voice/lead/fm_index"', 'to = "/voice/lead/fm_indx"')
open(bad, "w").write(text)
r = subprocess.run([versor, "run", bad, "--headless", "--audio", "none", "--no-mdns", "--osc-port", "0",
                    "--oscquery-port", "0"], capture_output=True, text=True, timeout=30)
lines = [l for l in r.stderr.splitlines() if l.strip()]
check(r.returncode == 1 and len(lines) == 1, "a bad binding: exit 1, one message (%d: %r)" % (r.returncode, lines))
check("bad.toml" in lines[0] and "bind[1] to: no node at /voice/lead/fm_indx" in lines[0], lines[0])
shutil.rmtree(tmp, ignore_errors=True)
