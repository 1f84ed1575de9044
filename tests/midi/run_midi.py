# `versor run` with MIDI, end to end, through real MIDI with no hardware: midi_jack.sh has started a JACK
# server on the dummy back-end; the server runs with --midi-virtual (RtMidi's JACK port); the controller
# is JACK's own example sequencer, jack_midiseq, playing note 60 in a loop, connected by jack_connect;
# jack_midi_dump, listening to the same sequencer, says which bytes it sends. Checked through OSCQuery
# (curl) and OSC replies (python3-liblo): the patch's `notes` binding gives note 60's equal-tempered
# frequency, 440·2^((60−69)/12) Hz; /midi/learn tone.fm_index binds the next note and says so with
# /midi/learned; the binding is appended to the patch file, the hot reload rebuilds it, and the parameter
# takes the velocity's value v/127 over its range (0 … 64). Every process started here is stopped here.
#   midi_jack.sh /usr/bin/python3 run_midi.py <versor> <tone.toml> <work folder>
import json, os, re, shutil, subprocess, sys, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "osc"))
from serverproc import Server, Client, check, stop_process

versor, patch_src, work = sys.argv[1:4]
work = os.path.join(work, "run_midi_%d" % os.getpid())
os.makedirs(work, exist_ok=True)
patch = os.path.join(work, "tone.toml")
shutil.copyfile(patch_src, patch)
with open(patch, "a") as fh:
    fh.write('\n[[midi]]\nfrom = "notes"\nto = "tone.frequency"\n')
original = open(patch).read()


def value(port, address):
    r = subprocess.run(["curl", "-s", "-m", "5", "http://127.0.0.1:%d%s?VALUE" % (port, address)],
                       capture_output=True, text=True)
    try:
        return json.loads(r.stdout)["VALUE"][0]
    except (ValueError, KeyError, IndexError):
        return None


def wait_value(port, address, want, rel, timeout=8.0):
    end, v = time.time() + timeout, None
    while time.time() < end:
        v = value(port, address)
        if v is not None and abs(v - want) <= rel * abs(want):
            return v
        time.sleep(0.05)
    return v


def jack_ports():
    return subprocess.run(["jack_lsp"], capture_output=True, text=True).stdout.split()


seq_name = "seq_%d" % os.getpid()
started = []
try:
    with Server(versor, patch, "--midi-virtual") as server:
        check("MIDI from" in server.banner, "the banner names the MIDI port (%s)" % server.banner.strip())
        ours = [p for p in jack_ports() if p.endswith(":control")]
        check(len(ours) == 1, "one JACK MIDI port of ours (%r)" % ours)
        # the controller: note 60 at the start of every half second, held a quarter of one
        seq = subprocess.Popen(["jack_midiseq", seq_name, "24000", "0", "60", "12000"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        started.append(seq)
        dump = subprocess.Popen(["jack_midi_dump", "dump_%d" % os.getpid()], stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, text=True)
        started.append(dump)
        end = time.time() + 5
        while seq_name + ":out" not in jack_ports() and time.time() < end:
            time.sleep(0.05)
        for to in (ours[0], "dump_%d:input" % os.getpid()):
            while to not in jack_ports() and time.time() < end:
                time.sleep(0.05)
            r = subprocess.run(["jack_connect", seq_name + ":out", to], capture_output=True, text=True)
            check(r.returncode == 0, "jack_connect %s:out %s %s" % (seq_name, to, r.stderr.strip()))
        # the dump may join between a note on and its note off: its first lines can be a note off
        lines, m = [], None
        while m is None and len(lines) < 4:
            lines.append(dump.stdout.readline())
            m = re.search(r"note on .*pitch\s+(\d+), velocity\s+(\d+)", lines[-1])
        check(m is not None, "jack_midi_dump shows the sequencer's note on (%r)" % lines)
        note, velocity = int(m.group(1)), int(m.group(2))
        check(note == 60, "the note is 60")

        q = server.query_port
        want = 440 * 2 ** ((note - 69) / 12)
        got = wait_value(q, "/voice/tone/frequency", want, 1e-6)
        check(got is not None and abs(got - want) <= 1e-6 * want,
              "notes → tone.frequency: %s Hz, 440·2^((60−69)/12) = %.6f" % (got, want))

        # learn: the next note on is bound to tone.fm_index, told, written, reloaded
        c = Client(server.port)
        c.send("/midi/learn", "tone.fm_indx")
        a = c.wait_for("/fail")
        check(a[0] == "/midi/learn" and "refused" in a[1] and "tone.fm_index" in a[1],
              "an unknown parameter is refused with the nearest name (%r)" % (a,))
        c.send("/midi/learn", "tone.fm_index")
        check(c.wait_for("/done")[0] == "/midi/learn", "/midi/learn: /done")
        a = c.wait_for("/midi/learned", 5)
        check(a[0] == "tone.fm_index" and 'from = "note 60"' in a[1] and "channel = 1" in a[1]
              and 'to = "tone.fm_index"' in a[1] and len(a) == 2,
              "/midi/learned tone.fm_index with the binding (%r)" % (a,))
        text = open(patch).read()
        check(text.startswith(original) and text[len(original):].strip() == a[1].strip(),
              "the binding appended to the patch file, the rest kept byte for byte")
        want = velocity / 127 * 64
        got = wait_value(q, "/voice/tone/fm_index", want, 1e-6)
        check(got is not None and abs(got - want) <= 1e-6 * want,
              "note on velocity %d → tone.fm_index %s = %d/127 · 64 = %.6f" % (velocity, got, velocity, want))
        # after the reload the write set off, the binding comes from the file: set the value elsewhere,
        # and the next note brings it back
        end = time.time() + 5
        reloaded = False
        while time.time() < end and not reloaded:
            c.send("/status")
            reloaded = c.wait_for("/status.reply")[11] >= 2  # the address space's version
            time.sleep(0.05)
        check(reloaded, "the patch reloaded after the write")
        c.send("/voice/tone/fm_index", 1.0)
        got = wait_value(q, "/voice/tone/fm_index", 1.0, 1e-6)
        got = wait_value(q, "/voice/tone/fm_index", want, 1e-6)
        check(got is not None and abs(got - want) <= 1e-6 * want, "the reloaded binding still takes the note")
        server.stop()
        check(server.code == 0, "SIGTERM: exit 0")
finally:
    for p in started:
        stop_process(p, 3)  # jack_midiseq sleeps through SIGTERM: killed after 3 s
shutil.rmtree(work, ignore_errors=True)
print("midi.run: ok")
