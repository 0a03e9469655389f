#!/usr/bin/env python3
"""Every table and figure of lanecast's benchmark results, from the files in bench/results.

    input (each optional)                                  writes into --out DIR
    --bench  lanecast_bench.json (render/, sweep/ rows)    render_table.md, performance.svg
             (its render/random-N/<view>/ rows)            view_time_vs_n.svg
    --scale  scale_bench.json (scale/, occluded/,          scale_table.md, scale.svg
             crossover/, build/ rows)
    --errors error_vs_time.csv (lanecast_error_report)     error_vs_time.svg

The JSON files are Google Benchmark output (--benchmark_format=json or --benchmark_out); a
benchmark's value is its median aggregate when it has one, else the mean of its runs. The
Markdown tables are the ones the README quotes: render throughput in Mrays/s with speed-ups per
scene, and ns per ray per workload, engine and sphere count with the build rows.

Every input is read and every output drawn before anything is written, so bad input (a missing
file, JSON that is not benchmark output, a missing CSV column) is one line on stderr and exit
status 2 with nothing written. Outputs replace their files atomically. The SVGs keep their text
as text and are byte-identical across reruns with the same matplotlib.

    python3 bench/plots.py --bench bench/results/lanecast_bench.json \\
        --scale bench/results/scale_bench.json --errors bench/results/error_vs_time.csv \\
        --out bench/results
"""
import argparse
import csv
import io
import json
import math
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (the backend must be chosen first)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import LogLocator  # noqa: E402

PROG = "plots.py"

# A fixed hash salt (and no date, see svg_bytes) makes reruns byte-identical; text stays
# <text> rather than glyph paths, so the figures are searchable and the tests find the titles.
RC = {"svg.hashsalt": "lanecast", "svg.fonttype": "none", "font.size": 9, "axes.titlesize": 10,
      "axes.grid": True, "grid.color": "#dddddd", "grid.linewidth": 0.6, "legend.fontsize": 8.5}

EN_DASH, EM_DASH = "\u2013", "\u2014"  # the old tools' "no value" marks, kept for identical tables


class InputError(Exception):
    """A bad input file; the message names the file and becomes the one line on stderr."""


# ---------------------------------------------------------------------------------------------
# Reading


def read_benchmarks(path):
    """The "benchmarks" rows of a Google Benchmark JSON file."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from None
    except (ValueError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: not JSON: {e}") from None
    rows = doc.get("benchmarks") if isinstance(doc, dict) else None
    if not isinstance(rows, list) or not all(isinstance(r, dict) and isinstance(r.get("name"), str) for r in rows):
        raise InputError(f'{path}: not Google Benchmark JSON output (no "benchmarks" array of named rows)')
    return rows


def number(path, row, key):
    """row[key] as a float; a non-number is the input's error."""
    value = row.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f'{path}: benchmark {row["name"]}: "{key}" is not a number')
    return float(value)


def base_name(row):
    """The benchmark's name without Google Benchmark's options (/min_time:…, /real_time)."""
    name = row.get("run_name", row["name"])
    return re.sub(r"/(min_time|real_time|repeats).*$", "", name if isinstance(name, str) else row["name"])


def medians(path, rows, value):
    """name → value(path, row): the median aggregate, else the mean of the runs. Rows that
    failed, other aggregates, and rows for which value() is None are left out."""
    runs, result = defaultdict(list), {}
    for row in rows:
        if row.get("error_occurred"):
            continue
        v = value(path, row)
        if v is None:
            continue
        if row.get("run_type") != "aggregate":
            runs[base_name(row)].append(v)
        elif row.get("aggregate_name") == "median":
            result[base_name(row)] = v
    for name, values in runs.items():
        result.setdefault(name, sum(values) / len(values))
    return result


def counter(key):
    """A value() for medians(): the row's `key` counter where it has one."""
    return lambda path, row: number(path, row, key) if key in row else None


TIME_UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def time_ms(key):
    """A value() for medians(): the row's `key` time ("real_time", "cpu_time") in milliseconds."""
    def value(path, row):
        unit = row.get("time_unit", "ns")
        if unit not in TIME_UNIT_MS:
            raise InputError(f'{path}: benchmark {row["name"]}: unknown time_unit "{unit}"')
        return number(path, row, key) * TIME_UNIT_MS[unit]
    return value


real_time_ms = time_ms("real_time")

