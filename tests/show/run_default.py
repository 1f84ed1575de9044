# `versor run` (and `versor check`) without a patch take the default piece: its address space (--print-address-space, which
# prints and exits) has the piece's voices; the copy it reads is written under $TMPDIR and removed at exit.
#   /usr/bin/python3 run_default.py <versor> <work folder>
import os, shutil, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check

versor, work = sys.argv[1:3]
tmp = os.path.join(work, "run_default_%d" % os.getpid())
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
r = subprocess.run([versor, "run", "--print-address-space"], capture_output=True, text=True, timeout=60,
                   env=dict(os.environ, TMPDIR=tmp))
check(r.returncode == 0, "versor run --print-address-space without a patch exits 0 (%s)" % r.stderr.strip())
for v in ("left_tone", "right_tone", "ring_tone", "drift_noise"):
    check("/voice/%s/frequency" % v in r.stdout, "the address space has the default piece's voice %s" % v)
check(os.listdir(tmp) == [], "the default piece's copy is removed at exit")
# and `versor check` without a patch says what the default piece holds
r = subprocess.run([versor, "check"], capture_output=True, text=True, timeout=60)
check(r.returncode == 0 and r.stdout.startswith("default piece: ok") and "ring_tone on ring" in r.stdout,
      "versor check without a patch checks the default piece (%r)" % r.stdout[:80])
# and every example patch: each entity listed under its kind as the patch writes it (a field's kind
# was past the end of the names `versor check` had, and it aborted)
patches = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "patches")
for name in sorted(f for f in os.listdir(patches) if f.endswith(".toml")):
    r = subprocess.run([versor, "check", os.path.join(patches, name)], capture_output=True, text=True, timeout=60)
    check(r.returncode == 0 and ": ok — " in r.stdout, "versor check %s (%s)" % (name, (r.stderr or r.stdout).strip()[-120:]))
r = subprocess.run([versor, "check", os.path.join(patches, "sky_boost.toml")], capture_output=True, text=True, timeout=60)
check("\n    field: " in r.stdout, "a field entity listed as a field (%r)" % r.stdout[:300])
shutil.rmtree(tmp, ignore_errors=True)
