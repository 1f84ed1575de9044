# `versor run --audio device` keeps the sound libraries' own diagnostics off the terminal while the device
# opens (on a machine without a sound card, ALSA's "ALSA lib ..." lines and JACK's), counting them in one
# line; --verbose shows them, as many as were counted. Where no device opens, the server says so in its
# own words and exits 1; where one does, it starts and SIGTERM stops it (exit 0). Either way, no "ALSA lib".
#   /usr/bin/python3 run_device_quiet.py <versor> <side.toml>
import os, re, signal, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "osc"))
from media import check  # noqa: E402
from serverproc import free_port  # noqa: E402

versor, patch = sys.argv[1:3]


def run(*extra):
    args = [versor, "run", patch, "--headless", "--quiet", "--audio", "device", "--no-mdns", "--osc-port",
            str(free_port()), "--oscquery-port", "0", *extra]
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    banner = p.stdout.readline()  # the banner once running, or nothing when it exits
    if "OSC on udp+tcp" in banner:
        p.send_signal(signal.SIGTERM)
    try:
        out, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    return p.returncode, banner + out, err


code, out, err = run()
print(err)
started = "OSC on udp+tcp" in out
check(code == (0 if started else 1), "%s: exit %d" % ("a device opened" if started else "no device", code))
check(not any("ALSA lib" in l for l in err.splitlines()), "no ALSA lib lines on stderr")
m = re.search(r"versor run: audio: (\d+) lines of the sound libraries' own diagnostics hidden", err)
hidden = int(m.group(1)) if m else 0
if not started:
    check("no output device" in err or "audio:" in err, "the server's own message says why")
code, out, loud = run("--verbose")
lines = loud.splitlines()  # the libraries' lines come as the device opens: before any of the server's own
shown = next((k for k, l in enumerate(lines) if l.startswith("versor run:")), len(lines))
check("lines of the sound libraries' own diagnostics hidden" not in loud, "--verbose: nothing hidden")
check(hidden == shown, "the count of hidden lines (%d) is what --verbose shows (%d)" % (hidden, shown))
