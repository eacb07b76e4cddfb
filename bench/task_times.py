#!/usr/bin/env python3
"""Summarise a DILATANT_TASK_TIMES file (engine/dilatant/engine/task_time_log.hpp).

    DILATANT_TASK_TIMES=/tmp/t.txt build/bench/dilatant_bench --benchmark_filter='BM_Scenario/box_planar/threads:2/'
    bench/task_times.py /tmp/t.txt

For each run (each Simulation of the process) with at least --min-passes passes of
one task count: the median time of every task (us), the CPUs that ran it, how often a
task changed CPU from one pass to the next, and per pass the span (first start to last
end) against the tasks' summed time divided by the CPUs used. A task slower than the
others on 2 threads and not on 1 pays for data the other thread wrote (bench/README.md).
"""
import argparse
import collections
import statistics
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--min-passes", type=int, default=100, help="skip runs with fewer passes (default 100)")
    a = ap.parse_args()
    runs = collections.defaultdict(lambda: collections.defaultdict(dict))
    try:
        with open(a.file) as f:
            for number, line in enumerate(f, 1):
                if line.startswith("#") or not line.strip():
                    continue
                parts = line.split()
                if len(parts) != 6:
                    sys.exit(f"{a.file}:{number}: expected 'run pass task cpu start_us end_us', got {line.strip()!r}")
                run, pas, task, cpu = (int(x) for x in parts[:4])
                runs[run][pas][task] = (cpu, float(parts[4]), float(parts[5]))
    except OSError as e:
        sys.exit(f"{a.file}: {e.strerror}")
    shown = 0
    for run, passes in sorted(runs.items()):
        counts = collections.Counter(len(t) for t in passes.values())
        tasks, n = counts.most_common(1)[0]
        if n < a.min_passes:
            continue
        keys = sorted(p for p, t in passes.items() if len(t) == tasks)
        shown += 1
        dur = collections.defaultdict(list)
        cpus = collections.defaultdict(collections.Counter)
        spans, shares, moves = [], [], 0
        for k, p in enumerate(keys):
            t = passes[p]
            for task, (cpu, s, e) in t.items():
                dur[task].append(e - s)
                cpus[task][cpu] += 1
                if k and keys[k - 1] == p - 1 and passes[p - 1][task][0] != cpu:
                    moves += 1
            used = len({v[0] for v in t.values()})
            spans.append(max(v[2] for v in t.values()) - min(v[1] for v in t.values()))
            shares.append(sum(v[2] - v[1] for v in t.values()) / used)
        print(f"run {run}: {len(keys)} passes of {tasks} tasks")
        print("  task  median us  CPUs (passes)")
        for task in sorted(dur):
            where = ", ".join(f"{c}: {m}" for c, m in sorted(cpus[task].items()))
            print(f"  {task:4d}  {statistics.median(dur[task]):9.1f}  {where}")
        print(f"  span of a pass: median {statistics.median(spans):.1f} us; summed task time / CPUs used: "
              f"median {statistics.median(shares):.1f} us; tasks that changed CPU: {moves} of {len(keys) * tasks}")
    if not shown:
        sys.exit(f"{a.file}: no run with {a.min_passes} passes or more (--min-passes)")


if __name__ == "__main__":
    main()
