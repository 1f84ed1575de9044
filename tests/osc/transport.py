# The transport, live: `versor run --score piece.score` plays a score on the audio clock when told
# /transport/play, and the session is recorded as a score by /record/score/start and /record/score/stop
# (python3-liblo as the client). The score's events are dispatched as bundles stamped with their samples,
# so in the recorded take they lie exactly as far apart as in the score (round(t·sr) samples); a seek
# moves where play resumes; a stop holds the rest back; the values are seen through /get. Refused: a
# score outside the patch's folder, a score with an unknown address (its line named), a take outside
# the working folder, the transport with no score.
#   /usr/bin/python3 transport.py <versor> <tone.toml> <work folder>
import os, re, shutil, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check

versor, patch_src, work = sys.argv[1:4]
work = os.path.abspath(os.path.join(work, "transport_%d" % os.getpid()))
os.makedirs(work, exist_ok=True)
os.chdir(work)  # the takes are files of the working folder
patch = os.path.join(work, "tone.toml")
shutil.copyfile(patch_src, patch)
rate, block = 48000, 256
with open("piece.score", "w") as fh:
    fh.write("# the transport's test score\n"
             "0      /voice/tone/frequency 330\n"
             "0.5    /voice/tone/frequency 550\n"
             "1.0    /voice/tone/gain_db   -30\n"
             "1.25   /voice/tone/frequency 770\n")
with open("bad.score", "w") as fh:
    fh.write("0.5 /voice/tone/frequncy 330\n")


def get(c, address):
    c.send("/get", address)
    a = c.wait_for("/get.reply")
    return a[1]


def wait_get(c, address, want, timeout=4.0):
    end = time.time() + timeout
    while time.time() < end:
        v = get(c, address)
        if abs(v - want) < 1e-3:
            return time.time()
        time.sleep(0.02)
    return None


def take_lines(path):
    """(sample, address, rest) of each line of a recorded take, comments (live-only messages) included."""
    out = []
    for line in open(path):
        m = re.match(r"^(#\s*)?([0-9.e+-]+)\s+(\S+)\s*(.*)$", line.strip())
        if m:
            out.append((round(float(m.group(2)) * rate), m.group(3), m.group(4)))
    return out


r = subprocess.run([versor, "run", patch, "--headless", "--audio", "none", "--no-mdns", "--score", "bad.score"],
                   capture_output=True, text=True, timeout=30)
check(r.returncode == 1 and "bad.score:1" in r.stderr and "frequncy" in r.stderr,
      "--score with a bad score: exit 1, its line named (%r)" % r.stderr.strip())

with Server(versor, patch) as server:
    c = Client(server.port)
    c.send("/transport/play")
    a = c.wait_for("/fail")
    check(a[0] == "/transport/play" and a[1].startswith("refused") and "no score" in a[1], "no score: refused (%r)" % (a,))
    c.send("/transport/load", "../piece.score")
    a = c.wait_for("/fail")
    check(a[1].startswith("refused") and "folder" in a[1], "a score outside the patch's folder: refused (%r)" % (a,))
    c.send("/transport/load", "bad.score")
    a = c.wait_for("/fail")
    check("bad.score:1" in a[1] and "unknown_address" in a[1], "a bad score: refused with its line (%r)" % (a,))
    c.send("/record/score/start", "/tmp/elsewhere.score")
    a = c.wait_for("/fail")
    check(a[0] == "/record/score/start" and "working folder" in a[1], "a take outside the working folder: refused")
    c.send("/transport/load", "piece.score")
    check(c.wait_for("/done") == ["/transport/load"], "/transport/load piece.score: /done")
    c.send("/transport/stop")
    check(c.wait_for("/done") == ["/transport/stop"], "/transport/stop while stopped: /done")

with Server(versor, patch, "--score", "piece.score") as server:
    c = Client(server.port)
    check(get(c, "/voice/tone/frequency") == 440, "before play: the patch's 440 Hz")
    c.send("/record/score/start", "take.score")
    check(c.wait_for("/done") == ["/record/score/start"], "/record/score/start take.score: /done")
    c.send("/record/score/start", "other.score")
    check("already" in c.wait_for("/fail")[1], "a second take at once: refused")
    c.send("/transport/play")
    check(c.wait_for("/done") == ["/transport/play"], "/transport/play: /done")
    t330 = wait_get(c, "/voice/tone/frequency", 330)
    t550 = wait_get(c, "/voice/tone/frequency", 550)
    check(t330 is not None and t550 is not None, "the score's 330 Hz, then its 550 Hz")
    check(wait_get(c, "/voice/tone/gain_db", -30) is not None, "then its gain")
    c.send("/transport/stop")
    check(c.wait_for("/done") == ["/transport/stop"], "/transport/stop: /done")
    time.sleep(0.6)  # past 1.25 s of the score: its 770 Hz held back by the stop... unless it was already due
    # seek back to 0.4 s and play: 550 again (then the rest)
    c.send("/voice/tone/frequency", 220.0)
    check(wait_get(c, "/voice/tone/frequency", 220) is not None, "set by hand while stopped: 220 Hz")
    c.send("/transport/seek", 0.4)
    check(c.wait_for("/done") == ["/transport/seek"], "/transport/seek 0.4: /done")
    c.send("/transport/play")
    c.wait_for("/done")
    check(wait_get(c, "/voice/tone/frequency", 550) is not None, "after the seek: the score's 550 Hz again")
    check(wait_get(c, "/voice/tone/frequency", 770) is not None, "and on to its 770 Hz")
    c.send("/record/score/stop")
    check(c.wait_for("/done") == ["/record/score/stop"], "/record/score/stop: /done")
    c.send("/record/score/stop")
    check("not recording" in c.wait_for("/fail")[1], "a second stop: refused")
    server.stop()
    check(server.code == 0, "SIGTERM: exit 0")

lines = take_lines("take.score")
scored = [(n, a, rest) for n, a, rest in lines if a.startswith("/voice/tone/")]
plays = [n for n, a, _ in lines if a == "/transport/play"]
check(len(plays) == 2, "the take holds both plays as comments (%d)" % len(plays))
first = [x for x in scored if x[0] < plays[1]]
values = [rest.split()[-1] for _, _, rest in first]
check(values[:3] == ["330", "550", "-30"], "the first play's events in order (%r)" % values)
n0 = first[0][0]
check(first[1][0] - n0 == round(0.5 * rate) and first[2][0] - n0 == round(1.0 * rate),
      "on the audio clock exactly: 24000 and 48000 samples after the first (%r)" % [x[0] - n0 for x in first])
# the first event plays `ahead` (a frame at the patch's 60 fps and two blocks) after the play arrived
ahead = -(-rate // 60) + 2 * block
check(abs(n0 - plays[0] - ahead) <= block, "the first event %d samples after the play (ahead %d, ± a block)" %
      (n0 - plays[0], ahead))
second = [x for x in scored if x[0] >= plays[1] and x[1] == "/voice/tone/frequency" and not x[2].endswith("220")]
check([x[2].split()[-1] for x in second[:2]] == ["550", "770"], "after the seek to 0.4 s: 550, 770 (%r)" % second)
check(second[1][0] - second[0][0] == round(0.75 * rate), "0.75 s apart as in the score")
check(abs(second[0][0] - plays[1] - (ahead + round(0.1 * rate))) <= block,
      "550 Hz 0.1 s of score after the seek's play (%d samples)" % (second[0][0] - plays[1]))
shutil.rmtree(work, ignore_errors=True)
print("transport: ok")
