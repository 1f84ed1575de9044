# A witness for the soak: a thread that does nothing but sleep to the same period as the audio clock, at
# the same real-time priority where the system grants it, and counts the wake-ups later than a period
# (when the clocked audio thread, which also works, would have missed its deadline even with no work).
# If this bare sleeper is woken late as often as the server, the misses are the machine's, not the patch's.
#
#   /usr/bin/python3 wake_probe.py SECONDS [--period-ms 5.333]   → one JSON line on stdout
import argparse, json, os, time

ap = argparse.ArgumentParser()
ap.add_argument("seconds", type=float)
ap.add_argument("--period-ms", type=float, default=256 / 48.0)
a = ap.parse_args()
try:
    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(os.sched_get_priority_max(os.SCHED_FIFO) - 10))
    realtime = True
except (PermissionError, OSError):
    realtime = False
period = a.period_ms * 1e-3
due = time.monotonic() + period
end = due + a.seconds
wakes, late, latest = 0, 0, 0.0
while due < end:
    left = due - time.monotonic()
    if left > 0:
        time.sleep(left)
    lateness = time.monotonic() - due
    wakes += 1
    late += lateness > period
    latest = max(latest, lateness)
    due += period
print(json.dumps({"realtime": realtime, "wakes": wakes, "late_by_more_than_a_period": late,
                  "latest_ms": round(latest * 1e3, 3)}))
