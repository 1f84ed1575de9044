# OSCQuery end to end: `versor run --headless --audio none` on a copy of the test patch, read with curl
# (HOST_INFO; the whole tree checked node by node against the generated address-space table and against
# the patch file itself; one attribute; the HTTP errors) and driven over the WebSocket by Python's
# `websockets` (Debian's python3-websockets): a LISTEN answered by the value oscsend sets, an IGNORE that
# stops it, OSC packets sent as binary frames (their effect seen through ?VALUE, /status answered as a
# binary frame, a malformed packet answered /fail), a reload's PATH_ADDED and PATH_REMOVED, the allow-list,
# and SIGTERM closing the port.
#   /usr/bin/python3 oscquery_end_to_end.py <versor> <tone.toml> <work folder>
import asyncio, json, os, shutil, socket, struct, subprocess, sys, time, tomllib

import websockets

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, check

versor, patch_src, work = sys.argv[1:4]
work = os.path.join(work, "oscquery")
os.makedirs(work, exist_ok=True)
patch = os.path.join(work, "tone.toml")
shutil.copyfile(patch_src, patch)
with open(patch, "rb") as fh:
    piece = tomllib.load(fh)


def curl(port, target, *extra):
    """(status, body) of one request made by curl; status 0 when no HTTP answer came."""
    r = subprocess.run(["curl", "-s", "-g", "-m", "10", "-o", "-", "-w", "\n%{http_code}", *extra,
                        "http://127.0.0.1:%d%s" % (port, target)], capture_output=True, text=True)
    body, _, code = r.stdout.rpartition("\n")
    return int(code or 0), body


def get_json(port, target):
    code, body = curl(port, target)
    check(code == 200, "GET %s: 200 (%d %s)" % (target, code, body[:200]))
    return json.loads(body)


# OSC, written here (the server decodes with liblo): a message and its decoding
def pad(b):
    return b + b"\0" * (4 - len(b) % 4)


def osc(address, types="", *args):
    out = pad(address.encode()) + pad(("," + types).encode())
    for t, a in zip(types, args):
        out += struct.pack(">f", a) if t == "f" else struct.pack(">i", a) if t == "i" else pad(a.encode())
    return out


def unosc(b):
    def string(at):
        end = b.index(b"\0", at)
        return b[at:end].decode(), (end + 4) & ~3
    address, at = string(0)
    types, at = string(at)
    args = []
    for t in types[1:]:
        if t == "f":
            args.append(struct.unpack(">f", b[at:at + 4])[0]); at += 4
        elif t == "i":
            args.append(struct.unpack(">i", b[at:at + 4])[0]); at += 4
        elif t == "h":
            args.append(struct.unpack(">q", b[at:at + 8])[0]); at += 8
        elif t == "d":
            args.append(struct.unpack(">d", b[at:at + 8])[0]); at += 8
        elif t == "s":
            s, at = string(at); args.append(s)
        elif t in "TF":
            args.append(t == "T")
    return address, args


# The generated table (docs/osc.md's; tests/osc/space_test.cpp holds it to the address space).
table = {}
out = subprocess.run([versor, "run", patch, "--print-address-space"], capture_output=True, text=True, check=True).stdout
for line in out.splitlines()[2:]:
    cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
    address, types, rng, unit, access, value, description = cells
    table[address.strip("`")] = dict(types=types, range=rng, unit=unit, access=access, value=value,
                                     description=description)
check(len(table) > 50, "the table has the patch's %d nodes" % len(table))


def methods(node, out):
    if "TYPE" in node or node.get("ACCESS", 0) != 0:
        out[node["FULL_PATH"]] = node
    for name, child in node.get("CONTENTS", {}).items():
        check(child["FULL_PATH"] == (node["FULL_PATH"].rstrip("/") + "/" + name), "FULL_PATH of " + name)
        methods(child, out)
    return out


def half_last_digit(s):
    """Half a unit in the last digit of a number as printed: 15.8489 -> 5e-5, 20000 -> 0.5, 1e-05 -> 5e-6."""
    s = s.strip().strip("`")
    mantissa, _, exponent = s.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (-decimals + (int(exponent) if exponent else 0))


def number(s):
    return {"∞": float("inf"), "−∞": float("-inf")}.get(s, None) if s in ("∞", "−∞") else float(s)


