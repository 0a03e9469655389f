#!/usr/bin/env python3
"""Scale results of lanecast_bench (scale/, occluded/, build/ and crossover/ rows, JSON with
--benchmark_repetitions): a Markdown table of ns/ray per engine against the number of spheres,
the kernel/Embree ratios, and a log-log SVG plot.  Usage: scale_plot.py BENCH.json OUT_DIR"""
import json
import math
import re
import sys
from collections import defaultdict

rows = json.load(open(sys.argv[1]))["benchmarks"]
out = sys.argv[2]
med = {}
for r in rows:
    if r.get("aggregate_name", "median") != "median" or r.get("error_occurred"):
        continue
    name = re.sub(r"/(min_time|real_time|repeats).*$", "", r["run_name"] if "run_name" in r else r["name"])
    if "ns_per_ray" in r:
        med[name] = 1e9 * r["ns_per_ray"]  # the counter is seconds per ray (an inverted rate)
    if name.startswith("build/"):
        med[name] = r["real_time"]
        for k in ("scene_bytes_per_sphere", "peak_build_bytes_per_sphere"):
            if k in r:
                med[name + ":" + k] = r[k]

series = defaultdict(dict)  # (family, engine) -> {n: ns/ray}
for name, v in med.items():
    m = re.match(r"(scale|occluded|crossover)/(\d+)/(.+)/(kernel|kernel_bruteforce|embree)/float$", name)
    if m:  # crossover rows are the scale workloads below 1000 spheres, with the BVH forced
        fam = "scale" if m.group(1) == "crossover" else m.group(1)
        series[(fam + "/" + m.group(3), m.group(4))][int(m.group(2))] = v

lines = ["| workload | n | kernel (BVH) ns/ray | brute force | Embree | kernel / Embree |", "|---|---:|---:|---:|---:|---:|"]
for fam in sorted({f for f, _ in series}):
    for n in sorted(series[(fam, "kernel")]):
        k = series[(fam, "kernel")].get(n)
        b = series[(fam, "kernel_bruteforce")].get(n)
        e = series[(fam, "embree")].get(n)
        cell = lambda x: "—" if x is None else f"{x:.0f}"
        ratio = "—" if not (k and e) else f"{k / e:.2f}"
        lines.append(f"| {fam} | {n} | {cell(k)} | {cell(b)} | {cell(e)} | {ratio} |")
lines += ["", "| build | n | time (ms) | scene bytes/sphere | peak build bytes/sphere |", "|---|---:|---:|---:|---:|"]
for name in sorted(k for k in med if k.startswith("build/") and ":" not in k):
    _, n, eng = name.split("/")
    sb = med.get(name + ":scene_bytes_per_sphere")
    pb = med.get(name + ":peak_build_bytes_per_sphere")
    lines.append(f"| {eng} | {n} | {med[name]:.0f} | {'—' if sb is None else f'{sb:.0f}'} | {'—' if pb is None else f'{pb:.0f}'} |")
open(out + "/scale_table.md", "w").write("\n".join(lines) + "\n")

# Log-log plot: one polyline per (workload, engine).
W, H, L, B = 880, 440, 70, 50
pts = [(n, v) for s in series.values() for n, v in s.items()]
if pts:
    x0, x1 = math.log10(min(n for n, _ in pts)), math.log10(max(n for n, _ in pts))
    y0, y1 = math.floor(math.log10(min(v for _, v in pts))), math.ceil(math.log10(max(v for _, v in pts)))
    X = lambda n: L + (W - L - 250) * (math.log10(n) - x0) / max(x1 - x0, 1e-9)
    Y = lambda v: H - B - (H - B - 20) * (math.log10(v) - y0) / max(y1 - y0, 1e-9)
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"]
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{L}" y="14">ns per ray against spheres (log-log), one thread, float</text>']
    for e in range(int(y0), int(y1) + 1):
        svg.append(f'<line x1="{L}" x2="{W - 250}" y1="{Y(10 ** e):.1f}" y2="{Y(10 ** e):.1f}" stroke="#ddd"/>'
                   f'<text x="{L - 8}" y="{Y(10 ** e) + 4:.1f}" text-anchor="end">1e{e}</text>')
    for n in sorted({n for n, _ in pts}):
        svg.append(f'<text x="{X(n):.1f}" y="{H - B + 16}" text-anchor="middle">{n:g}</text>')
    for i, ((fam, eng), s) in enumerate(sorted((k, v) for k, v in series.items() if v)):
        c = colours[i % len(colours)]
        p = " ".join(f"{X(n):.1f},{Y(v):.1f}" for n, v in sorted(s.items()))
        dash = ' stroke-dasharray="5,3"' if eng == "embree" else (' stroke-dasharray="1,3"' if eng == "kernel_bruteforce" else "")
        svg.append(f'<polyline fill="none" stroke="{c}" stroke-width="2"{dash} points="{p}"/>')
        svg.append(f'<text x="{W - 240}" y="{30 + 14 * i}" fill="{c}">{fam} {eng}</text>')
    svg.append("</svg>")
    open(out + "/scale.svg", "w").write("\n".join(svg) + "\n")
print(open(out + "/scale_table.md").read())
