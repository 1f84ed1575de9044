# `versor run` with its window, as a user runs it: started as a process on an X display (ctest runs this
# under xvfb-run), its window read back from the X server by ffmpeg's x11grab (a peer no one here wrote),
# driven by oscsend, stopped by SIGTERM. The patch's red dot is in the window's middle; /scene/dot/color/g 1
# makes it yellow in the next frames; the stop prints the frames drawn and their times, and exits 0.
#   /usr/bin/python3 live_window.py <versor> <dot.toml>
import os, re, signal, socket, subprocess, sys, time

versor, patch = sys.argv[1:3]
W, H = 320, 240


def free_port():
    u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    u.bind(("127.0.0.1", 0))
    port = u.getsockname()[1]
    u.close()
    return port


def grab():
    # the window's pixels as the X server holds them (no window manager: the window is at 0, 0)
    raw = subprocess.run(["ffmpeg", "-v", "error", "-f", "x11grab", "-video_size", "%dx%d" % (W, H), "-i",
                          os.environ["DISPLAY"] + "+0,0", "-frames:v", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, timeout=30).stdout
    if len(raw) != W * H * 3:
        raise SystemExit("FAIL: ffmpeg read %d bytes of the screen, not %d" % (len(raw), W * H * 3))
    return lambda x, y: tuple(raw[3 * (y * W + x):3 * (y * W + x) + 3])


def check(ok, what):
    if not ok:
        raise SystemExit("FAIL: " + what)
    print("ok:", what)


def wait_until(get, cond, timeout=10.0):
    end = time.time() + timeout
    while time.time() < end:
        v = get()
        if cond(v):
            return v
        time.sleep(0.2)
    return get()


port = free_port()
args = [versor, "run", patch, "--audio", "none", "--quiet", "--osc-port", str(port), "--oscquery-port", "0",
        "--no-mdns", "--window-size", "%dx%d" % (W, H)]
proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    line = proc.stdout.readline()
    if "OSC on udp+tcp" not in line:
        proc.kill()
        check(False, "the server started with its window: " + line + proc.stderr.read())
    print("ok: the server started with its window")
    middle = wait_until(lambda: grab()(W // 2, H // 2), lambda p: p[0] > 200)
    check(middle[0] > 200 and middle[1] < 60, "the red dot in the window's middle: %s" % (middle,))
    corner = grab()(10, 10)
    check(max(corner) < 30, "the background elsewhere: %s" % (corner,))
    subprocess.run(["oscsend", "127.0.0.1", str(port), "/scene/dot/color/g", "f", "1.0"], check=True, timeout=10)
    middle = wait_until(lambda: grab()(W // 2, H // 2), lambda p: p[1] > 200)
    check(middle[0] > 200 and middle[1] > 200 and middle[2] < 60, "yellow once /scene/dot/color/g is 1: %s" % (middle,))
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=15)
finally:
    if proc.poll() is None:
        proc.kill()
        proc.wait()
check(proc.returncode == 0, "stopped by SIGTERM with exit 0 (got %s): %s" % (proc.returncode, err.strip()))
m = re.search(r"window: (\d+) frames drawn, frame interval median ([0-9.]+) ms", out)
check(m is not None and int(m.group(1)) > 10, "the frames drawn and their times reported: " + out.strip())
# without a display: one message that points elsewhere, exit 1
env = dict(os.environ)
env.pop("DISPLAY", None)
env.pop("WAYLAND_DISPLAY", None)
r = subprocess.run(args, capture_output=True, text=True, env=env, timeout=30)
check(r.returncode == 1 and "--headless" in r.stderr and "versor render" in r.stderr,
      "no display: exit 1 and a pointer to --headless or versor render: " + r.stderr.strip())
print("live_window: passed")