def check_node(path, row, node):
    sigs = [] if row["types"] == "(read only)" else ["" if s == "(none)" else s for s in row["types"].split(" or ")]
    access = {"r": 1, "w": 2, "rw": 3}[row["access"]]
    check(node["ACCESS"] == access, "%s: ACCESS %d" % (path, access))
    check(node.get("DESCRIPTION") == row["description"], "%s: DESCRIPTION" % path)
    expect_type = max(sigs, key=len) if sigs and access == 2 else None
    if access & 1:
        expect_type = sigs[0] if sigs else "s"  # a read-only node here reads back a string
    if expect_type:
        check(node.get("TYPE") == expect_type, "%s: TYPE %s (%r)" % (path, expect_type, node.get("TYPE")))
    else:
        check("TYPE" not in node, "%s: no TYPE (takes no arguments)" % path)
    # ranges: the table's "lo … hi" (one for all) or "lo … hi; ..." (one per argument)
    if row["range"]:
        parts = [p.split(" … ") for p in row["range"].split("; ")]
        ranged = [t for t in node["TYPE"] if t in "fihdT"]
        if len(parts) == 1:
            parts = parts * len(ranged)
        want = [p for t, p in zip(ranged, parts) if t != "T"]
        unbounded = all(number(lo) == float("-inf") and number(hi) == float("inf") for lo, hi in want)
        if "RANGE" not in node:
            check(unbounded, "%s: no RANGE only when unbounded" % path)
            want = []
        got = [r for t, r in zip(node["TYPE"], node.get("RANGE", [])) if t in "fihd"]
        check(len(got) == len(want), "%s: a RANGE per numeric argument" % path)
        for g, (lo, hi) in zip(got, want):
            for key, s in (("MIN", lo), ("MAX", hi)):
                x = number(s)
                if abs(x) == float("inf"):
                    check(g is None or key not in g, "%s: no %s for an infinite end" % (path, key))
                else:
                    # the table prints a number to its shown digits: equal within half its last digit
                    check(abs(g[key] - x) <= half_last_digit(s) + 1e-12 * abs(x), "%s: %s %s (%r)" % (path, key, s, g))
    if row["unit"]:
        check(node.get("UNIT", [None])[0] == row["unit"], "%s: UNIT %s" % (path, row["unit"]))
    # values: the table's (read when it was generated) for the nodes that do not move
    if "VALUE" in node and not path.startswith("/scene/wheel") and "/pose" not in path:
        if row["value"].startswith("`"):
            check(node["VALUE"] == [row["value"].strip("`")], "%s: VALUE %s" % (path, row["value"]))
        else:
            want = [float(x) for x in row["value"].split()]
            got = [float(v) for v in node["VALUE"]]
            check(len(got) == len(want) and all(abs(a - b) <= 1e-5 * max(1, abs(b)) for a, b in zip(got, want)),
                  "%s: VALUE %s (%r)" % (path, row["value"], node["VALUE"]))


def tcp_closed(port):
    # nobody listens: a connection is refused (a bind could fail on the closed connections' TIME_WAIT)
    try:
        socket.create_connection(("127.0.0.1", port), timeout=2).close()
        return False
    except ConnectionRefusedError:
        return True


async def recv_osc(ws, address, timeout=5.0):
    end = time.time() + timeout
    while time.time() < end:
        m = await asyncio.wait_for(ws.recv(), end - time.time())
        if isinstance(m, bytes):
            a, args = unosc(m)
            if a == address:
                return args
    raise TimeoutError(address)


async def recv_text(ws, timeout):
    got = []
    end = time.time() + timeout
    try:
        while time.time() < end:
            m = await asyncio.wait_for(ws.recv(), end - time.time())
            if isinstance(m, str):
                got.append(json.loads(m))
    except asyncio.TimeoutError:
        pass
    return got


def unbundle(b):
    """The messages of a bundle (nested ones flattened), or [the message]."""
    if not b.startswith(b"#bundle\0"):
        return [unosc(b)]
    out, at = [], 16
    while at + 4 <= len(b):
        n = struct.unpack(">i", b[at:at + 4])[0]
        out += unbundle(b[at + 4:at + 4 + n])
        at += 4 + n
    return out