# The views at scale (view_benchmarks.cpp): render/random-N/<view>/<engine>/float/<W>x<H>.
VIEW_ROW = re.compile(r"render/random-(\d+)/(orthographic|pinhole-outside|pinhole-inside)/(kernel|embree)"
                      r"/float/(\d+x\d+)$")


def read_bench(path):
    """(render/ and sweep/ benchmark name → rays/s, except the view rows; view_series of the
    view rows' CPU times: they are one-thread rows, timed by CPU time)."""
    rows = read_benchmarks(path)
    rates = {n: v for n, v in medians(path, rows, counter("rays/s")).items()
             if n.startswith(("render/", "sweep/")) and not VIEW_ROW.match(n)}
    views = view_series(medians(path, [r for r in rows if VIEW_ROW.match(base_name(r))], time_ms("cpu_time")))
    if not rates and not views:
        raise InputError(f"{path}: no render/ or sweep/ rows with a rays/s counter (not lanecast_bench output?)")
    return rates, views


def view_series(times):
    """size ("400x400") → (view, engine) → sorted [(spheres, ms per frame)] of the view rows."""
    series = defaultdict(lambda: defaultdict(list))
    for name, ms in times.items():
        n, view, engine, size = VIEW_ROW.match(name).groups()
        series[size][(view, engine)].append((int(n), ms))
    return {size: {k: sorted(p) for k, p in lines.items()} for size, lines in series.items()}


def read_scale(path):
    """(ns per ray by scale/occluded/crossover name, build name → {time_ms, byte counters})."""
    rows = read_benchmarks(path)
    # The ns_per_ray counter is an inverted rate: seconds per ray.
    ns = {n: 1e9 * v for n, v in medians(path, rows, counter("ns_per_ray")).items()}
    build_rows = [r for r in rows if base_name(r).startswith("build/")]
    builds = defaultdict(dict)
    for key, value in [("time_ms", real_time_ms), ("scene_bytes_per_sphere", counter("scene_bytes_per_sphere")),
                       ("peak_build_bytes_per_sphere", counter("peak_build_bytes_per_sphere"))]:
        for name, v in medians(path, build_rows, value).items():
            builds[name][key] = v
    if not scale_series(ns) and not builds:
        raise InputError(f"{path}: no scale/, occluded/, crossover/ or build/ rows")
    return ns, dict(builds)


ERROR_COLUMNS = ("variant", "family", "mode", "ns_per_test", "p50", "p99", "max", "misclassified", "hard_failures")
ERROR_NUMBERS = ERROR_COLUMNS[3:]


