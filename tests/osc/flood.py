# A flood: a bounded burst of messages at full rate on the loopback (4 s) while the audio runs, one in
# fifty of them refused (an unknown address); then every message is accounted for (received by the
# server, or dropped by the kernel's socket buffer, which /proc/net/snmp counts), every refused one is
# counted as rejected, no audio block's work outlasted its period (an overrun: the flood slowing the audio;
# the misses that are late wake-ups are the machine's, docs/osc.md, Soak), and the server still answers.
#   /usr/bin/python3 flood.py <versor> <tone.toml> <work folder>
import os, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check


def udp_drops():
    with open("/proc/net/snmp") as f:
        rows = [l.split() for l in f if l.startswith("Udp:")]
    head, values = rows[0], rows[1]
    return int(values[head.index("RcvbufErrors")])


versor, patch, work = sys.argv[1:4]
with Server(versor, patch) as server:
    c = Client(server.port)
    c.send("/status")
    before = c.wait_for("/status.reply")
    import liblo
    target = liblo.Address("127.0.0.1", server.port)
    sender = liblo.Server(0)  # the flood comes from its own port, so that /status's replies are not limited
    good = liblo.Message("/scene/wheel/color/g", 0.5)
    bad = liblo.Message("/scene/whel/color/g", 0.5)
    drops0 = udp_drops()
    sent = refused = 0
    end = time.time() + 4.0
    while time.time() < end:
        for k in range(1000):
            if k % 50 == 0:
                sender.send(target, bad)
                refused += 1
            else:
                sender.send(target, good)
            sent += 1
    time.sleep(0.5)
    drops = udp_drops() - drops0
    c.send("/status")
    after = c.wait_for("/status.reply")
    received = after[7] - before[7] - 1  # the second /status itself
    rejected = after[8] - before[8]
    print("sent %d in 4 s (%.0f/s), received %d, rejected %d, kernel drops %d, deadline misses %d (overruns %d)"
          % (sent, sent / 4.0, received, rejected, drops, after[4] - before[4], after[13] - before[13]))
    check(received + drops >= sent and received <= sent, "every message accounted for")
    check(drops > 0 or rejected == refused, "every refused one counted as rejected")
    check(after[13] == before[13], "no audio block's work took longer than its period")
    check(server.stop() == 0, "stopped cleanly")
print("flood: passed")
