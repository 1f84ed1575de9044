# A render stopped by SIGINT (or SIGTERM) leaves valid files of what was done: versor render (30 s asked)
# is sent the signal once some frames are on disk; it exits 130 and says it stopped; the WAV's RIFF and
# data sizes are the file's (it was finalised) and hold n samples; the frames are 000000 … and there are
# exactly as many as the steps those n samples reach, ⌈n · fps / rate⌉ (frame k starts at
# ⌊k · rate / fps⌋); each is a whole PNG; the video holds the same number of pictures (ffprobe).
#   /usr/bin/python3 sigint.py <versor> <work folder>
import json, math, os, shutil, signal, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, wav, whole_png

versor, work = sys.argv[1:3]


def stopped_by(sig, name):
    out = os.path.join(work, "sigint_%d_%s" % (os.getpid(), name))
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([versor, "render", "--seconds", "30", "--fps", "10", "--size", "160x90", "--quiet",
                          "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 30
        first = os.path.join(out, "frames", "000005.png")
        while not os.path.exists(first) and time.time() < deadline and p.poll() is None:
            time.sleep(0.02)
        p.send_signal(sig)
        stdout, stderr = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    print(stdout + stderr)
    check(p.returncode == 130, "%s: exit 130 (%r)" % (name, p.returncode))
    check("stopped" in stderr, "it says it stopped")
    rate, channels, data = wav(os.path.join(out, "audio.wav"))
    n = len(data[0])
    check(0 < n < 30 * rate, "the WAV holds %d samples of the 30 s asked" % n)
    frames = sorted(os.listdir(os.path.join(out, "frames")))
    expected = math.ceil(n * 10 / rate)
    check(frames == ["%06d.png" % k for k in range(expected)], "%d frames, the steps the samples reach" % len(frames))
    whole = [f for f in frames if whole_png(os.path.join(out, "frames", f))]
    check(whole == frames, "every frame is a whole PNG (%d of %d)" % (len(whole), len(frames)))
    video = os.path.join(out, "video.mp4")
    probe = json.loads(subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_streams", "-of", "json",
                                       video], check=True, capture_output=True, text=True).stdout)
    pictures = [int(s["nb_read_frames"]) for s in probe["streams"] if s["codec_type"] == "video"]
    check(pictures == [len(frames)], "the video holds the %d frames" % len(frames))
    shutil.rmtree(out, ignore_errors=True)


stopped_by(signal.SIGINT, "SIGINT")
stopped_by(signal.SIGTERM, "SIGTERM")
