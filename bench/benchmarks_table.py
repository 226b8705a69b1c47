#!/usr/bin/env python3
"""Markdown tables for docs/BENCHMARKS.md from clipkit_bench JSON output.

    clipkit_bench --benchmark_out=run.json --benchmark_out_format=json ...
    bench/benchmarks_table.py run.json

One table per workload (the benchmark name without its last component, the
implementation): time per item (from the median's items_per_second, which
Google Benchmark computes from CPU time; ns per segment for line_clip_rect,
µs per polygon for polygon_clip_rect) or, for the boolean and tessellate
workloads, CPU time per call, the coefficient of variation, the result
counter, the output vertices and the heap of one measured call where the
benchmark reports them (out_vertices, peak_bytes and kept_bytes: the boolean
and tessellate rows; bench/heap_counter.hpp), ratios against the anchors,
and the targets.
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
    "polygon_clip_rect": [
        ("clipkit_float", "geos_cliprect", 0.2),
        ("clipkit_fixed", "geos_cliprect", 0.2),
        ("clipkit_exact", "cgal_epeck", 0.2),
    ],
}
# (implementation, limit): time per item of impl <= limit, in the table's unit.
ABSOLUTE_TARGETS = {
    "polygon_clip_rect": [("clipkit_float", 20.0), ("clipkit_fixed", 20.0)],
}
ANCHORS = {
    "line_clip_rect": ["naive_liang_barsky", "cgal_epeck", "memcpy"],
    "polygon_clip_rect": ["geos_cliprect", "boost", "clipper1", "cgal_epeck"],
    "boolean_star": ["clipper1", "cgal_epeck"],
    "boolean_random": ["clipper1"],
    "boolean_random_scale1": ["clipper1"],
    "tessellate": ["glu", "cgal_epick"],
}
# workload -> (item, unit, seconds per unit, count counter, result counter, result header);
# item "call": the time per iteration (CPU time), not per item. Looked up by the
# whole workload name, then by its first component.
UNITS = {
    "line_clip_rect": ("segment", "ns", 1e-9, "segments", "kept", "non-empty"),
    "polygon_clip_rect": ("polygon", "µs", 1e-6, "polygons", "pieces", "pieces"),
    "boolean_star": ("call", "ms", 1e-3, "input_vertices", "polygons", "polygons"),
    "boolean_random": ("call", "ms", 1e-3, "input_vertices", "polygons", "polygons"),
    "boolean_random_scale1": ("call", "ms", 1e-3, "input_vertices", "polygons", "polygons"),
    "tessellate": ("call", "ms", 1e-3, "vertices", "triangles", "triangles"),
}
DEFAULT_UNITS = ("item", "ns", 1e-9, "items", "kept", "kept")
TIME_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
# Optional columns: (counter, header, format), shown when any row has the counter.
EXTRA = [
    ("out_vertices", "out vertices", lambda v: f"{int(v):,}"),
    ("peak_bytes", "peak MiB", lambda v: f"{v / 1048576:.3f}"),
    ("kept_bytes", "kept MiB", lambda v: f"{v / 1048576:.3f}"),
]


def family(workload):
    return workload.split("/")[0]


def per_item_time(e, item, seconds):
    if item != "call" and "items_per_second" in e:
        return 1 / e["items_per_second"] / seconds
    return e["cpu_time"] * TIME_UNITS[e.get("time_unit", "ns")] / seconds


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(dict)  # workload -> impl -> {aggregate: entry}
    # Registration order (family_index), also under --benchmark_enable_random_interleaving.
    benchmarks = sorted(enumerate(data["benchmarks"]),
                        key=lambda ib: (ib[1].get("family_index", 0), ib[0]))
    for _, b in benchmarks:
        name = b.get("run_name", b["name"])
        workload, _, impl = name.rpartition("/")
        agg = b.get("aggregate_name", "single")
        runs[workload].setdefault(impl, {})[agg] = b
    return data.get("context", {}), runs


def main(path):
    context, runs = load(path)
    for workload, impls in runs.items():
        item, unit, seconds, count_key, result_key, result_head = UNITS.get(
            workload, UNITS.get(family(workload), DEFAULT_UNITS))
        stat = {}
        errors = {}
        for impl, aggs in impls.items():
            e = aggs.get("median", aggs.get("single"))
            if e.get("error_occurred"):
                errors[impl] = e.get("error_message", "error")
                continue
            cv = aggs.get("cv")
            per_item = per_item_time(e, item, seconds)
            stat[impl] = (per_item, cv["cpu_time"] if cv else None, e.get(result_key),
                          e.get(count_key), e.get("area_rel_err"),
                          [e.get(key) for key, _, _ in EXTRA])
        anchors = [a for a in ANCHORS.get(workload, ANCHORS.get(family(workload), []))
                   if a in stat]
        has_area = any(s[4] is not None for s in stat.values())
        extra = [i for i in range(len(EXTRA)) if any(s[5][i] is not None for s in stat.values())]
        print(f"### {workload}\n")
        head = f"| implementation | {count_key} | {unit}/{item} | cv | {result_head} |"
        if has_area:
            head += " area vs exact |"
        head += "".join(f" {EXTRA[i][1]} |" for i in extra)
        head += "".join(f" vs {a} |" for a in anchors)
        print(head)
        print("|" + "---|" * (5 + int(has_area) + len(extra) + len(anchors)))
        for impl, (t, cv, kept, n, rel, values) in stat.items():
            cells = [impl, f"{int(n):,}" if n else "", f"{t:.3g}" if item == "call" else f"{t:.1f}",
                     f"{100 * cv:.1f}%" if cv is not None else "",
                     f"{int(kept)}" if kept is not None else ""]
            if has_area:
                cells.append("" if rel is None else ("equal" if rel == 0 else f"{rel:.1e}"))
            cells += ["" if values[i] is None else EXTRA[i][2](values[i]) for i in extra]
            cells += [f"{t / stat[a][0]:.2f}x" for a in anchors]
            print("| " + " | ".join(cells) + " |")
        for impl, msg in errors.items():
            print(f"| {impl} | ERROR: {msg} |")
        print()
        for impl, anchor, limit in TARGETS.get(workload, []):
            if impl in stat and anchor in stat:
                r = stat[impl][0] / stat[anchor][0]
                verdict = "met" if r <= limit else "NOT met"
                print(f"- {impl} <= {limit}x {anchor}: {r:.2f}x, {verdict}")
        for impl, limit in ABSOLUTE_TARGETS.get(workload, []):
            if impl in stat:
                t = stat[impl][0]
                verdict = "met" if t <= limit else "NOT met"
                print(f"- {impl} <= {limit:g} {unit}/{item}: {t:.1f} {unit}/{item}, {verdict}")
        print()


if __name__ == "__main__":
    main(sys.argv[1])
