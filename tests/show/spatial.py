# Spatial balance of `versor render`: a tone 45° to the left (patches/side.toml) through each spatialiser
# the --spatialiser option picks, and the default piece through each. Stereo follows its equal-power law;
# binaural is louder at the left ear; 3rd-order Ambisonics is AmbiX (ACN, SN3D), so by the spherical
# harmonics' definitions Y/W = sin(az)·cos(el) = sin 45°, X/W = cos 45°, Z/W = 0 for a source at
# azimuth 45°, elevation 0, and a 3rd-order file has (3 + 1)² = 16 channels. The default piece is heard in all three.
#   /usr/bin/python3 spatial.py <versor> <side.toml> <work folder>
import math, os, shutil, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check, wav, rms, finite, render

versor, side, work = sys.argv[1:4]
out = os.path.join(work, "spatial_%d" % os.getpid())


def sound(patch, spatialiser):
    shutil.rmtree(out, ignore_errors=True)
    code, stdout, stderr = render(versor, *([patch] if patch else []), "--audio-only", "--quiet", "--seconds", "0.5",
                                  "--spatialiser", spatialiser, "--out", out)
    check(code == 0, "%s through %s renders (%s)" % (patch or "the default piece", spatialiser, stderr.strip()))
    rate, channels, data = wav(os.path.join(out, "audio.wav"))
    check(all(finite(c) for c in data), "every sample finite")
    # past the first 0.1 s: the voice's fade-in and the propagation delay
    return channels, [c[int(0.1 * rate):] for c in data]


# stereo's equal-power law (docs/audio.md): θ = π/4 (1 − y), y = sin 45° the lateral component, gL/gR = cot θ
theta = math.pi / 4 * (1 - math.sin(math.pi / 4))
law = 20 * math.log10(math.cos(theta) / math.sin(theta))
channels, (left, right) = sound(side, "stereo")
db = 20 * math.log10(rms(left) / rms(right))
check(channels == 2 and abs(db - law) < 0.05, "stereo: %.2f dB louder on the left (the law: %.2f dB)" % (db, law))
# binaural: the head shadows the far ear at 2 kHz (an interaural level difference of several dB)
channels, (left, right) = sound(side, "binaural")
db = 20 * math.log10(rms(left) / rms(right))
check(channels == 2 and db > 4, "binaural: %.1f dB louder at the left ear" % db)

channels, b = sound(side, "ambisonics")
check(channels == 16, "ambisonics: 16 channels (3rd order)")
w, y, z, x = (rms(b[i]) for i in range(4))
sign = sum(p * q for p, q in zip(b[0], b[1]))
check(abs(y / w - math.sin(math.pi / 4)) < 0.02 and sign > 0,
      "AmbiX Y/W = %.4f, in phase (sin 45° = 0.7071)" % (y / w))
check(abs(x / w - math.cos(math.pi / 4)) < 0.02, "AmbiX X/W = %.4f (cos 45° = 0.7071)" % (x / w))
check(z / w < 0.01, "AmbiX Z/W = %.4f (elevation 0)" % (z / w))

for s, n in (("stereo", 2), ("ambisonics", 16), ("binaural", 2)):
    channels, data = sound(None, s)
    quiet = min(rms(c) for c in data[:2])
    check(channels == n and quiet > 1e-3,
          "the default piece through %s: %d channels, audible (RMS %.2e)" % (s, n, quiet))
shutil.rmtree(out, ignore_errors=True)
