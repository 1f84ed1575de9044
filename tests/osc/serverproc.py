# The server as a process, for the tests that drive it with real clients: started on a free port, its
# banner awaited, and always stopped (a context manager: SIGTERM, then SIGKILL if it hangs).
import os, re, signal, socket, subprocess, sys, time


def stop_process(p, timeout=15):
    """SIGTERM, then SIGKILL if p has not exited within timeout seconds; its exit code."""
    if p.poll() is None:
        p.send_signal(signal.SIGTERM)
        try:
            return p.wait(timeout)
        except subprocess.TimeoutExpired:
            p.kill()
    return p.wait()


def free_port():
    u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    u.bind(("127.0.0.1", 0))
    port = u.getsockname()[1]
    u.close()
    return port


def port_closed(port):
    # both the UDP and the TCP port can be bound again once the server has closed them
    for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
        s = socket.socket(socket.AF_INET, kind)
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
        finally:
            s.close()
    return True


class Server:
    def __init__(self, versor, patch, *extra):
        self.port = free_port()
        # OSCQuery on any free port (the banner says which), no mDNS: tests running side by side never clash
        self.args = [versor, "run", patch, "--headless", "--audio", "none", "--quiet", "--osc-port", str(self.port),
                     "--oscquery-port", "0", "--no-mdns", *extra]
        self.query_port = None
        self.banner = ""
        self.proc = None
        self.code = None

    def __enter__(self):
        self.proc = subprocess.Popen(self.args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if "OSC on udp+tcp" not in line:
            self.proc.kill()
            raise RuntimeError("the server did not start: " + line + self.proc.stderr.read())
        self.banner = line
        self.started = time.monotonic()  # the audio clock (and a --record file) started just before the banner
        m = re.search(r"OSCQuery on http\+ws [0-9.]+:([0-9]+)", line)
        self.query_port = int(m.group(1)) if m else None
        return self

    def stop(self, timeout=15):
        if self.proc:
            self.code = stop_process(self.proc, timeout)
        return self.code

    def __exit__(self, *exc):
        self.stop()
        return False


class Client:
    """A python-liblo client that listens on its own port and collects replies."""

    def __init__(self, port):
        import liblo
        self.liblo = liblo
        self.server = liblo.Server(0)
        self.got = []
        self.server.add_method(None, None, lambda path, args: self.got.append((path, args)))
        self.target = liblo.Address("127.0.0.1", port)

    def send(self, path, *args):
        self.server.send(self.target, path, *args)

    def wait_for(self, path, timeout=5.0):
        end = time.time() + timeout
        while time.time() < end:
            for k, (p, a) in enumerate(self.got):
                if p == path:
                    del self.got[k]
                    return a
            self.server.recv(20)
        raise AssertionError("no %s within %.1f s (got %r)" % (path, timeout, self.got))


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)