def read_errors(path):
    """The rows of error_vs_time.csv, with the plotted columns as numbers."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            header, rows = reader.fieldnames or [], list(reader)
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from None
    except (UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: not a CSV file: {e}") from None
    missing = [c for c in ERROR_COLUMNS if c not in header]
    if missing:
        raise InputError(f"{path}: missing CSV column{'s' if len(missing) > 1 else ''}: {', '.join(missing)}")
    if not rows:
        raise InputError(f"{path}: no data rows")
    return [error_row(path, line, row) for line, row in enumerate(rows, start=2)]


def error_row(path, line, row):
    """One CSV row with ERROR_NUMBERS converted to float."""
    out = dict(row)
    for column in ERROR_NUMBERS:
        try:
            out[column] = float(row[column])
        except (TypeError, ValueError):
            raise InputError(f"{path}: line {line}: {column}: not a number: {row[column]!r}") from None
    return out


# ---------------------------------------------------------------------------------------------
# Tables: the README and docs quote their numbers, so their text must not change with the tool

RENDER_RATES = [("kernel f32", "kernel/float/threads:1"), ("kernel f64", "kernel/double/threads:1"),
                ("image f32", "kernel_image/float/threads:1"), ("image f64", "kernel_image/double/threads:1"),
                ("f32 binning off", "kernel/float/threads:1/binning:off"),
                ("scalar_ref", "scalar_ref/double/threads:1"),
                ("embree", "embree/float/threads:1")]
RENDER_RATIOS = [("kernel f32 / ref", "kernel/float/threads:1", "scalar_ref/double/threads:1"),
                 ("kernel f64 / ref", "kernel/double/threads:1", "scalar_ref/double/threads:1"),
                 ("kernel f32 / embree", "kernel/float/threads:1", "embree/float/threads:1"),
                 ("image f32 / ref", "kernel_image/float/threads:1", "scalar_ref/double/threads:1"),
                 ("image f64 / ref", "kernel_image/double/threads:1", "scalar_ref/double/threads:1"),
                 ("image f32 / embree", "kernel_image/float/threads:1", "embree/float/threads:1"),
                 ("kernel 2 thr / 1", "kernel/float/threads:2", "kernel/float/threads:1"),
                 ("image 2 thr / 1", "kernel_image/float/threads:2", "kernel_image/float/threads:1")]


def render_scenes(rates):
    """The scenes of the render/ rows, in name order."""
    return list(dict.fromkeys(n.split("/")[1] for n in sorted(rates) if n.startswith("render/")))


def render_table(rates):
    """render_table.md: Mrays/s per engine and the speed-ups, one line per scene."""
    def cell(key):
        return EN_DASH if key not in rates else "%.3g" % (rates[key] * 1e-6)

    def ratio(a, b):
        return EN_DASH if a not in rates or b not in rates else "%.1f×" % (rates[a] / rates[b])

    heads = [h for h, _ in RENDER_RATES] + [h for h, _, _ in RENDER_RATIOS]
    lines = ["Render throughput in Mrays/s and speed-ups (ratios within one run). kernel = render_into + display, "
             "image = render_image.", "", "| scene |" + "".join(f" {h} |" for h in heads),
             "|---|" + "---|" * len(heads)]
    for scene in render_scenes(rates):
        p = f"render/{scene}/"
        cells = [cell(p + k) for _, k in RENDER_RATES] + [ratio(p + a, p + b) for _, a, b in RENDER_RATIOS]
        lines.append(f"| {scene} |" + "".join(f" {c} |" for c in cells))
    return "\n".join(lines) + "\n"


SCALE_ROW = re.compile(r"(scale|occluded|crossover)/(\d+)/(.+)/(kernel|kernel_bruteforce|embree)/float$")


def scale_series(ns):
    """(workload, engine) → {spheres: ns per ray}; crossover rows are the scale workloads
    below 1000 spheres with the BVH forced, so they join their scale/ series."""
    series = defaultdict(dict)
    for name, v in ns.items():
        m = SCALE_ROW.match(name)
        if m:
            family = "scale" if m.group(1) == "crossover" else m.group(1)
            series[(f"{family}/{m.group(3)}", m.group(4))][int(m.group(2))] = v
    return dict(series)


def scale_table(ns, builds):
    """scale_table.md: ns per ray per workload and sphere count, then the build rows."""
    series = scale_series(ns)

    def cell(x):
        return EM_DASH if x is None else f"{x:.0f}"

    lines = ["| workload | n | kernel (BVH) ns/ray | brute force | Embree | kernel / Embree |",
             "|---|---:|---:|---:|---:|---:|"]
    for workload in sorted({w for w, _ in series}):
        kernel, brute, embree = (series.get((workload, e), {}) for e in ("kernel", "kernel_bruteforce", "embree"))
        for n in sorted(kernel):
            k, b, e = kernel.get(n), brute.get(n), embree.get(n)
            ratio = EM_DASH if not (k and e) else f"{k / e:.2f}"
            lines.append(f"| {workload} | {n} | {cell(k)} | {cell(b)} | {cell(e)} | {ratio} |")
    lines += ["", "| build | n | time (ms) | scene bytes/sphere | peak build bytes/sphere |",
              "|---|---:|---:|---:|---:|"]
    for name in sorted(builds):
        m = re.fullmatch(r"build/(\d+)/([^/]+)", name)
        if m and "time_ms" in builds[name]:
            b = builds[name]
            lines.append(f"| {m.group(2)} | {m.group(1)} | {b['time_ms']:.0f} | "
                         f"{cell(b.get('scene_bytes_per_sphere'))} | {cell(b.get('peak_build_bytes_per_sphere'))} |")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# Figures

# One look per engine in every figure: colour, marker and line style each tell them apart.
ENGINES = {
    "image_f32": dict(label="lanecast render_image, float", color="#d62728", marker="o", linestyle="-"),
    "image_f64": dict(label="lanecast render_image, double", color="#8c564b", marker="s", linestyle="-."),
    "frame_f32": dict(label="lanecast render_into + display (Frame), float", color="#ff7f0e", marker="^",
                      linestyle="--"),
    "intersect_f32": dict(label="lanecast Scene::intersect, float (every sphere tested)", color="#9467bd",
                          marker="P", linestyle="-"),
    "embree": dict(label="Embree 3 rtcIntersect8, float (BVH)", color="#1f77b4", marker="D", linestyle="--"),
    "scalar_ref": dict(label="scalar_ref, double (the chapter's design)", color="#2ca02c", marker="v",
                       linestyle=":"),
}
SCENE_ENGINES = [("image_f32", "kernel_image/float/threads:1"), ("image_f64", "kernel_image/double/threads:1"),
                 ("frame_f32", "kernel/float/threads:1"), ("embree", "embree/float/threads:1"),
                 ("scalar_ref", "scalar_ref/double/threads:1")]
SWEEP_ENGINES = {("render", "kernel_image", "float"): "image_f32", ("render", "kernel", "float"): "frame_f32",
                 ("intersect", "kernel", "float"): "intersect_f32", ("render", "embree", "float"): "embree",
                 ("intersect", "embree", "float"): "embree", ("render", "scalar_ref", "double"): "scalar_ref",
                 ("intersect", "scalar_ref", "double"): "scalar_ref"}
SWEEP_TITLES = {"render": "Renders of random-N scenes (sweep/render/N)",
                "intersect": "Packets of general rays, no render (sweep/intersect/N)"}
NS_PER_RAY = "ns per ray (log scale)"


def svg_bytes(fig):
    """The figure as SVG, without the date so that reruns give the same bytes."""
    buf = io.BytesIO()
    fig.savefig(buf, format="svg", metadata={"Date": None})
    plt.close(fig)
    return buf.getvalue()


def legend_on_top(fig, keys, styles, ncol, top):
    """One legend for every axes, above them, so that it hides no data."""
    handles = [Line2D([], [], **styles[k]) for k in keys]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, top), ncol=ncol, frameon=False)


def log_axes(ax, xlabel, ylabel, title):
    """Log-log axes with a tick at every decade."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(LogLocator(base=10, numticks=12))
    ax.yaxis.set_major_locator(LogLocator(base=10, numticks=12))
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)


