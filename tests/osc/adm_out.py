# ADM-OSC both ways, as a process: `versor run --adm-out HOST:PORT` with oscdump (liblo-tools) listening
# there; an object placed with oscsend at /adm/obj/1/aed 90 0 0.5 is what oscdump receives back as the
# listener hears it (azimuth 90, elevation 0, distance 0.5; xyz (−0.5, 0, 0)), and an out-of-range value
# is refused with its range.
#   /usr/bin/python3 adm_out.py <versor> <tone.toml> <work folder>
import os, re, signal, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check, free_port

versor, patch, work = sys.argv[1:4]
dump_port = free_port()
dump = subprocess.Popen(["oscdump", str(dump_port)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
try:
    with Server(versor, patch, "--adm-out", "127.0.0.1:%d" % dump_port) as server:
        subprocess.run(["oscsend", "localhost", str(server.port), "/adm/obj/1/aed", "fff", "90", "0", "0.5"], check=True)
        c = Client(server.port)
        c.send("/adm/obj/1/elev", 95.0)
        f = c.wait_for("/fail")
        check(f[1] == "out_of_range: argument 0 of /adm/obj/1/elev is 95, outside [-90, 90] °", "refused: %r" % f[1])
        time.sleep(1.0)
        code = server.stop()
        check(code == 0, "SIGTERM: exit 0 (%r)" % code)
finally:
    dump.send_signal(signal.SIGTERM)
    out, _ = dump.communicate(timeout=10)


def last(address):
    lines = [l for l in out.splitlines() if re.search(r"%s fff" % re.escape(address), l)]
    check(lines, "oscdump received %s (%d times)" % (address, len(lines)))
    return [float(x) for x in lines[-1].split()[-3:]]


aed = last("/adm/obj/1/aed")
check(abs(aed[0] - 90) < 1e-3 and abs(aed[1]) < 1e-3 and abs(aed[2] - 0.5) < 1e-5, "object 1 heard at 90° left, 0.5: %r" % aed)
xyz = last("/adm/obj/1/xyz")
check(abs(xyz[0] + 0.5) < 1e-5 and abs(xyz[1]) < 1e-5 and abs(xyz[2]) < 1e-5, "and at xyz (-0.5, 0, 0): %r" % xyz)
wheel = last("/adm/obj/2/aed")
check(abs(wheel[0] + 90) < 1e-3 and abs(wheel[2] - 0.1) < 1e-5, "object 2, the wheel, 1 m to the right: %r" % wheel)
