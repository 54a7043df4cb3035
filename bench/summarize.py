"""Summary of bench/rounds.sh and bench/variants.sh runs: one JSON object per line, each
{"round", "build", "utc", "load", "bench": <pamor bench --json>}; per configuration and build, the
median of the runs' medians, their range, the median ratio to each run's own floor, and the kernel.

    /usr/bin/python3 bench/summarize.py RUNS.jsonl
"""
import json
import statistics
import sys
from collections import defaultdict

runs = defaultdict(list)
for line in open(sys.argv[1]):
    r = json.loads(line)
    b = r["bench"]
    runs[(b["preset"], b["threads"], b["precision"], r["build"])].append(b)
print("\nsummary over the rounds: median ms per primitive (range of the runs' medians) | median ratio to floor (range) | Linear kernel")
for key in sorted(runs):
    v = runs[key]
    med = [b["ms_per_primitive"]["median"] for b in v]
    ratio = [b["ratio_to_floor"] for b in v]
    print("  %-5s %s thr %-4s %-12s %7.1f ms (%.1f-%.1f) | %.2f x floor (%.2f-%.2f) | %s" % (
        key[0], key[1], key[2], key[3], statistics.median(med), min(med), max(med),
        statistics.median(ratio), min(ratio), max(ratio), v[0].get("kernel", "?")))
