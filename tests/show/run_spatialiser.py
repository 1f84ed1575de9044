# `versor run --spatialiser hoa3` over a stereo patch, as a process driven by liblo's oscsend and a
# python-liblo client: the banner says 16 channels ((3 + 1)² for 3rd-order AmbiX), /status.reply answers,
# oscsend's pitch is applied, a /patch/reload of the patch edited on disk (its tone's pitch, and [output]
# spatialiser = "binaural") is swapped in with a new address-space version and keeps the override — no
# "[output] ... changed" report, which the same reload does give without --spatialiser (the check that the
# report is there to be missed) — and the --record file, finalised at SIGTERM, has 16 channels (read by
# sox's soxi) with sound in W after the reload.
#   /usr/bin/python3 run_spatialiser.py <versor> <side.toml> <work folder>
import os, shutil, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "osc"))
from media import check, wav, rms  # noqa: E402
from serverproc import Server, Client  # noqa: E402

versor, side, work = sys.argv[1:4]
tmp = os.path.join(work, "run_spatialiser_%d" % os.getpid())
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
patch = os.path.join(tmp, "side.toml")
original = open(side).read()
edited = original.replace("frequency = 2000", "frequency = 1000") + '\n[output]\nspatialiser = "binaural"\n'


def session(*extra, record=None):
    """Starts the server, reloads the edited patch, stops it: (banner, the reload's version step, stderr)."""
    open(patch, "w").write(original)
    args = list(extra) + (["--record", record] if record else [])
    with Server(versor, patch, *args) as s:
        c = Client(s.port)
        c.send("/status")
        before = c.wait_for("/status.reply")
        # a real peer's message: the tone's pitch from liblo's oscsend, read back
        subprocess.run(["oscsend", "localhost", str(s.port), "/voice/tone/frequency", "f", "1500"], check=True)
        time.sleep(0.1)
        c.send("/get", "/voice/tone/frequency")
        got = c.wait_for("/get.reply")
        check(abs(got[1] - 1500) < 1e-3, "oscsend's 1500 Hz applied (%g)" % got[1])
        time.sleep(0.5)
        open(patch + ".new", "w").write(edited)
        os.replace(patch + ".new", patch)
        c.send("/patch/reload")
        done = c.wait_for("/done", timeout=10)
        check(done == ["/patch/reload"], "/done /patch/reload (%r)" % (done,))
        time.sleep(0.5)
        c.send("/status")
        after = c.wait_for("/status.reply")
        code = s.stop()
        err = s.proc.stderr.read()
    check(code == 0, "SIGTERM: exit 0 (%r; %s)" % (code, err.strip()[-300:]))
    return s.banner, before, after, err


take = os.path.join(tmp, "take.wav")
banner, before, after, err = session("--spatialiser", "hoa3", record=take)
check("16 channels" in banner, "--spatialiser hoa3 over a stereo patch: 16 channels (%s)" % banner.strip())
check(len(before) >= 12 and before[1] >= 1 and before[6] == 48000.0,
      "/status.reply: %d entities, %g Hz" % (before[1], before[6]))
check(after[11] > before[11], "the reload is a new address space (version %d -> %d)" % (before[11], after[11]))
check("[output]" not in err, "the override holds over the reloaded patch's binaural: no [output] report (%s)"
      % err.strip()[-300:])
soxi = subprocess.run(["soxi", "-c", take], capture_output=True, text=True)
check(soxi.returncode == 0 and soxi.stdout.strip() == "16", "soxi: the recording has %s channels" % soxi.stdout.strip())
rate, channels, data = wav(take)
tail = data[0][-rate // 2:]
check(channels == 16 and rms(tail) > 1e-3, "W is sounding in the last half second (RMS %.2e)" % rms(tail))

# the same reload without --spatialiser: the patch's own binaural cannot be heard until a restart, and says so
banner, before, after, err = session()
check("2 channels" in banner, "without --spatialiser, the patch's stereo: 2 channels")
check("[output] spatialiser stereo -> binaural" in err,
      "without the override the reload reports its [output] change (%s)" % err.strip()[-300:])
shutil.rmtree(tmp, ignore_errors=True)
