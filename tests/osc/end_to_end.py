# End to end: `versor run --headless --audio none --record FILE` on the test patch, driven by liblo's
# oscsend and oscdump and by Python's liblo module — /status.reply checked, the tone's frequency changed
# from 440 Hz to 660 Hz with oscsend and the change found in the recording (its frequency measured by
# counting zero crossings) at the time the message was sent, the state stream received by oscdump, SIGTERM: exit 0, a valid WAV, the port
# closed.
#   /usr/bin/python3 end_to_end.py <versor> <tone.toml> <work folder>
import os, signal, struct, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serverproc import Server, Client, check, free_port, port_closed

versor, patch, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
take = os.path.join(work, "end_to_end.wav")
if os.path.exists(take):
    os.remove(take)

dump_port = free_port()
dump = subprocess.Popen(["oscdump", str(dump_port)], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
try:
    with Server(versor, patch, "--record", take) as server:
        c = Client(server.port)
        c.send("/status")
        s = c.wait_for("/status.reply")
        check(len(s) == 14, "/status.reply has its 14 fields")
        check(s[0] == 2 and s[1] == 2, "2 voices and 2 entities (%r)" % s[:2])
        check(s[6] == 48000.0, "sample rate 48000")
        # the state stream, to oscdump's port
        subprocess.run(["oscsend", "localhost", str(server.port), "/notify", "ii", "1", str(dump_port)], check=True)
        time.sleep(1.0)
        sent_at = time.monotonic()
        subprocess.run(["oscsend", "localhost", str(server.port), "/voice/tone/frequency", "f", "660"], check=True)
        sent_at = (sent_at + time.monotonic()) / 2 - server.started  # seconds into the recording
        c.send("/sync", 5)
        check(c.wait_for("/synced") == [5], "/synced 5")
        c.send("/voice/tone/frequency", "high")
        f = c.wait_for("/fail")
        check(f[0] == "/voice/tone/frequency" and f[1].startswith("wrong_types"), "a /fail for a string: %r" % f)
        time.sleep(1.0)
        c.send("/status")
        s = c.wait_for("/status.reply")
        check(s[8] == 1, "one message rejected (%r)" % s[8])
        code = server.stop()
        check(code == 0, "SIGTERM: exit 0 (%r)" % code)
        check(port_closed(server.port), "the UDP and TCP ports are closed")
finally:
    dump.send_signal(signal.SIGTERM)
    out, _ = dump.communicate(timeout=10)
check("/scene/ball/pose ffffffff" in out, "oscdump received the state stream")
check("/meters" in out, "and the meters")

# the recording: a valid WAV (RIFF, a fmt chunk — PCM, float, or extensible with either — and its data),
# 440 Hz before the change and 660 Hz after it
with open(take, "rb") as fh:
    raw = fh.read()
check(raw[:4] == b"RIFF" and raw[8:12] == b"WAVE", "a RIFF WAVE file")
check(struct.unpack("<I", raw[4:8])[0] == len(raw) - 8, "its RIFF size is the file's (finalised)")
at, fmt_chunk, data = 12, None, None
while at + 8 <= len(raw):
    cid, size = raw[at:at + 4], struct.unpack("<I", raw[at + 4:at + 8])[0]
    body = raw[at + 8:at + 8 + size]
    if cid == b"fmt ":
        fmt_chunk = body
    elif cid == b"data":
        data = body
    at += 8 + size + (size & 1)
check(fmt_chunk is not None and data is not None, "fmt and data chunks")
tag, channels, rate = struct.unpack("<HHI", fmt_chunk[:8])
bits = struct.unpack("<H", fmt_chunk[14:16])[0]
if tag == 0xFFFE:
    tag = struct.unpack("<H", fmt_chunk[24:26])[0]  # the sub-format's first two bytes
width = bits // 8
frames = len(data) // (width * channels)
check(rate == 48000 and channels == 2 and frames > 2 * rate, "a %d-bit WAV (format %d) of %d frames" % (bits, tag, frames))
code = {(1, 2): "h", (1, 4): "i", (3, 4): "f"}[(tag, width)]
samples = struct.unpack("<%d%s" % (frames * channels, code), data[:frames * channels * width])
left = samples[0::channels]


def frequency(start, seconds):
    part = left[int(start * rate):int((start + seconds) * rate)]
    ups = sum(1 for a, b in zip(part, part[1:]) if a < 0 <= b)
    return ups / seconds


# where the tone changed: the first half second with 660 Hz
early, late = frequency(0.3, 0.5), frequency(frames / rate - 1.0, 0.5)
check(abs(early - 440) < 3, "440 Hz before the change (%.1f)" % early)
check(abs(late - 660) < 3, "660 Hz after it (%.1f)" % late)
# when: the first of a run of 660 Hz periods (72.7 samples; 440 Hz's are 109.1) — the message's time, as
# the recording starts with the audio clock, give or take a block or two of scheduling and oscsend's start
ups = [k for k in range(1, frames) if left[k - 1] < 0 <= left[k]]
change = next(ups[j] for j in range(len(ups) - 10) if all(ups[i + 1] - ups[i] < 91 for i in range(j, j + 10)))
check(abs(change / rate - sent_at) < 0.1, "the change heard %.3f s into the recording, sent at %.3f s" % (change / rate, sent_at))
print("end to end: passed")