def sweep_series(rates):
    """kind ("render" or "intersect") → engine key → sorted [(spheres, ns per ray)]."""
    series = defaultdict(lambda: defaultdict(list))
    for name, rate in rates.items():
        m = re.fullmatch(r"sweep/(render|intersect)/(\d+)/([^/]+)/([^/]+)", name)
        key = m and SWEEP_ENGINES.get((m.group(1), m.group(3), m.group(4)))
        if key:
            series[m.group(1)][key].append((int(m.group(2)), 1e9 / rate))
    return {kind: {k: sorted(p) for k, p in engines.items()} for kind, engines in series.items()}


def draw_sweep(ax, kind, engines):
    """ns per ray against the number of spheres, one line per engine."""
    for key in ENGINES:
        if key in engines:
            n, ns = zip(*engines[key])
            ax.plot(n, ns, markersize=5, linewidth=1.4, **ENGINES[key])
    log_axes(ax, "spheres in the scene (log scale)", NS_PER_RAY, SWEEP_TITLES[kind])


def draw_scenes(ax, rates, scenes):
    """One row per scene: ns per ray of each engine (log x), and lanecast's speed-up."""
    spread = 0.62 / len(SCENE_ENGINES)
    for i, (key, suffix) in enumerate(SCENE_ENGINES):
        points = [(1e9 / rates[f"render/{s}/{suffix}"], row + (i - (len(SCENE_ENGINES) - 1) / 2) * spread)
                  for row, s in enumerate(scenes) if f"render/{s}/{suffix}" in rates]
        if points:
            x, y = zip(*points)
            ax.plot(x, y, linestyle="none", markersize=6, **{k: v for k, v in ENGINES[key].items() if k != "linestyle"})
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(LogLocator(base=10, numticks=12))
    ax.set_yticks(range(len(scenes)), scenes)
    ax.set_ylim(len(scenes) - 0.5, -0.5)
    ax.grid(axis="y", visible=False)
    ax.set(xlabel=NS_PER_RAY + "; lower is faster",
           title="Renders of the built-in scenes, one thread (render/<scene>)")
    speedup_column(ax, rates, scenes)


