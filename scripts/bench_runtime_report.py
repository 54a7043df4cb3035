"""The numbers of scripts/bench-runtime.sh from its run folder: the LCM log (command events with
the logger's receive times, wall clock), the stream CSV written by `pamor log2csv --stream`, serve's output."""
import json
import os
import platform
import re
import struct
import sys

import numpy as np


def log_events(path):
    """(channel, logger time in microseconds) of every event of an LCM log file."""
    with open(path, "rb") as f:
        data = f.read()
    at, out = 0, []
    while at + 28 <= len(data):
        sync, _, t, clen, dlen = struct.unpack_from(">IqqII", data, at)
        if sync != 0xEDA1DA01:
            raise SystemExit(f"{path}: bad sync word at byte {at}")
        at += 28
        channel = data[at:at + clen].decode()
        at += clen + dlen
        out.append((channel, t))
    return out


def main():
    out, rate, ticks, hz, wall = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
    events = log_events(os.path.join(out, "run.lcmlog"))
    commands = [t for c, t in events if c == "PAMOR_COMMAND"]
    s = np.genfromtxt(os.path.join(out, "stream.csv"), delimiter=",", names=True)
    counter = s["command"]
    frame_times = s["utime"].astype(np.float64)  # publish times (wall clock, as the logger's)
    latency = []
    for k, t in enumerate(commands):
        hit = np.nonzero(counter >= k + 1)[0]
        if len(hit):
            latency.append((frame_times[hit[0]] - t) / 1e3)
    dt = np.diff(s["utime"].astype(np.float64)) / 1e3
    jitter = np.abs(dt - 1e3 / rate)
    serve = open(os.path.join(out, "serve.out")).read()
    m = re.search(r"(\d+) deadline misses", serve)
    gen = [float(x) for x in re.findall(r"^primitive +\d+ +([\d.]+) ms", serve, re.M)]
    cpu = platform.processor() or platform.machine()
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    r = {"cpu": cpu, "rate_hz": rate, "wall_s": wall, "frames": int(len(s)), "commands_sent": len(commands),
         "commands_seen": len(latency),
         "latency_ms": {"min": min(latency), "median": float(np.median(latency)), "p99": float(np.percentile(latency, 99)),
                        "max": max(latency)} if latency else None,
         "jitter_ms": {"p50": float(np.percentile(jitter, 50)), "p99": float(np.percentile(jitter, 99)), "max": float(jitter.max())},
         "interval_ms": {"min": float(dt.min()), "median": float(np.median(dt)), "max": float(dt.max())},
         "cpu_percent_of_one_core": 100.0 * ticks / hz / wall,
         "generation_ms": {"min": min(gen), "median": float(np.median(gen)), "max": max(gen)} if gen else None,
         "deadline_misses": int(m.group(1)) if m else None}
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(r, f, indent=1)
    print(json.dumps(r, indent=1))


if __name__ == "__main__":
    main()
