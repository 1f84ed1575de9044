# mDNS/DNS-SD, as users find the server: this test starts a D-Bus daemon of its own (a bus at a socket of
# this process's folder) and avahi-daemon on it (Debian's, on the loopback interface only, not dropping
# root, no chroot), then `versor run` without --no-mdns, which advertises through Avahi's client library;
# `avahi-browse -rtp` (avahi-utils, a peer no one here wrote) must resolve `versor tone` as _oscjson._tcp
# at the OSCQuery port and as _osc._udp at the OSC port, and once the server stops the services are gone.
# Every process started here is stopped here (avahi-daemon's pid file is its fixed /run/avahi-daemon/pid:
# the test runs alone; where the machine's own avahi-daemon runs, that one is used instead).
#   /usr/bin/python3 mdns.py <versor> <tone.toml> <work folder>
import os, shutil, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, check, stop_process

versor, patch, work = sys.argv[1:4]
work = os.path.abspath(os.path.join(work, "mdns_%d" % os.getpid()))
os.makedirs(work, exist_ok=True)
bus = os.path.join(work, "bus")
with open(os.path.join(work, "bus.conf"), "w") as fh:
    fh.write("""<!DOCTYPE busconfig PUBLIC "-//freedesktop//DTD D-Bus Bus Configuration 1.0//EN"
 "http://www.freedesktop.org/standards/dbus/1.0/busconfig.dtd">
<busconfig>
  <type>system</type>
  <listen>unix:path=%s</listen>
  <auth>EXTERNAL</auth>
  <policy context="default">
    <allow send_destination="*" eavesdrop="true"/>
    <allow eavesdrop="true"/>
    <allow own="*"/>
    <allow user="*"/>
  </policy>
</busconfig>
""" % bus)
with open(os.path.join(work, "avahi.conf"), "w") as fh:
    fh.write("[server]\nuse-ipv4=yes\nuse-ipv6=no\nallow-interfaces=lo\nenable-dbus=yes\n"
             "[wide-area]\nenable-wide-area=no\n[publish]\npublish-hinfo=no\npublish-workstation=no\n")
env = dict(os.environ, DBUS_SYSTEM_BUS_ADDRESS="unix:path=" + bus)
started = []


def start(args, log):
    p = subprocess.Popen(args, stdout=open(os.path.join(work, log), "w"), stderr=subprocess.STDOUT, env=env)
    started.append(p)
    return p


def wait_log(log, text, p, timeout=10):
    end = time.time() + timeout
    while time.time() < end and p.poll() is None:
        if text in open(os.path.join(work, log)).read():
            return True
        time.sleep(0.05)
    return False


def browse(kind):
    r = subprocess.run(["avahi-browse", "-rtp", kind], capture_output=True, text=True, timeout=20, env=env)
    return [line.split(";") for line in r.stdout.splitlines() if line.startswith("=")]


try:
    if subprocess.run(["pgrep", "-x", "avahi-daemon"], capture_output=True).returncode == 0:
        # the machine's own responder (its pid file is taken): the server and avahi-browse use it
        env, own = dict(os.environ), False
        print("mdns: the running avahi-daemon is used")
    else:
        own = True
        d = start(["dbus-daemon", "--config-file=" + os.path.join(work, "bus.conf"), "--nofork"], "dbus.log")
        end = time.time() + 5
        while not os.path.exists(bus) and time.time() < end:
            time.sleep(0.05)
        check(os.path.exists(bus), "a private D-Bus at %s" % bus)
        a = start(["avahi-daemon", "-f", os.path.join(work, "avahi.conf"), "--no-drop-root", "--no-chroot",
                   "--no-rlimits"], "avahi.log")
        check(wait_log("avahi.log", "Server startup complete", a), "avahi-daemon started on the loopback")
        os.environ["DBUS_SYSTEM_BUS_ADDRESS"] = env["DBUS_SYSTEM_BUS_ADDRESS"]  # for the server (Popen inherits)
    server = Server(versor, patch)
    server.args.remove("--no-mdns")
    with server:
        found, end = [], time.time() + 10
        while time.time() < end and not found:
            found = [f for f in browse("_oscjson._tcp") if f[3] == r"versor\032tone"]
        check(len(found) >= 1, "avahi-browse finds versor tone as _oscjson._tcp (%r)" % found)
        check(all(int(f[8]) == server.query_port for f in found), "at the OSCQuery port %d (%r)" % (server.query_port, found))
        if own:  # our responder answers on the loopback only
            check(found[0][7] == "127.0.0.1", "on the loopback's address (%s)" % found[0][7])
        udp = [f for f in browse("_osc._udp") if f[3] == r"versor\032tone"]
        check(len(udp) >= 1 and all(int(f[8]) == server.port for f in udp), "and as _osc._udp at the OSC port (%r)" % udp)
        server.stop()
        check(server.code == 0, "SIGTERM: exit 0")
    gone, end = True, time.time() + 5
    while time.time() < end:
        gone = not [f for f in browse("_oscjson._tcp") if f[3] == r"versor\032tone"]
        if gone:
            break
    check(gone, "the advertisement withdrawn at the stop")
finally:
    for p in reversed(started):
        stop_process(p, 5)
shutil.rmtree(work, ignore_errors=True)
print("mdns: ok")
