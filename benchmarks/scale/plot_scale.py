#!/usr/bin/env python3
"""Draws the scale study's CSV (ompl_aatsipp_scale_study) as an SVG: median planning time and
planner memory against the number of obstacles and against the map size, log-log axes.
Standard library only.   usage: plot_scale.py scale-results.csv docs/scale.svg"""
import csv
import math
import statistics
import sys
from collections import defaultdict


def medians(rows, sweep, key):
    groups = defaultdict(list)
    for r in rows:
        if r["sweep"] == sweep:
            x = int(r["obstacles"]) if sweep == "obstacles" else int(r["width"]) * int(r["height"])
            groups[x].append(float(r[key]))
    return sorted((x, statistics.median(v)) for x, v in groups.items())


def panel(x0, y0, w, h, title, xlabel, series, xticks):
    out = [f'<g transform="translate({x0},{y0})">',
           f'<rect x="0" y="0" width="{w}" height="{h}" fill="none" stroke="#444"/>',
           f'<text x="{w / 2}" y="-12" text-anchor="middle" font-size="14">{title}</text>',
           f'<text x="{w / 2}" y="{h + 38}" text-anchor="middle" font-size="12">{xlabel}</text>']
    xs = [x for _, pts, _ in series for x, _ in pts]
    ys = [y for _, pts, _ in series for _, y in pts if y > 0]
    lx0, lx1 = math.log10(min(xs)), math.log10(max(xs))
    ly0, ly1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    px = lambda x: (math.log10(x) - lx0) / (lx1 - lx0 or 1) * w
    py = lambda y: h - (math.log10(max(y, 10 ** ly0)) - ly0) / (ly1 - ly0 or 1) * h
    for e in range(ly0, ly1 + 1):
        out.append(f'<line x1="0" x2="{w}" y1="{py(10 ** e):.1f}" y2="{py(10 ** e):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="-6" y="{py(10 ** e) + 4:.1f}" text-anchor="end" font-size="11">1e{e}</text>')
    for x, label in xticks:
        out.append(f'<text x="{px(x):.1f}" y="{h + 16}" text-anchor="middle" font-size="10">{label}</text>')
    for i, (name, pts, colour) in enumerate(series):
        path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        out += [f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{colour}"/>' for x, y in pts]
        out.append(f'<text x="8" y="{18 + 16 * i}" font-size="12" fill="{colour}">{name}</text>')
    out.append("</g>")
    return out


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    series = lambda sweep: [("solve() ms", medians(rows, sweep, "solve_ms"), "#c0392b"),
                            ("setup() ms (table)", medians(rows, sweep, "table_ms"), "#2980b9"),
                            ("planner heap MiB", medians(rows, sweep, "planner_heap_mib"), "#27ae60")]
    obst = series("obstacles")
    maps = series("map")
    sizes = {int(r["width"]) * int(r["height"]): f'{r["width"]}x{r["height"]}' for r in rows if r["sweep"] == "map"}
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="980" height="400" font-family="sans-serif">',
           '<rect width="100%" height="100%" fill="white"/>']
    svg += panel(70, 40, 380, 300, "256 x 256 map", "dynamic obstacles", obst, [(x, str(x)) for x, _ in obst[0][1]])
    svg += panel(570, 40, 380, 300, "128 obstacles", "map size (cells)", maps, sorted(sizes.items()))
    svg.append("</svg>")
    open(sys.argv[2], "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
