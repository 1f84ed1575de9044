# The live soak: `versor run --headless` on a patch for a given time, under a steady OSC stream and a hot
# reload at a fixed period, checked as a performer would need it to hold:
#   - no audio block past its deadline (the clocked thread's count with --audio none; the device's xruns
#     and jackd's own XRun lines on a dummy JACK server; --allow-misses a fraction of the blocks),
#   - resident memory (/proc/PID/status VmRSS) growing by at most 5 % after the warm-up,
#   - every message accounted for: the server's count of messages received equals what was sent, its
#     count of rejected ones equals the deliberately bad ones sent, and every reload is seen as a new
#     address-space version.
# The server is started as a process and stopped by SIGTERM (exit 0). The stream's targets are read
# from the server's own OSCQuery tree (every writable voice and colour node, with its range), so any
# patch will do; PATCH `default` runs `versor run` without one (the embedded default piece), and the
# copy it watches ($TMPDIR/versor-<pid>/default.toml, TMPDIR our work folder) is the file rewritten.
# Memory is reported as well as checked: VmRSS with its anonymous and file-backed parts (RssAnon, RssFile)
# every 30 s, and their growth after the first minute when the run is longer than one.
#
#   /usr/bin/python3 soak.py VERSOR PATCH|default SECONDS [--audio none|jack] [--rate 1000] [--reload-every 30]
#                     [--warmup S] [--allow-misses FRACTION] [--work DIR]
import argparse, json, os, random, re, shutil, subprocess, sys, tempfile, time, urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "osc"))
from serverproc import free_port, stop_process  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("versor")
ap.add_argument("patch")
ap.add_argument("seconds", type=float)
ap.add_argument("--audio", choices=["none", "jack"], default="none")
ap.add_argument("--rate", type=float, default=1000.0, help="messages a second")
ap.add_argument("--reload-every", type=float, default=30.0, help="seconds between hot reloads")
ap.add_argument("--warmup", type=float, default=None, help="seconds before the memory baseline (60, or a quarter of a shorter run)")
ap.add_argument("--growth", type=float, default=0.05, help="the largest growth of VmRSS after the warm-up")
ap.add_argument("--allow-misses", type=float, default=0.0,
                help="the fraction of audio blocks allowed past their deadline (default 0; VERSOR_LIVE_STRICT=1 makes it 0)")
ap.add_argument("--work", default=None, help="a folder for the copy of the patch (a temporary one by default)")
a = ap.parse_args()
warmup = a.warmup if a.warmup is not None else min(60.0, a.seconds / 4)
# A machine shared with other real-time work (other servers' audio threads, jackd -R) delays ours now and
# then; the CI run allows a small fraction of blocks, VERSOR_LIVE_STRICT=1 none (as tests/audio/live_jack.sh).
allowed_fraction = 0.0 if os.environ.get("VERSOR_LIVE_STRICT") == "1" else a.allow_misses

failures = []


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what, flush=True)
    if not cond:
        failures.append(what)


# The patch is copied with its folder (its includes and layouts), and the copy is the one edited for reloads.
work = tempfile.mkdtemp(prefix="versor_soak_%d_" % os.getpid(), dir=a.work)
embedded = a.patch == "default"
patch, original = None, None
if not embedded:
    src_dir = os.path.dirname(os.path.abspath(a.patch))
    shutil.copytree(src_dir, os.path.join(work, "patch"), ignore=shutil.ignore_patterns("figures", "*.wav", "*.png"))
    patch = os.path.join(work, "patch", os.path.basename(a.patch))
    with open(patch) as fh:
        original = fh.read()

jack_pid, jack_log, env = None, None, dict(os.environ)
if embedded:
    env["TMPDIR"] = work  # where the server writes the copy of the default piece it watches
