#!/usr/bin/python3
"""Draws the spin-up's fall (docs/contact.md) as an SVG: the biped at its events, in the
platform's frame, from a run's timeseries.csv.

    build/apps/sepdyn/sepdyn run examples/separation/spin-up.yaml -o out/spin-up
    /usr/bin/python3 tools/spin_up_figure.py out/spin-up/timeseries.csv docs/figures/spin-up.svg
"""
import csv
import math
import sys

K1, LEG = 0.28, 1.0  # the paper biped's hip-to-torso-centre distance and leg length, m
EDGE = 1.0  # the platform's edge in examples/separation/spin-up.yaml (base.extent), m
SNAPSHOTS = [(0.0, "0 s"), (15.91, "15.91 s foot3 lifts"), (17.06, "17.06 s foot2 slips"),
             (17.26, "17.26 s foot2 off the edge"), (17.37, "17.37 s the legs meet"),
             (17.64, "17.64 s stop: below the platform")]
COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#a6761d"]


def links(row):
    x, y = float(row["x"]), float(row["y"])
    th = [float(row[k]) for k in ("th1", "th2", "th3")]
    hip = (x - K1 * math.sin(th[0]), y - K1 * math.cos(th[0]))
    head = (x + K1 * math.sin(th[0]), y + K1 * math.cos(th[0]))
    feet = [(hip[0] + LEG * math.sin(t), hip[1] + LEG * math.cos(t)) for t in th[1:]]
    return [(hip, head), (hip, feet[0]), (hip, feet[1])]


def main(source, target):
    rows = list(csv.DictReader(open(source)))
    scale, left, top = 75.0, -1.2, 2.3  # px per m, the view's left and top edges, m
    px = lambda p: ((p[0] - left) * scale, (top - p[1]) * scale)
    width, height = 7.4 * scale, 3.6 * scale
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{width:.0f}" height="{height:.0f}" fill="white"/>']
    a, b = px((left, 0.0)), px((EDGE, 0.0))
    out.append(f'<line x1="{a[0]:.1f}" y1="{a[1]:.1f}" x2="{b[0]:.1f}" y2="{b[1]:.1f}" '
               'stroke="black" stroke-width="4"/>')
    out.append(f'<text x="{b[0] - 30:.1f}" y="{b[1] + 16:.1f}">edge, x = 1 m</text>')
    for k, (t, label) in enumerate(SNAPSHOTS):
        row = min(rows, key=lambda r: abs(float(r["time"]) - t))
        for p, q in links(row):
            p, q = px(p), px(q)
            out.append(f'<line x1="{p[0]:.1f}" y1="{p[1]:.1f}" x2="{q[0]:.1f}" y2="{q[1]:.1f}" '
                       f'stroke="{COLOURS[k]}" stroke-width="3" stroke-linecap="round"/>')
        out.append(f'<text x="{width - 210:.0f}" y="{16 + 15 * k}" fill="{COLOURS[k]}">'
                   f'{label}</text>')
    out.append(f'<text x="10" y="{height - 8:.0f}">platform frame, x outward '
               '(axis 3 m to the left), y up</text></svg>')
    open(target, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
