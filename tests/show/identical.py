# Same inputs, same bytes: the default piece rendered twice (sound, frames and video), the second time in
# a later wall-clock second, gives byte-identical files; the video, read by ffprobe (FFmpeg's, not ours),
# is H.264 at the frames' size and rate with one picture per frame, and AAC stereo at the sound's rate,
# with no creation time or other tags.
#   /usr/bin/python3 identical.py <versor> <work folder>
import json, os, shutil, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, render

versor, work = sys.argv[1:3]
outs = [os.path.join(work, "identical_%d_%s" % (os.getpid(), x)) for x in "ab"]
args = ["--seconds", "1", "--fps", "10", "--size", "160x90", "--quiet"]
for i, out in enumerate(outs):
    shutil.rmtree(out, ignore_errors=True)
    if i == 1:
        second = int(time.time())
        while int(time.time()) == second:
            time.sleep(0.05)
    code, stdout, stderr = render(versor, *args, "--out", out)
    check(code == 0, "render %d exits 0 (%s)" % (i + 1, stderr.strip()))
    check(os.path.join(out, "video.mp4") in stdout and os.path.join(out, "audio.wav") in stdout,
          "render %d prints the paths of its files" % (i + 1))


def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)


names = files(outs[0])
check(names == files(outs[1]) and "video.mp4" in names and "audio.wav" in names and len(names) == 12,
      "the same files: audio.wav, 10 frames, video.mp4")
for n in names:
    same = open(os.path.join(outs[0], n), "rb").read() == open(os.path.join(outs[1], n), "rb").read()
    check(same, "%s is byte-identical across the two renders" % n)

probe = json.loads(subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_streams", "-show_format",
                                   "-of", "json", os.path.join(outs[0], "video.mp4")],
                                  check=True, capture_output=True, text=True).stdout)
video = [s for s in probe["streams"] if s["codec_type"] == "video"]
audio = [s for s in probe["streams"] if s["codec_type"] == "audio"]
check(len(video) == 1 and video[0]["codec_name"] == "h264" and (video[0]["width"], video[0]["height"]) == (160, 90),
      "ffprobe: one H.264 stream, 160x90")
check(video[0]["avg_frame_rate"] == "10/1" and int(video[0]["nb_read_frames"]) == 10,
      "ffprobe: 10 fps, 10 pictures (%s)" % video[0]["nb_read_frames"])
check(len(audio) == 1 and audio[0]["codec_name"] == "aac" and audio[0]["channels"] == 2 and
      audio[0]["sample_rate"] == "48000", "ffprobe: one AAC stream, stereo, 48000 Hz")
check(abs(float(probe["format"]["duration"]) - 1.0) < 0.1, "ffprobe: about 1 s long (%s)" % probe["format"]["duration"])
tags = dict(probe["format"].get("tags", {}))
check("creation_time" not in tags and "encoder" not in tags, "no creation time or encoder tag (%s)" % tags)
for out in outs:
    shutil.rmtree(out, ignore_errors=True)