try:
    if a.audio == "jack":
        # a JACK server of our own on the dummy back-end: 48 kHz, periods of 256 (the patches' block size)
        env["JACK_DEFAULT_SERVER"] = "versor_soak_%d" % os.getpid()
        env["JACK_NO_AUDIO_RESERVATION"] = "1"
        jack_log = open(os.path.join(work, "jackd.log"), "w+")
        for rt in ("-R", "-r"):
            jack = subprocess.Popen(["jackd", "-n", env["JACK_DEFAULT_SERVER"], rt, "-d", "dummy", "-r", "48000",
                                     "-p", "256", "-P", "2", "-C", "0"], stdout=jack_log, stderr=subprocess.STDOUT, env=env)
            ok = subprocess.run(["jack_wait", "-w", "-t", "10"], env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, timeout=15).returncode == 0 and jack.poll() is None
            if ok:
                jack_pid = jack
                break
            jack.kill()
            jack.wait()
        if jack_pid is None:
            jack_log.seek(0)
            print("FAILED: jackd did not start:\n" + jack_log.read())
            sys.exit(1)
        print("soak: jackd %s -d dummy (48 kHz, periods of 256), pid %d" % (rt, jack_pid.pid), flush=True)

    port = free_port()
    args = [a.versor, "run"] + ([] if embedded else [patch])
    args += ["--headless", "--quiet", "--osc-port", str(port), "--oscquery-port", "0", "--no-mdns"]
    args += ["--audio", "none"] if a.audio == "none" else ["--audio", "device", "--host-api", "JACK", "--device", "system"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        banner = proc.stdout.readline()
        if "OSC on udp+tcp" not in banner:
            proc.kill()
            print("FAILED: the server did not start: " + banner + proc.stderr.read())
            sys.exit(1)
        print("soak: " + banner.strip(), flush=True)
        if embedded:  # the default piece's copy, written before the banner
            patch = os.path.join(work, "versor-%d" % proc.pid, "default.toml")
            with open(patch) as fh:
                original = fh.read()
        # the witness beside it: a bare sleeper at the audio clock's period and priority (wake_probe.py)
        probe = subprocess.Popen([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "wake_probe.py"),
                                  str(a.seconds)], stdout=subprocess.PIPE, text=True)
        query_port = int(re.search(r"OSCQuery on http\+ws [0-9.]+:([0-9]+)", banner).group(1))

        # the stream's targets: writable one-number nodes of the voices and the colours, with their ranges
        tree = json.load(urllib.request.urlopen("http://127.0.0.1:%d/" % query_port, timeout=10))
        targets = []

        def walk(n):
            path, rng = n.get("FULL_PATH", ""), n.get("RANGE")
            if (n.get("TYPE") == "f" and n.get("ACCESS") == 3 and rng and rng[0] and "MIN" in rng[0] and "MAX" in rng[0]
                    and re.fullmatch(r"/voice/[^/]+/(frequency|gain_db|fm_index|spread)|/scene/[^/]+/color/[rgb]", path)):
                lo, hi = rng[0]["MIN"], rng[0]["MAX"]
                if path.endswith("frequency"):
                    lo, hi = max(lo, 110.0), min(hi, 880.0)
                elif path.endswith("gain_db"):
                    lo, hi = max(lo, -40.0), min(hi, -12.0)
                targets.append((path, lo, hi))
            for c in n.get("CONTENTS", {}).values():
                walk(c)

        walk(tree)
        check(len(targets) > 0, "%d nodes to stream to (%s, ...)" % (len(targets), ", ".join(t[0] for t in targets[:3])))

        import liblo
        client = liblo.Server(0)
        replies = {"fail": [], "status": [], "done": 0}
        client.add_method("/status.reply", None, lambda p, v: replies["status"].append(v))
        client.add_method("/fail", None, lambda p, v: replies["fail"].append(v))
        client.add_method(None, None, lambda p, v: None)
        target = liblo.Address("127.0.0.1", port)
        sent = {"good": 0, "bad": 0, "status": 0}
        peak_load = [0.0]  # %, the largest of the replies' peaks: the longest callback's work over a period

        def status():
            client.send(target, "/status")
            sent["status"] += 1
            end = time.time() + 5
            while time.time() < end:
                client.recv(10)
                if replies["status"]:
                    r = replies["status"].pop(0)
                    peak_load[0] = max(peak_load[0], r[3])  # the peak DSP load since the last /status
                    return r
            raise AssertionError("no /status.reply within 5 s")

        def rss_kib():
            return memory()[0]

        def memory():
            # VmRSS and its parts: anonymous (the heap, thread stacks) and file-backed (code and data pages
            # of the executable and the libraries, touched for the first time)
            with open("/proc/%d/status" % proc.pid) as fh:
                text = fh.read()
            return tuple(int(re.search(key + r":\s+(\d+) kB", text).group(1)) for key in ("VmRSS", "RssAnon", "RssFile"))

        rng = random.Random(1)
        start = time.monotonic()
        next_reload, reloads, rss, baseline, parts = a.reload_every, 0, [], None, []
        first = status()
        next_sample, next_bad, version0 = 0.0, 1.0, first[11]
        misses = [(0.0, first[4], first[5])]
        if first[4] or first[5]:
            print("soak: %d deadline misses and %d xruns before the stream began (the start)" % (first[4], first[5]))
        while True:
            t = time.monotonic() - start
            if t >= a.seconds:
                break
            # the steady stream: as many messages as the rate asks by now (in bursts of a few ms)
            due = int(t * a.rate) - sent["good"]
            for _ in range(due):
                path, lo, hi = targets[rng.randrange(len(targets))]
                client.send(target, path, ("f", rng.uniform(lo, hi)))
                sent["good"] += 1
            if t >= next_bad:  # one refused message a second: the rejected count must match it
                client.send(target, targets[0][0], ("f", float("nan")))
                sent["bad"] += 1
                next_bad += 1.0
            if t >= next_reload:  # a hot reload: the patch's file changed (a comment), the watcher reloads
                reloads += 1
                with open(patch + ".new", "w") as fh:
                    fh.write(original + "\n# soak reload %d\n" % reloads)
                os.replace(patch + ".new", patch)
                next_reload += a.reload_every
            if t >= next_sample:
                parts.append((t,) + memory())
                rss.append((t, parts[-1][1]))
                now = status()
                if now[4] != misses[-1][1] or now[5] != misses[-1][2]:
                    print("soak: %.1f s: %d deadline misses, %d xruns so far (last reload at %.1f s)"
                          % (t, now[4], now[5], next_reload - a.reload_every), flush=True)
                misses.append((t, now[4], now[5]))
                if baseline is None and t >= warmup:
                    baseline = rss[-1][1]
                next_sample += 5.0
            client.recv(2)
        time.sleep(1.0)  # the last reload picked up (the watcher polls every 250 ms) and the last messages in
        final = status()
        parts.append((time.monotonic() - start,) + memory())
        rss.append((parts[-1][0], parts[-1][1]))
        client.recv(100)
        while client.recv(0):
            pass
    finally:
        code = stop_process(proc, 30)
        out, err = proc.communicate()
        try:
            probe_out = probe.communicate(timeout=30)[0]
        except subprocess.TimeoutExpired:
            probe.kill()
            probe_out = probe.communicate()[0]