def speedup_column(ax, rates, scenes):
    """Right of the axes: how many times faster render_image (float) is than Embree and scalar_ref."""
    ax.text(1.02, 1.0, "render_image, float,\ntimes faster than", transform=ax.transAxes, va="bottom", fontsize=8)
    others = (("Embree", "embree/float/threads:1"), ("scalar_ref", "scalar_ref/double/threads:1"))
    for row, s in enumerate(scenes):
        p = f"render/{s}/"
        parts = [f"{label} {times(rates[p + 'kernel_image/float/threads:1'] / rates[p + other])}"
                 for label, other in others if p + other in rates and p + "kernel_image/float/threads:1" in rates]
        ax.text(1.02, row, ", ".join(parts), transform=ax.get_yaxis_transform(), va="center", fontsize=8)


def times(ratio):
    """A speed-up with three significant digits, without an exponent: 37.3×, 3715×."""
    return f"{ratio:.3g}×" if ratio < 1000 else f"{ratio:.0f}×"


def performance_figure(rates):
    """performance.svg: the render/ rows per scene on top, the two sweeps below. The regions
    get their own margins: the scene names need room on the left, the speed-ups on the right."""
    scenes, sweeps = render_scenes(rates), sweep_series(rates)
    kinds = [k for k in ("render", "intersect") if k in sweeps]
    regions = bool(scenes) + bool(kinds)
    height = 1.3 + 4.3 * regions
    fig = plt.figure(figsize=(10, height))
    tops = [1 - 1.6 / height - i * 4.3 / height for i in range(regions)]
    if scenes:
        grid = fig.add_gridspec(1, 1, left=0.23, right=0.78, top=tops[0], bottom=tops[0] - 3.3 / height)
        draw_scenes(fig.add_subplot(grid[0, 0]), rates, scenes)
    if kinds:
        grid = fig.add_gridspec(1, len(kinds), left=0.08, right=0.98, top=tops[-1], bottom=tops[-1] - 3.3 / height,
                                wspace=0.22)
        axes = [fig.add_subplot(grid[0, i]) for i in range(len(kinds))]
        for ax, kind in zip(axes, kinds):
            draw_sweep(ax, kind, sweeps[kind])
        for ax in axes[1:]:
            ax.sharey(axes[0])
    in_scenes = {k for k, suffix in SCENE_ENGINES if any(f"render/{s}/{suffix}" in rates for s in scenes)}
    used = [k for k in ENGINES if k in in_scenes or any(k in sweeps[kind] for kind in kinds)]
    fig.suptitle("lanecast against Embree and the scalar reference: time per ray, one thread", fontsize=12,
                 y=1 - 0.15 / height)
    legend_on_top(fig, used, ENGINES, ncol=2, top=1 - 0.45 / height)
    return fig


SCALE_ENGINES = {
    "kernel": dict(label="lanecast, BVH", color="#d62728", marker="o", linestyle="-"),
    "kernel_bruteforce": dict(label="lanecast, brute force (every sphere)", color="#9467bd", marker="s",
                              linestyle=":"),
    "embree": dict(label="Embree 3, BVH", color="#1f77b4", marker="D", linestyle="--"),
}
SCALE_TITLES = {"scale/pinhole/packet": "nearest hit: pinhole camera rays, 8-ray packets",
                "scale/incoherent/stream": "nearest hit: incoherent rays, one at a time",
                "occluded/packet": "shadow rays (occlusion), 8-ray packets",
                "occluded/stream": "shadow rays (occlusion), one at a time"}


VIEW_COLOURS = {"orthographic": "#2ca02c", "pinhole-outside": "#d62728", "pinhole-inside": "#9467bd"}
VIEW_ENGINES = {"kernel": dict(name="lanecast", marker="o", linestyle="-"),
                "embree": dict(name="Embree 3", marker="D", linestyle="--")}
MS_PER_FRAME = "ms per frame (log scale)"


def view_style(view, engine):
    """Colour by view, marker and line style by engine."""
    look = {k: v for k, v in VIEW_ENGINES[engine].items() if k != "name"}
    return dict(label=f"{view}, {VIEW_ENGINES[engine]['name']}", color=VIEW_COLOURS[view], **look)


