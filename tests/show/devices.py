# `versor devices` is quiet: the sound libraries' own diagnostics (ALSA's "ALSA lib ..." on a machine
# without a sound card, JACK's "Cannot connect to server ...") stay off the terminal and are counted in
# one line; --verbose shows them, and that count is the number of lines --verbose shows.
#   /usr/bin/python3 devices.py <versor>
import os, re, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from media import check

versor = sys.argv[1]
quiet = subprocess.run([versor, "devices"], capture_output=True, text=True, timeout=60)
loud = subprocess.run([versor, "devices", "--verbose"], capture_output=True, text=True, timeout=60)
print(quiet.stdout + quiet.stderr)
check(quiet.returncode == 0 and loud.returncode == 0, "exit 0, quiet and verbose")
check("audio output devices:" in quiet.stdout and "MIDI input ports:" in quiet.stdout,
      "it lists the audio devices and the MIDI ports")
check(quiet.stdout == loud.stdout, "the lists are the same with --verbose")
errors = [l for l in quiet.stderr.splitlines() if l.strip()]
check(len(errors) <= 1 and not any("ALSA lib" in l or "jack" in l.lower() for l in errors),
      "quiet: at most one line on stderr, none of the libraries' (%d)" % len(errors))
shown = len(loud.stderr.splitlines())
m = re.search(r"(\d+) lines of the sound libraries' own diagnostics hidden", quiet.stderr)
hidden = int(m.group(1)) if m else 0
check(hidden == shown, "the count of hidden lines (%d) is what --verbose shows (%d)" % (hidden, shown))