finally:
    if jack_pid is not None:
        stop_process(jack_pid, 10)

total = sent["good"] + sent["bad"] + sent["status"]
stale = sum(1 for f in replies["fail"] if len(f) > 1 and str(f[1]).startswith("stale"))
nan_fails = sum(1 for f in replies["fail"] if len(f) > 1 and str(f[1]).startswith("not_finite"))
print("soak: %.0f s, %d messages sent (%d to %d nodes, %d refused on purpose, %d /status), %d reloads"
      % (a.seconds, total, sent["good"], len(targets), sent["bad"], sent["status"], reloads))
print("soak: /status.reply: voices %d, entities %d, DSP load %.2f %% (peak %.2f %%), deadline misses %d, xruns %d, "
      "received %d, rejected %d, late %d, address space version %d"
      % (final[0], final[1], final[2], final[3], final[4], final[5], final[7], final[8], final[9], final[11]))
if baseline is None:
    baseline = rss[0][1]
peak = max(r for t, r in rss if t >= warmup) if any(t >= warmup for t, _ in rss) else rss[-1][1]
print("soak: VmRSS %d KiB at the start, %d KiB after %.0f s (the baseline), at most %d KiB after it, %d KiB at the end"
      % (rss[0][1], baseline, warmup, peak, rss[-1][1]))