def view_figure(series):
    """view_time_vs_n.svg: time per frame against spheres, one axes per frame size (fewest
    pixels first), one line per view and engine."""
    sizes = sorted(series, key=lambda size: math.prod(map(int, size.split("x"))))
    fig, axes = plt.subplots(1, len(sizes), figsize=(5 * len(sizes), 4.7), sharex=True, squeeze=False)
    styles = {}
    for ax, size in zip(axes.flat, sizes):
        for view in VIEW_COLOURS:
            for engine in VIEW_ENGINES:
                points = series[size].get((view, engine))
                if points:
                    styles[(view, engine)] = view_style(view, engine)
                    ax.plot(*zip(*points), markersize=5, linewidth=1.4, **styles[(view, engine)])
        log_axes(ax, "spheres N (log scale)", MS_PER_FRAME, size.replace("x", "×"))
    fig.suptitle("Views at scale: time per frame against sphere count (one thread, float, median CPU time)",
                 fontsize=11, y=0.985)
    fig.subplots_adjust(left=0.08, right=0.97, top=1 - 1.35 / fig.get_figheight(), bottom=0.55 / fig.get_figheight(),
                        wspace=0.22)
    keys = [k for k in ((v, e) for v in VIEW_COLOURS for e in VIEW_ENGINES) if k in styles]
    legend_on_top(fig, keys, styles, ncol=3, top=1 - 0.35 / fig.get_figheight())
    return fig


def scale_figure(ns):
    """scale.svg: ns per ray against spheres, one axes per workload, one line per engine."""
    series = scale_series(ns)
    known = list(SCALE_TITLES)
    workloads = sorted({w for w, _ in series}, key=lambda w: (known.index(w) if w in known else len(known), w))
    cols = min(2, max(len(workloads), 1))
    rows = -(-len(workloads) // cols) or 1
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows + 0.9), sharex=True, sharey=True,
                             squeeze=False)
    for ax, workload in zip(axes.flat, workloads):
        for engine, style in SCALE_ENGINES.items():
            points = sorted(series.get((workload, engine), {}).items())
            if points:
                ax.plot(*zip(*points), markersize=5, linewidth=1.4, **style)
        log_axes(ax, "spheres N (log scale)", "ns per ray (log scale)",
                 f"{workload}\n{SCALE_TITLES.get(workload, '')}".strip())
    for ax in axes.flat[len(workloads):]:
        ax.set_visible(False)
    for ax in axes.flat:
        ax.label_outer()
    fig.suptitle("General rays at scale: time per ray against sphere count (one thread, float, median CPU time)",
                 fontsize=11, y=0.985)
    fig.subplots_adjust(left=0.1, right=0.97, top=1 - 1.15 / fig.get_figheight(), bottom=0.5 / fig.get_figheight(),
                        hspace=0.3, wspace=0.08)
    legend_on_top(fig, list(SCALE_ENGINES), SCALE_ENGINES, ncol=3, top=1 - 0.35 / fig.get_figheight())
    return fig


# Variant look: colour and marker by precision and formulation, hollow and dashed for the
# coherent orthographic path (as in the old hand-written plot).
VARIANT_LOOK = {("float", "stable"): ("#1f77b4", "o"), ("float", "textbook"): ("#ff7f0e", "s"),
                ("double", "stable"): ("#2ca02c", "^"), ("double", "textbook"): ("#d62728", "D")}


def variant_style(row):
    """Line2D style of a CSV row's variant."""
    words = row["variant"].split()
    colour, marker = VARIANT_LOOK.get(tuple(words[:2]), ("#7f7f7f", "X"))
    ortho = row["mode"] == "ortho"
    return dict(color=colour, marker=marker, markerfacecolor="white" if ortho else colour,
                markeredgecolor=colour, linestyle="--" if ortho else "-", label=row["variant"])


def error_range(rows):
    """(floor, top) of a log error axis; errors of 0 are drawn at the floor, a third of the
    smallest error above 0."""
    positive = [r[c] for r in rows for c in ("p50", "p99", "max") if r[c] > 0] or [1.0]
    return min(positive) / 3, max(positive) * 3


def draw_family(ax, family, rows, x_lim):
    """One family: per variant a marker at p99 and a line from p50 to max; a red ring where
    rays were misclassified or failed hard."""
    lo, hi = error_range(rows)
    for r in rows:
        style = variant_style(r)
        x, (p50, p99, top) = r["ns_per_test"], (max(r[c], lo) for c in ("p50", "p99", "max"))
        ax.plot([x, x], [p50, top], color=style["color"], linestyle=style["linestyle"], linewidth=1.1)
        ax.plot([x], [p99], linestyle="none", markersize=6, markeredgewidth=1.3,
                **{k: v for k, v in style.items() if k not in ("linestyle", "label")})
        if r["misclassified"] + r["hard_failures"] > 0:
            ax.plot([x], [p99], linestyle="none", marker="o", markersize=13, markerfacecolor="none",
                    markeredgecolor="#e00000", markeredgewidth=1.2)
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, numticks=8))
    # Room below the floor so that a marker of an error of 0 is not cut by the frame.
    ax.set(ylim=(lo / 2, hi), xlim=x_lim, title=family)


