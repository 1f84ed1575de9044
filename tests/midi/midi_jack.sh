#!/usr/bin/env bash
# Real MIDI with no hardware: start a JACK server on the dummy back-end (no sound card; JACK's MIDI ports
# work between clients all the same), run the JACK MIDI tests against it, stop the server we started.
# Usage: midi_jack.sh path/to/midi_jack_tests [gtest arguments]
set -u
tests=$1
shift
export JACK_NO_AUDIO_RESERVATION=1
server="versor_midi_test_$$"
export JACK_DEFAULT_SERVER=$server
log=$(mktemp)
jack_pid=
trap '[ -n "$jack_pid" ] && kill $jack_pid 2>/dev/null; wait 2>/dev/null; rm -f "$log"' EXIT
# Real-time scheduling (-R) where permitted, otherwise without it.
for rt in -R -r; do
  jackd -n "$server" $rt -d dummy -r 48000 -p 128 -C 0 -P 0 >"$log" 2>&1 &
  jack_pid=$!
  if timeout 10 jack_wait -w -t 10 >/dev/null 2>&1 && kill -0 $jack_pid 2>/dev/null; then break; fi
  kill $jack_pid 2>/dev/null; wait $jack_pid 2>/dev/null; jack_pid=
done
if [ -z "$jack_pid" ]; then echo "midi_jack.sh: jackd did not start:"; cat "$log"; exit 1; fi
echo "midi_jack.sh: jackd $rt -d dummy (48 kHz, 128-frame periods), server $server, pid $jack_pid"
"$tests" "$@"
