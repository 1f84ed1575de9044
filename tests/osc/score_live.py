# A live session recorded as a score and replayed offline: `versor run --headless --audio none --record
# take.wav --record-score take.score` driven by Python's liblo (timetagged bundles) and by oscsend (an
# untimed message), stopped by SIGTERM; then `versor render --score take.score` of the same patch. The
# replay is sample for sample the live recording up to the untimed message; from there the two differ by
# exactly one block or none (the untimed message is recorded at the engine's clock when it arrived, the start of
# the next block; when it arrives while the audio thread is inside a block, it is heard a block later live).
#   /usr/bin/python3 score_live.py <versor> <tone.toml> <work folder>
import os, struct, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, check

versor, patch, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
take, score, replay = (os.path.join(work, "score_live" + x) for x in (".wav", ".score", "_replay.wav"))
for f in (take, score, replay):
    if os.path.exists(f):
        os.remove(f)


def samples(path):
    # a float WAV's first channel (WAVE_FORMAT_EXTENSIBLE or IEEE float, 32-bit)
    raw = open(path, "rb").read()
    at, channels, data = 12, None, None
    while at + 8 <= len(raw):
        cid, size = raw[at:at + 4], struct.unpack("<I", raw[at + 4:at + 8])[0]
        if cid == b"fmt ":
            channels = struct.unpack("<H", raw[at + 10:at + 12])[0]
            bits = struct.unpack("<H", raw[at + 22:at + 24])[0]
            check(bits == 32, "%s holds 32-bit samples" % os.path.basename(path))
        elif cid == b"data":
            data = raw[at + 8:at + 8 + size]
        at += 8 + size + (size & 1)
    n = len(data) // (4 * channels)
    return struct.unpack("<%df" % (n * channels), data[:n * channels * 4])[::channels]


import liblo

with Server(versor, patch, "--record", take, "--record-score", score) as server:
    target = liblo.Address("127.0.0.1", server.port)
    time.sleep(0.5)
    now = liblo.time()
    # timetagged: 0.2 s ahead, as a client adds its latency
    liblo.send(target, liblo.Bundle(now + 0.3, liblo.Message("/voice/tone/frequency", ("f", 660.0))))
    liblo.send(target, liblo.Bundle(now + 0.5, liblo.Message("/voice/hum/gain_db", ("f", -6.0))))
    liblo.send(target, liblo.Bundle(now + 0.7, liblo.Message("/voice/*/gain_db", ("f", -20.0))))
    # Scene-side (the render thread's, at the frame it falls in); not one that moves a voice: a voice's
    # position reaches the engine as a snapshot taken at the start of the block it arrives in, which live
    # depends on the render thread's timing (docs/osc.md, Scores)
    liblo.send(target, liblo.Bundle(now + 0.8, liblo.Message("/mapping/0/out", 0.0, 0.5)))
    liblo.send(target, liblo.Bundle(now + 0.9, liblo.Message("/voice/tone/frequency", ("f", 330.0))))
    liblo.send(target, liblo.Message("/status"))  # recorded as a comment: a reply, not a score's message
    time.sleep(1.4)
    subprocess.run(["oscsend", "localhost", str(server.port), "/voice/tone/frequency", "f", "550"], check=True)
    time.sleep(0.8)
    code = server.stop()
    check(code == 0, "SIGTERM: exit 0 (%r)" % code)

lines = [l for l in open(score).read().splitlines() if l and not l.startswith("#")]
check(len(lines) == 6, "six messages in the score (%d)" % len(lines))
check("# " in open(score).read() and "/status" in open(score).read(), "/status kept as a comment")
times = [float(l.split()[0]) for l in lines]
rate = 48000
n_untimed = round(times[-1] * rate)
print("score:\n  " + "\n  ".join(lines))

seconds = times[-1] + 0.4
r = subprocess.run([versor, "render", patch, "--score", score, "--audio-only", "--quiet", "--seconds", "%.3f" % seconds,
                    "--out", replay], capture_output=True, text=True)
check(r.returncode == 0, "versor render --score: exit 0 (%s)" % r.stderr.strip())
live, off = samples(take), samples(replay)
check(len(off) == round(float("%.3f" % seconds) * rate), "the replay is %.3f s long (%d samples)" % (seconds, len(off)))
first = next((i for i in range(min(len(live), len(off))) if live[i] != off[i]), None)
print("live and replay first differ at sample %r; the untimed message was recorded at sample %d" % (first, n_untimed))
check(first is None or first >= n_untimed, "sample for sample equal through every timed message (to %d)" % n_untimed)
# after the untimed message: the live take is the replay with that message at its recorded sample, or one
# block later (it arrived while the audio thread was inside a block)
end = min(len(live), len(off))
matches = []
for shift in (0, 256):
    moved = os.path.join(work, "score_live_moved.score")
    with open(moved, "w") as fh:
        fh.write("\n".join(lines[:-1] + ["%.9f " % ((n_untimed + shift) / rate) + lines[-1].split(" ", 1)[1]]) + "\n")
    other = os.path.join(work, "score_live_moved.wav")
    subprocess.run([versor, "render", patch, "--score", moved, "--audio-only", "--quiet", "--seconds", "%.3f" % seconds,
                    "--out", other], check=True, capture_output=True)
    o = samples(other)
    if all(live[i] == o[i] for i in range(end)):
        matches.append(shift)
print("the live take equals the replay with the untimed message %r samples after its recorded time" % matches)
check(len(matches) == 1, "the untimed message heard at its recorded sample or one block later, exactly")