def error_figure(rows):
    """error_vs_time.svg: one axes per family, error against ns per ray–object test."""
    families = list(dict.fromkeys(r["family"] for r in rows))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    cols = min(5, len(families))
    nrows = -(-len(families) // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(2.9 * cols + 0.8, 2.7 * nrows + 1.6), sharex=True,
                             squeeze=False)
    xs = [r["ns_per_test"] for r in rows]
    pad = 0.08 * (max(xs) - min(xs) or max(xs) or 1)
    for ax, family in zip(axes.flat, families):
        draw_family(ax, family, [r for r in rows if r["family"] == family], (min(xs) - pad, max(xs) + pad))
    for ax in axes.flat[len(families):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("ns per ray–object test (median)")
    for ax in axes[:, 0]:
        ax.set_ylabel("scale-normalized t error (u)")
    fig.suptitle("Error against run time per kernel variant and case family: marker = p99, line = p50 to max "
                 "(log scale; an error of 0 is drawn at the bottom)", fontsize=11, y=0.99)
    fig.subplots_adjust(left=0.07, right=0.99, top=1 - 1.15 / fig.get_figheight(),
                        bottom=0.45 / fig.get_figheight(), hspace=0.42, wspace=0.32)
    error_legend(fig, rows, variants)
    return fig


def error_legend(fig, rows, variants):
    """Variants and the failure ring, above the axes."""
    first = {v: next(r for r in rows if r["variant"] == v) for v in variants}
    handles = [Line2D([], [], markersize=6, **variant_style(first[v])) for v in variants]
    handles.append(Line2D([], [], linestyle="none", marker="o", markersize=11, markerfacecolor="none",
                          markeredgecolor="#e00000", label="misclassified or hard failures"))
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.3 / fig.get_figheight()),
               ncol=5, frameon=False)


# ---------------------------------------------------------------------------------------------
# Command line


def outputs(args):
    """Every output file name → its bytes. All inputs are read first, so that bad input fails
    before any drawing."""
    rates, views = read_bench(args.bench) if args.bench else ({}, {})
    scale = read_scale(args.scale) if args.scale else None
    errors = read_errors(args.errors) if args.errors else None
    out = {}
    if rates:
        out["render_table.md"] = render_table(rates).encode()
        out["performance.svg"] = svg_bytes(performance_figure(rates))
    if scale:
        out["scale_table.md"] = scale_table(*scale).encode()
        out["scale.svg"] = svg_bytes(scale_figure(scale[0]))
    if views:
        out["view_time_vs_n.svg"] = svg_bytes(view_figure(views))
    if errors:
        out["error_vs_time.svg"] = svg_bytes(error_figure(errors))
    return out


def write_atomic(path, data):
    """Writes path through a temporary file in its directory, so that it is never half written."""
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        with open(tmp, "xb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--bench", metavar="JSON",
                   help="lanecast_bench JSON: render_table.md, performance.svg, view_time_vs_n.svg")
    p.add_argument("--scale", metavar="JSON", help="scale benchmark JSON: scale_table.md, scale.svg")
    p.add_argument("--errors", metavar="CSV", help="lanecast_error_report's error_vs_time.csv: error_vs_time.svg")
    p.add_argument("--out", metavar="DIR", required=True, help="existing directory for the outputs")
    args = p.parse_args(argv)
    if not (args.bench or args.scale or args.errors):
        p.error("nothing to do: give --bench, --scale or --errors")
    return args


def main(argv=None):
    args = parse_args(argv)
    if not os.path.isdir(args.out):
        return fail(f"--out {args.out}: not an existing directory")
    plt.rcParams.update(RC)
    try:
        files = outputs(args)
    except InputError as e:
        return fail(str(e))
    for name, data in files.items():
        path = os.path.join(args.out, name)
        try:
            write_atomic(path, data)
        except OSError as e:
            return fail(f"{path}: {e.strerror}")
        print(f"wrote {path}")
    return 0


def fail(message):
    print(f"{PROG}: {message}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
