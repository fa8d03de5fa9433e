"""What a run of Frost under /usr/bin/time -v reports of its cost (shared by
plot_where_needed_front.py and where_needed_five_cycles.py)."""
import os
import re
import sys
from collections import namedtuple

Cost = namedtuple("Cost", "rves steps grain_steps seconds memory")


def _last(pattern, text):
    found = list(re.finditer(pattern, text))
    return found[-1] if found else None


def read_cost(log, script):
    """RVEs, RVE steps, grain steps (None without the DEM cost line), wall seconds and the largest
    resident memory (GB) of the log @p log; a message naming @p script and the log otherwise."""
    if not os.path.isfile(log):
        sys.exit(f"{script}: no log {log}")
    text = open(log, errors="replace").read()
    steps = _last(r"RVEs: (\d+) \(\d+ failed\), (\d+) DEM steps", text)
    cost = _last(r"DEM ([\d.]+), exchange [\d.]+; ([\d.e+]+) RVE steps per second, "
                 r"([\d.e+]+) grain steps per second", text)
    memory = _last(r"Maximum resident set size \(kbytes\): (\d+)", text)
    wall = _last(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", text)
    if not (steps and memory and wall):
        sys.exit(f"{script}: {log} is not the log of a finished run under /usr/bin/time -v")
    seconds = 0.0
    for part in wall.group(1).split(":"):
        seconds = 60 * seconds + float(part)
    grain_steps = float(cost.group(1)) * float(cost.group(3)) if cost else None
    return Cost(int(steps.group(1)), int(steps.group(2)), grain_steps, seconds,
                int(memory.group(1)) / 1e6)