async def websocket_notify(server):
    # /notify 1 over the WebSocket: the state stream comes over the same socket, frame after frame, as
    # bundles of every entity's pose and the meters; /notify 0 ends it
    q = server.query_port
    async with websockets.connect("ws://127.0.0.1:%d/" % q, max_size=1 << 20) as ws:
        await ws.send(osc("/notify", "T"))
        check(await recv_osc(ws, "/done") == ["/notify"], "/notify 1 over the WebSocket: /done /notify")
        poses, meters, end = 0, 0, time.time() + 1.0
        while time.time() < end:
            m = await asyncio.wait_for(ws.recv(), 2)
            if isinstance(m, bytes) and m.startswith(b"#bundle"):
                for a, args in unbundle(m):
                    if a == "/scene/ball/pose":
                        poses += 1
                        check(len(args) == 8, "a pose: 8 floats")
                    meters += a == "/meters"
        check(poses >= 20 and meters >= 20, "the state stream at frame rate: %d poses, %d meters in 1 s" % (poses, meters))
        await ws.send(osc("/notify", "F"))
        check(await recv_osc(ws, "/done") == ["/notify"], "/notify 0: /done")
        await asyncio.sleep(0.2)  # bundles already on their way
        late = 0
        try:
            while True:
                m = await asyncio.wait_for(ws.recv(), 0.5)
                late += isinstance(m, bytes) and m.startswith(b"#bundle")
        except asyncio.TimeoutError:
            pass
        check(late == 0, "/notify 0 ends the stream (%d bundles after)" % late)
        await ws.send(osc("/notify", "T"))
        check(await recv_osc(ws, "/done") == ["/notify"], "subscribed again, then the client goes")
    # the client gone with its subscription: the server goes on streaming to nobody, and answers
    await asyncio.sleep(0.3)
    check(curl(q, "/?HOST_INFO")[0] == 200, "served after a subscribed WebSocket client left")


async def websocket_origin(server):
    # a browser's page from another site is refused (403, with why); this server's own page and a client
    # that sends no Origin are not (osc/origin.hpp)
    q = server.query_port
    try:
        async with websockets.connect("ws://127.0.0.1:%d/" % q, origin="https://evil.example"):
            check(False, "a page from another site opened the WebSocket")
    except websockets.exceptions.InvalidHandshake as e:
        check("403" in str(e), "a page from another site: refused with 403 (%s)" % e)
    raw = socket.create_connection(("127.0.0.1", q))
    raw.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nOrigin: https://evil.example\r\nUpgrade: websocket\r\n"
                b"Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n" % q)
    answer = b""
    while b"}" not in answer:
        chunk = raw.recv(4096)
        if not chunk:
            break
        answer += chunk
    raw.close()
    check(answer.startswith(b"HTTP/1.1 403") and b"--web-origin https://evil.example" in answer,
          "the refusal says why and how to allow it (%r)" % answer[-160:])
    async with websockets.connect("ws://127.0.0.1:%d/" % q, origin="http://127.0.0.1:%d" % q) as ws:
        await ws.send(osc("/sync", "i", 3))
        check(await recv_osc(ws, "/synced") == [3], "this server's own page opens the WebSocket")
        # /status.reply's clients count the WebSocket clients open
        await ws.send(osc("/status"))
        before = (await recv_osc(ws, "/status.reply"))[10]
        async with websockets.connect("ws://127.0.0.1:%d/" % q):
            await asyncio.sleep(0.1)
            await ws.send(osc("/status"))
            during = (await recv_osc(ws, "/status.reply"))[10]
        check(before >= 1 and during == before + 1, "a second WebSocket client counted: clients %d, then %d" % (before, during))


