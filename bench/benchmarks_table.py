#!/usr/bin/env python3
"""Markdown tables for docs/BENCHMARKS.md from clipkit_bench JSON output.

    clipkit_bench --benchmark_out=run.json --benchmark_out_format=json ...
    bench/benchmarks_table.py run.json

One table per workload: ns per item (from the median's items_per_second, which
Google Benchmark computes from CPU time), the coefficient of variation, the
`kept` counter, ratios against the anchors, and the line_clip_rect targets.
"""
import json
import sys
from collections import defaultdict

# (implementation, anchor, limit): time per item of impl <= limit * anchor's.
TARGETS = {
    "line_clip_rect": [
        ("clipkit_float_liang_barsky", "naive_liang_barsky", 1.2),
        ("clipkit_float_batch", "memcpy", 3.0),
        ("clipkit_fixed_liang_barsky", "naive_liang_barsky", 1.5),
        ("clipkit_exact_liang_barsky", "cgal_epeck", 1.0),
    ],
}
ANCHORS = {"line_clip_rect": ["naive_liang_barsky", "cgal_epeck", "memcpy"]}


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(dict)  # workload -> impl -> {aggregate: entry}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        workload, _, impl = name.partition("/")
        agg = b.get("aggregate_name", "single")
        runs[workload].setdefault(impl, {})[agg] = b
    return data.get("context", {}), runs


def ns_per_item(entry):
    return 1e9 / entry["items_per_second"]


def main(path):
    context, runs = load(path)
    for workload, impls in runs.items():
        anchors = [a for a in ANCHORS.get(workload, []) if a in impls]
        stat = {}
        for impl, aggs in impls.items():
            e = aggs.get("median", aggs.get("single"))
            cv = aggs.get("cv")
            stat[impl] = (ns_per_item(e), cv["cpu_time"] if cv else None, e.get("kept"),
                          e.get("segments"))
        print(f"### {workload}\n")
        head = "| implementation | segments | ns/segment | cv | non-empty |" + "".join(
            f" vs {a} |" for a in anchors)
        print(head)
        print("|" + "---|" * (5 + len(anchors)))
        for impl, (ns, cv, kept, n) in stat.items():
            cells = [impl, f"{int(n):,}" if n else "", f"{ns:.1f}",
                     f"{100 * cv:.1f}%" if cv is not None else "",
                     f"{int(kept)}" if kept is not None else ""]
            cells += [f"{ns / stat[a][0]:.2f}x" for a in anchors]
            print("| " + " | ".join(cells) + " |")
        print()
        for impl, anchor, limit in TARGETS.get(workload, []):
            if impl in stat and anchor in stat:
                r = stat[impl][0] / stat[anchor][0]
                verdict = "met" if r <= limit else "NOT met"
                print(f"- {impl} <= {limit}x {anchor}: {r:.2f}x, {verdict}")
        print()


if __name__ == "__main__":
    main(sys.argv[1])
