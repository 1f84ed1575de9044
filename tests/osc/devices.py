# The device-server handshake both ways, as processes. A Python script plays the device server: it
# receives `/handshake <name> <port>` (again while it stays silent), sends `/mx 0.5` to that port, and
# the listener is seen to move right (/get /scene/listener/position); once heard, the handshakes stop;
# at the server's stop, `/handshake/bye`. A second script registers as a hub client (`/handshake ctl
# <port>`): the address space comes to its port, every node with its ranges and value, then the state stream;
# `/handshake/bye` ends it. `versor check --device-config` is JSON with the sinks and the joystick's mappings.
#   /usr/bin/python3 devices.py <versor> <tone.toml> <work folder>
import json, os, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check, free_port
import liblo

versor, patch, work = sys.argv[1:4]

config = json.loads(subprocess.run([versor, "check", patch, "--device-config"], check=True, capture_output=True,
                                   text=True).stdout)
sinks = {s["name"]: s for s in config["sinks"]}
check(config["name"] == "versor" and config["port"] == 57130, "the io description names the app and its port")
check(sinks["/mx"]["types"] == ["f"] and sinks["/mx"]["ranges"] == [[-10, 10]], "/mx is a sink: f in [-10, 10]")
check("/voice/tone/frequency" in sinks and sinks["/voice/tone/frequency"]["ranges"] == [[1, 20000]],
      "every node is a sink, with its range")
check(any(m["sink"] == "/mx" for m in config["mappings"]), "a joystick axis maps to /mx by default")
check(any(s["name"] == "/scene/listener/pose" for s in config["sources"]), "the stream's poses are sources")


class Listener:
    def __init__(self):
        self.server = liblo.Server()  # a free port (liblo.Server(0) reports 0)
        self.port = self.server.port
        self.got = []
        self.server.add_method(None, None, lambda path, args, types, src: self.got.append((path, args, time.time())))

    def pump(self, seconds):
        end = time.time() + seconds
        while time.time() < end:
            self.server.recv(20)

    def count(self, path):
        return sum(1 for p, _, _ in self.got if p == path)


device = Listener()
with Server(versor, patch, "--device-server", "127.0.0.1:%d" % device.port) as server:
    device.pump(2.6)
    hs = [(a, t) for p, a, t in device.got if p == "/handshake"]
    check(len(hs) >= 2, "the handshake is repeated while the device server is silent (%d in 2.6 s)" % len(hs))
    check(hs[0][0] == ["versor", server.port], "/handshake versor <its port>: %r" % hs[0][0])
    target = liblo.Address("127.0.0.1", hs[0][0][1])
    device.server.send(target, "/mx", 0.5)
    c = Client(server.port)
    time.sleep(1.0)
    c.send("/get", "/scene/listener/position")
    x, y, z = c.wait_for("/get.reply")[1:]
    check(x > 0.2 and abs(y) < 1e-6 and abs(z) < 1e-6, "/mx 0.5 moved the listener right: (%g, %g, %g)" % (x, y, z))
    c.send("/get", "/mx")
    check(abs(c.wait_for("/get.reply")[1] - 0.5) < 1e-3, "and /get /mx reads 0.5")
    before = device.count("/handshake")
    device.pump(2.0)
    check(device.count("/handshake") == before, "heard from: no more handshakes (%d)" % (device.count("/handshake") - before))
    device.server.send(target, "/halt")

    # a controller app registers with this server as its hub
    ctl = Listener()
    ctl.server.send(liblo.Address("127.0.0.1", server.port), "/handshake", "ctl", ctl.port)
    ctl.pump(1.0)
    reply = [a for p, a, _ in ctl.got if p == "/handshake.reply"]
    check(len(reply) == 1 and reply[0][0] == "versor", "/handshake.reply versor: %r" % reply)
    nodes = {a[0]: a for p, a, _ in ctl.got if p == "/node"}
    check(len(nodes) == reply[0][2], "every node of the address space (%d of %d)" % (len(nodes), reply[0][2]))
    check(nodes["/adm/obj/1/azim"][4:7] == [1, -180.0, 180.0], "with its range: %r" % nodes["/adm/obj/1/azim"])
    # and its value now: the patch's (tone.toml: the tone at 440 Hz, a linear mapping)
    check(nodes["/voice/tone/frequency"][4:] == [1, 1.0, 20000.0, 440.0], "and its value: %r" % nodes["/voice/tone/frequency"])
    check(nodes["/mapping/0/curve"][4:] == [0, "linear"], "a string's value: %r" % nodes["/mapping/0/curve"])
    check(ctl.count("/scene/listener/pose") > 10, "then the state stream (%d poses)" % ctl.count("/scene/listener/pose"))
    ctl.server.send(liblo.Address("127.0.0.1", server.port), "/handshake/bye")
    ctl.pump(0.3)
    ctl.got.clear()
    ctl.pump(0.7)
    check(ctl.count("/scene/listener/pose") == 0, "/handshake/bye ends it")
    code = server.stop()
    check(code == 0, "SIGTERM: exit 0 (%r)" % code)
device.pump(0.3)
check(device.count("/handshake/bye") == 1, "the device server is told /handshake/bye at the stop")