async def websocket_part(server):
    q = server.query_port
    async with websockets.connect("ws://127.0.0.1:%d/" % q, max_size=1 << 20) as ws:
        await ws.send(json.dumps({"COMMAND": "LISTEN", "DATA": "/voice/tone/frequency"}))
        check(await recv_osc(ws, "/voice/tone/frequency") == [440.0], "LISTEN: the value now (440)")
        subprocess.run(["oscsend", "localhost", str(server.port), "/voice/tone/frequency", "f", "660"], check=True)
        check(await recv_osc(ws, "/voice/tone/frequency") == [660.0], "LISTEN: oscsend's 660 pushed")
        await ws.send(json.dumps({"COMMAND": "IGNORE", "DATA": "/voice/tone/frequency"}))
        await asyncio.sleep(0.2)
        subprocess.run(["oscsend", "localhost", str(server.port), "/voice/tone/frequency", "f", "550"], check=True)
        try:
            m = await asyncio.wait_for(ws.recv(), 0.5)
            check(False, "IGNORE: nothing more pushed (%r)" % m)
        except asyncio.TimeoutError:
            check(True, "IGNORE: nothing more pushed")
        check(get_json(q, "/voice/tone/frequency?VALUE") == {"VALUE": [550.0]}, "?VALUE: oscsend's 550")

        # OSC over the WebSocket, as over UDP
        await ws.send(osc("/voice/tone/gain_db", "f", -20.0))
        await ws.send(osc("/sync", "i", 7))
        check(await recv_osc(ws, "/synced") == [7], "/synced 7 as a binary frame")
        check(get_json(q, "/voice/tone/gain_db?VALUE") == {"VALUE": [-20.0]}, "a WebSocket packet: gain_db -20")
        await ws.send(osc("/status"))
        s = await recv_osc(ws, "/status.reply")
        check(len(s) == 14 and s[0] == 2, "/status.reply as a binary frame (%r)" % s[:2])
        await ws.send(b"\x01\x02\x03")
        f = await recv_osc(ws, "/fail")
        check(f[1].startswith("malformed"), "a malformed packet: /fail malformed (%r)" % f)
        await ws.send(osc("/voice/tone/frequency", "f", 1e6))
        f = await recv_osc(ws, "/fail")
        check(f[0] == "/voice/tone/frequency" and f[1].startswith("out_of_range"), "out of range: /fail (%r)" % f)
        await ws.send("not json")  # ignored (counted)
        await ws.send(json.dumps({"COMMAND": "LISTEN", "DATA": "/voice/tone/gain_db"}))
        check(await recv_osc(ws, "/voice/tone/gain_db") == [-20.0], "the connection lives on after bad input")

        # a reload: a voice removed, an entity and its voice added
        text = open(patch).read()
        text = text.replace('name = "hum"', 'name = "drone"')
        text += '\n[[entity]]\nname = "bell"\nposition = [0, 1, -3]\n'
        with open(patch, "w") as fh:
            fh.write(text)
        subprocess.run(["oscsend", "localhost", str(server.port), "/patch/reload"], check=True)
        notes = await recv_text(ws, 4.0)
        added = {n["DATA"] for n in notes if n["COMMAND"] == "PATH_ADDED"}
        removed = {n["DATA"] for n in notes if n["COMMAND"] == "PATH_REMOVED"}
        check({"/scene/bell", "/voice/drone"} <= added, "PATH_ADDED /scene/bell and /voice/drone (%r)" % notes)
        check(removed == {"/voice/hum"}, "PATH_REMOVED /voice/hum, nothing else (%r)" % notes)
        check(all(not a.startswith("/scene/bell/") for a in added), "only the topmost added path")
        check(curl(q, "/voice/hum")[0] == 404, "the reloaded tree served: /voice/hum is gone")
        code, body = curl(q, "/scene/bell/position?VALUE")
        check(code == 200 and json.loads(body)["VALUE"] == [0.0, 1.0, -3.0], "and /scene/bell is there (%r)" % body)

    # a client that vanishes without a close frame: the server goes on
    raw = socket.create_connection(("127.0.0.1", q))
    raw.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")
    check(b"101" in raw.recv(4096).split(b"\r\n")[0], "a raw upgrade: 101 Switching Protocols")
    raw.close()
    check(curl(q, "/?HOST_INFO")[0] == 200, "served after a client vanished")


