# Does the live loop hold its frame time while an OSC flood arrives? `versor run` with its window (on an X
# display: run this under xvfb-run, or on a desktop) is run for a few seconds at a time, alternately
# quiet and flooded from a loopback client (python3-liblo: full rate, a colour parameter of the patch), and
# each run's frame times (what the server prints when it stops: median and p99 of the interval between
# frames and of a frame's work) are printed, then their medians over the runs. Bounded: rounds × 2 runs.
#   xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 bench/render/live_flood.py build/app/versor \
#       bench/render/patches/flood_scene.toml [rounds] [seconds] [messages a second, 0: full rate] [address]
import os, re, signal, socket, statistics, subprocess, sys, time

import liblo

versor, patch = sys.argv[1:3]
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
seconds = float(sys.argv[4]) if len(sys.argv) > 4 else 4.0
rate = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0  # messages a second; 0: as fast as the client can
address = sys.argv[6] if len(sys.argv) > 6 else "/scene/ring_0/color/g"  # a parameter of the patch


def free_port():
    u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    u.bind(("127.0.0.1", 0))
    port = u.getsockname()[1]
    u.close()
    return port


def one(flood):
    port = free_port()
    proc = subprocess.Popen([versor, "run", patch, "--audio", "none", "--quiet", "--osc-port", str(port),
                             "--oscquery-port", "0", "--no-mdns", "--window-size", "1280x720"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sent = 0
    try:
        if "OSC on udp+tcp" not in proc.stdout.readline():
            raise SystemExit("the server did not start: " + proc.stderr.read())
        time.sleep(0.5)  # the first frames (shaders compiled) left out of neither run: both wait the same
        end = time.time() + seconds
        if flood:
            target = liblo.Address("127.0.0.1", port)
            sender = liblo.Server(0)
            m = liblo.Message(address, 0.5)
            t0 = time.time()
            while time.time() < end:
                for _ in range(100):
                    sender.send(target, m)
                sent += 100
                if rate > 0:  # hold the rate: sleep until the messages sent so far are due
                    time.sleep(max(0.0, t0 + sent / rate - time.time()))
        else:
            time.sleep(seconds)
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    m = re.search(r"window: (\d+) frames drawn, frame interval median ([0-9.]+) ms \(p99 ([0-9.]+)\), "
                  r"frame work median ([0-9.]+) ms \(p99 ([0-9.]+)\)", out)
    r = re.search(r"stopped — (\d+) messages received", out)
    if not m:
        raise SystemExit("no frame times in: " + out)
    row = [float(m.group(k)) for k in range(2, 6)]
    print("%-7s frames %5s  interval median %6.2f ms p99 %6.2f  work median %6.2f ms p99 %6.2f  msgs sent %d received %s"
          % ("flood" if flood else "quiet", m.group(1), *row, sent, r.group(1) if r else "?"), flush=True)
    return row


print("load average before:", open("/proc/loadavg").read().split()[:3])
rows = {False: [], True: []}
for _ in range(rounds):
    for flood in (False, True):
        rows[flood].append(one(flood))
print("load average after:", open("/proc/loadavg").read().split()[:3])
for flood in (False, True):
    cols = list(zip(*rows[flood]))
    print("median of %d %-5s runs: interval median %.2f ms, p99 %.2f; work median %.2f ms, p99 %.2f"
          % (rounds, "flood" if flood else "quiet", *[statistics.median(c) for c in cols]))