print("soak: VmRSS (KiB) every 30 s: " + " ".join("%d" % r for t, r in rss if int(t) % 30 < 5))
print("soak: RssAnon / RssFile (KiB) every 30 s: " + " ".join("%d/%d" % (p[2], p[3]) for p in parts if int(p[0]) % 30 < 5))
after_minute = [p for p in parts if p[0] >= 60.0]
if len(after_minute) >= 2:
    at = after_minute[0]
    top = [max(p[k] for p in after_minute) for k in (1, 2, 3)]
    print("soak: after the first minute: VmRSS %d -> at most %d KiB (%+d KiB: anonymous %+d, file-backed %+d), %d KiB at "
          "the end" % (at[1], top[0], top[0] - at[1], top[1] - at[2], top[2] - at[3], parts[-1][1]))
check(code == 0, "SIGTERM: exit 0 (%r)" % code)
# the stale ones are counted by the server (its /fail replies to us may be rate-limited: at most as many)
check(len(final) >= 13 and final[12] >= stale,
      "/status.reply counts the messages refused as stale (%s), at least the %d /fail replies that said so"
      % (final[12] if len(final) >= 13 else "no field", stale))
blocks = a.seconds * 48000 / 256
allowed = int(allowed_fraction * blocks)
check(final[4] <= allowed, "audio blocks past their deadline: %d of about %d (%.3f %%; allowed %d)"
      % (final[4], blocks, 100.0 * final[4] / blocks, allowed))
check(final[5] <= allowed, "xruns reported by the device: %d (allowed %d)" % (final[5], allowed))
# The misses put down to their cause (docs/osc.md, Soak): an overrun is the audio work itself taking longer
# than a period — never allowed; the others are the thread woken too late, which the machine decides.
try:
    witness = json.loads(probe_out)
    print("soak: a bare sleeper beside it (wake_probe.py, the same period%s) woke more than a period late %d times "
          "of %d (the latest %.1f ms late)" % (" and priority" if witness["realtime"] else "", witness["late_by_more_than_a_period"],
                                                witness["wakes"], witness["latest_ms"]))
except (ValueError, KeyError):
    print("soak: the wake probe said nothing: %r" % probe_out)
# (A vCPU taken away in the middle of a block's work makes an overrun of a late wake-up: hence the same allowance.)
print("soak: the peak DSP load, the largest of the replies': %.1f %% of a period" % peak_load[0])
if a.audio == "none":
    check(len(final) >= 14 and final[13] <= allowed, "overruns, the blocks whose work alone took longer than a period: %s of "
          "the %d misses (allowed %d)" % (final[13] if len(final) >= 14 else "no field", final[4], allowed))
if jack_log is not None:
    jack_log.seek(0)
    xrun_lines = jack_log.read().count("XRun")
    check(xrun_lines <= allowed, "jackd logged %d XRun lines (allowed %d)" % (xrun_lines, allowed))
check(peak <= baseline * (1 + a.growth), "VmRSS grew by %.2f %% after the warm-up (at most %.0f %%)"
      % (100.0 * (peak - baseline) / baseline, 100 * a.growth))
check(final[7] == total, "every message received: %d of %d sent" % (final[7], total))
check(final[8] == sent["bad"], "rejected exactly the %d bad ones (%d)" % (sent["bad"], final[8]))
check(nan_fails <= sent["bad"], "%d /fail not_finite replies heard for %d bad messages" % (nan_fails, sent["bad"]))
print("soak: %d accepted messages came in the middle of a reload and were refused as stale (told by /fail)" % stale)
check(final[11] - version0 == reloads, "every reload a new address space (version %d -> %d, %d reloads)"
      % (version0, final[11], reloads))
stopped = re.search(r"stopped — (\d+) messages received, (\d+) rejected", out)
print("soak: the server's last line: " + (out.strip().splitlines() or [""])[-1])
check(stopped is not None and int(stopped.group(1)) == total,
      "the server's last line counts them too: %s" % (stopped.group(0) if stopped else out.strip()[-200:]))
shutil.rmtree(work, ignore_errors=True)
if failures:
    print("soak: FAILED (%d)" % len(failures))
    if err.strip():
        print("server's stderr:\n" + err[-4000:])
    sys.exit(1)
print("soak: passed")
