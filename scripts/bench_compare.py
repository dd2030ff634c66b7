#!/usr/bin/python3
"""Compares two Google Benchmark JSON files (scripts/bench output): per benchmark, the real time
of each and the relative change. Debian 12's libbenchmark-dev does not ship tools/compare.py.

  scripts/bench_compare.py results/bench-old/fit2d_bench.json results/bench/fit2d_bench.json
"""
import json
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        out[b["name"]] = (b["real_time"], b.get("time_unit", "ns"))
    return data.get("context", {}), out


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    (ctx_a, a), (ctx_b, b) = load(sys.argv[1]), load(sys.argv[2])
    print(f"old: {sys.argv[1]} ({ctx_a.get('git_revision', '?')})")
    print(f"new: {sys.argv[2]} ({ctx_b.get('git_revision', '?')})")
    print(f"{'benchmark':<48} {'old':>12} {'new':>12} {'change':>8}")
    for name in sorted(set(a) | set(b)):
        if name in a and name in b:
            (ta, unit), (tb, _) = a[name], b[name]
            change = (tb - ta) / ta * 100 if ta else float("nan")
            print(f"{name:<48} {ta:>10.3f}{unit:>2} {tb:>10.3f}{unit:>2} {change:>+7.1f}%")
        else:
            print(f"{name:<48} {'only in ' + ('old' if name in a else 'new'):>34}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
