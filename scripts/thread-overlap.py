#!/usr/bin/env python3
"""How much of the time divesim's main thread runs does it share with llvmpipe's rasteriser threads?

Reads a `perf sched record` of `divesim render` (Debian's linux-perf) and prints the run time of the
main thread, of the rasteriser threads (any of them running), of ffmpeg, and how long the main thread
ran while a rasteriser thread ran too. Example (10 s of a dive, 301 frames):

  perf sched record -o sched.data divesim render --from run/telemetry.csv -o out --t0 20 --t1 30 \\
      --speed 1 --no-plots -q
  scripts/thread-overlap.py sched.data
"""
import re
import subprocess
import sys


def run_intervals(data):
    """(start, end) of every stretch each thread ran, from `perf sched timehist`, by role."""
    lines = subprocess.run(["perf", "sched", "timehist", "-i", data], capture_output=True, text=True,
                           check=True).stdout.splitlines()
    runs = {"main": [], "raster": [], "ffmpeg": []}
    for line in lines[3:]:  # after the header
        fields = line.split()
        if len(fields) < 6:
            continue
        try:
            end, ran = float(fields[0]), float(fields[-1]) / 1000.0  # [s]; the run time is in ms
        except ValueError:
            continue
        name = fields[2]
        if re.fullmatch(r"divesim[^/\[]*\[\d+\]", name):  # the process's first thread: the GL thread
            role = "main"
        elif name.startswith("llvmpipe-"):
            role = "raster"
        elif name.startswith("ffmpeg"):
            role = "ffmpeg"
        else:
            continue
        runs[role].append((end - ran, end))
    return {role: merged(sorted(iv)) for role, iv in runs.items()}


def merged(intervals):
    out = []
    for start, end in intervals:
        if out and start <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], end))
        else:
            out.append((start, end))
    return out


def total(intervals):
    return sum(end - start for start, end in intervals)


def shared(a, b):
    i = j = 0
    both = 0.0
    while i < len(a) and j < len(b):
        both += max(0.0, min(a[i][1], b[j][1]) - max(a[i][0], b[j][0]))
        if a[i][1] < b[j][1]:
            i += 1
        else:
            j += 1
    return both


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    runs = run_intervals(sys.argv[1])
    main_s = total(runs["main"])
    if main_s == 0.0:
        sys.exit(f"{sys.argv[1]}: no divesim main thread in the record")
    both = shared(runs["main"], runs["raster"])
    print(f"main thread {main_s:.2f} s, rasteriser {total(runs['raster']):.2f} s, ffmpeg {total(runs['ffmpeg']):.2f} s; "
          f"main thread while a rasteriser thread runs: {both:.2f} s ({100.0 * both / main_s:.0f} % of its run time)")


if __name__ == "__main__":
    main()