with Server(versor, patch) as server:
    q = server.query_port
    check(q is not None and q > 0, "the banner names the OSCQuery port (%r)" % server.banner)
    info = get_json(q, "/?HOST_INFO")
    check(info["NAME"] == "versor: " + piece["name"], "HOST_INFO NAME (%r)" % info["NAME"])
    check(info["OSC_PORT"] == server.port and info["OSC_TRANSPORT"] == "UDP" and info["OSC_IP"] == "127.0.0.1",
          "HOST_INFO: the OSC port, UDP")
    check(info["EXTENSIONS"]["LISTEN"] is True and info["EXTENSIONS"]["VALUE"] is True, "HOST_INFO: its extensions")

    root = get_json(q, "/")
    check(root["FULL_PATH"] == "/", "the root")
    nodes = methods(root, {})
    check(set(nodes) == set(table), "the tree's nodes are the address space's (%r)" % (set(nodes) ^ set(table)))
    for path, row in table.items():
        check_node(path, row, nodes[path])
    # against the patch file
    voices = {v["name"]: v for v in piece["voice"]}
    for name, v in voices.items():
        check(nodes["/voice/%s/frequency" % name]["VALUE"] == [float(v["frequency"])], "%s: the patch's frequency" % name)
        check(nodes["/voice/%s/gain_db" % name]["VALUE"] == [float(v["gain_db"])], "%s: the patch's gain" % name)
    ball = [e for e in piece["entity"] if e["name"] == "ball"][0]
    check([abs(x) for x in nodes["/scene/ball/position"]["VALUE"]] == [abs(float(x)) for x in ball["position"]],
          "ball: the patch's position")
    m0 = piece["mapping"][0]
    check(nodes["/mapping/0/in"]["VALUE"] == [float(x) for x in m0["in"]], "mapping 0: its input range")
    check(nodes["/mapping/0/out"]["VALUE"] == [float(x) for x in m0["out"]], "mapping 0: its output range")
    check(nodes["/mapping/0/from"]["VALUE"] == [m0["from"]] and nodes["/mapping/0/to"]["VALUE"] == [m0["to"]],
          "mapping 0: from and to")
    check(nodes["/mapping/0/curve"]["RANGE"] == [{"VALS": ["linear", "exponential", "db", "power"]}],
          "a curve: a choice (VALS)")
    check(nodes["/mapping/0/clamp"]["VALUE"] == [True], "a truth as true")
    check(list(nodes["/voice/tone/frequency"]) == ["FULL_PATH", "TYPE", "ACCESS", "VALUE", "RANGE", "CLIPMODE",
                                                  "UNIT", "DESCRIPTION"], "keys in their fixed order")
    a, b = curl(q, "/voice/tone"), curl(q, "/voice/tone")
    check(a == b and a[0] == 200, "the same subtree twice: the same bytes")

    # one attribute, and the errors
    check(get_json(q, "/voice/tone/frequency?VALUE") == {"VALUE": [440.0]}, "?VALUE")
    check(get_json(q, "/voice/tone/frequency?RANGE") == {"RANGE": [{"MIN": 1.0, "MAX": 20000.0}]}, "?RANGE")
    check(get_json(q, "/voice/tone/frequency?TYPE") == {"TYPE": "f"}, "?TYPE")
    check(get_json(q, "/voice/tone?FULL_PATH") == {"FULL_PATH": "/voice/tone"}, "?FULL_PATH of a container")
    code, body = curl(q, "/voice/tone?VALUE")
    check(code == 204 and body == "", "a container's VALUE: 204 (%d)" % code)
    code, body = curl(q, "/no/such/node")
    check(code == 404 and json.loads(body)["PATH"] == "/no/such/node", "404 names the path (%r)" % body)
    code, body = curl(q, "/no/such/node?VALUE")
    check(code == 404, "404 for an attribute of nothing")
    code, body = curl(q, "/voice/tone/frequency?NONSENSE")
    check(code == 400 and "NONSENSE" in json.loads(body)["ERROR"], "400 for an unknown attribute (%r)" % body)
    check(curl(q, "/", "-X", "POST")[0] == 405, "405 for POST")
    head = subprocess.run(["curl", "-s", "-I", "-m", "10", "http://127.0.0.1:%d/?HOST_INFO" % q], capture_output=True, text=True).stdout
    whole = curl(q, "/?HOST_INFO")[1]
    check(head.startswith("HTTP/1.1 200") and ("content-length: %d" % len(whole.encode())) in head.lower(),
          "HEAD: GET's status and length, no body (%r)" % head[:200])
    check(curl(q, "/", "-X", "DELETE")[0] == 405, "405 for DELETE")
    check(curl(q, "/", "-H", "X-Filler: " + "a" * 20000)[0] == 431, "431 for headers beyond 8 KiB")
    check(curl(q, "/", "-H", "Connection: Upgrade", "-H", "Upgrade: websocket")[0] == 400,
          "400 for an upgrade with no key")
    check(curl(q, "/", "-H", "Connection: Upgrade", "-H", "Upgrade: websocket", "-H",
               "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==", "-H", "Sec-WebSocket-Version: 7")[0] == 426,
          "426 for another WebSocket version")
    # garbage in place of a request: an HTTP error, then the server is still there
    s = socket.create_connection(("127.0.0.1", q))
    s.sendall(b"\x16\x03\x01 not http at all\r\n\r\n")
    check(s.recv(4096).startswith(b"HTTP/1.1 400"), "400 for bytes that are not HTTP")
    s.close()
    check(curl(q, "/?HOST_INFO")[0] == 200, "served after the bad requests")

    asyncio.run(websocket_notify(server))
    asyncio.run(websocket_origin(server))
    asyncio.run(websocket_part(server))
    code = server.stop()
    check(code == 0, "SIGTERM: exit 0 (%r)" % code)
    check(tcp_closed(q), "the OSCQuery port is closed")

# the allow-list: a client not on it gets no HTTP answer at all
with Server(versor, patch, "--osc-allow", "10.1.2.3") as server:
    code, _ = curl(server.query_port, "/?HOST_INFO")
    check(code == 0, "not on the allow-list: no answer (%d)" % code)
with Server(versor, patch, "--osc-allow", "127.0.0.0/8") as server:
    check(curl(server.query_port, "/?HOST_INFO")[0] == 200, "on the allow-list: served")
print("oscquery end to end: ok")
