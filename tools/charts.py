#!/usr/bin/python3
"""Charts for `bumplab bench` and `bumplab stability` (matplotlib, Debian's python3-matplotlib).

  charts.py tradeoff  tradeoff.csv OUT.png [--peer-depth 0.1]
  charts.py triangles tradeoff.csv OUT.png --chosen-level N --chosen-displaced M
                      [--bumpy-map bricks] [--bumpy-depth 0.08]
  charts.py stability DIR            (reads DIR/*.csv written by `bumplab stability`)

Run with /usr/bin/python3: a pyenv python first on PATH may lack matplotlib.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# One colour and marker per method, the same in every chart.
STYLE = {
    "flat": ("#7f7f7f", "s"), "gouraud": ("#bcbd22", "D"), "phong": ("#1f77b4", "o"),
    "blinn": ("#17becf", "o"), "normal": ("#2ca02c", "^"), "parallax": ("#ff7f0e", "v"),
    "offset-limited": ("#8c564b", "<"), "steep": ("#9467bd", ">"), "pom": ("#d62728", "P"),
    "relief": ("#e377c2", "X"), "displaced": ("#000000", "h"),
}
PEER_MARKER = "*"



def save_atomically(fig, path, dpi):
    """Writes the PNG next to its final name, then renames it there: a crash or a full disk
    leaves the old chart whole (bumplab writes every output this way)."""
    path = str(path)
    temporary = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp." + str(os.getpid()))
    try:
        fig.savefig(temporary, dpi=dpi, format="png")
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def style(method):
    return STYLE.get(method, ("#333333", "o"))


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("depth_scale", "ms", "rmse", "psnr", "ssim"):
            r[k] = float(r[k])
        for k in ("level", "triangles", "views"):
            r[k] = int(r[k])
    return rows


def pareto(points):
    """Points (x, y, ...) on the front: none both faster and more accurate."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def is_default(r, mesh_level):
    if r["preset"] or r["level"] != mesh_level:
        return False
    if r["method"] in ("normal", "parallax", "offset-limited"):
        return r["frame"] == "general"
    return r["frame"] == "general" and r["layers"] in ("8-32@0.5px", "32") and r["refine"] in ("", "5")


MARCHING = ("steep", "pom", "relief")


def short_label(r):
    """What tells two settings of one method apart: layers, refinement, frame."""
    text = r["layers"]
    if r["refine"]:
        text += " r" + r["refine"]
    if r["frame"] == "orthonormal":
        text += " ortho"
    return text


def draw_group(ax, g, mesh_level, zoom):
    seen = set()
    for r in g:
        colour, marker = style(r["method"])
        if r["preset"]:
            ax.scatter(r["ms"], r["rmse"], s=320 if zoom else 220, marker=PEER_MARKER, c=colour,
                       edgecolors="black", linewidths=1.0, zorder=5)
            if zoom:
                ax.annotate(r["preset"], (r["ms"], r["rmse"]), xytext=(9, 4), textcoords="offset points",
                            fontsize=8.5, fontweight="bold")
            continue
        default = is_default(r, mesh_level)
        label = r["method"] if r["method"] not in seen else None
        seen.add(r["method"])
        ax.scatter(r["ms"], r["rmse"], s=100 if default else 45, marker=marker, c=colour, label=label,
                   edgecolors="black" if default else "none", linewidths=1.4, zorder=4, alpha=0.9)
        if zoom and r["method"] in MARCHING:
            ax.annotate(short_label(r) + (" (default)" if default else ""), (r["ms"], r["rmse"]),
                        xytext=(5, -10), textcoords="offset points", fontsize=7, color=colour)
        elif not zoom and r["method"] == "displaced":
            ax.annotate("L%d" % r["level"], (r["ms"], r["rmse"]), xytext=(4, 4), textcoords="offset points",
                        fontsize=7)
    front = pareto([(r["ms"], r["rmse"]) for r in g])
    ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="#444444", linestyle="--",
            linewidth=1.2, zorder=3, label="Pareto front")
    ax.scatter([], [], s=160, marker=PEER_MARKER, c="white", edgecolors="black", label="peer preset")
    phong = [r for r in g if r["method"] == "phong" and r["level"] == mesh_level]
    if phong:
        ax.axvline(phong[0]["ms"], color=style("phong")[0], linestyle=":", linewidth=1)
        ax.annotate(" plain Phong: shading cost 0", (phong[0]["ms"], 0.02), xycoords=("data", "axes fraction"),
                    fontsize=7.5, color=style("phong")[0])


def tradeoff(args):
    rows = read_rows(args.csv)
    groups = []
    for r in rows:
        key = (r["map"], r["depth_scale"])
        if r["map"] != "none" and key not in groups:
            groups.append(key)
    # The peers' depth scale: where the sweep and the peer presets are.
    peer = [g for g in groups if abs(g[1] - args.peer_depth) < 1e-6] or groups[:1]
    phong_levels = [r["level"] for r in rows if r["method"] == "phong" and r["map"] != "none"]
    mesh_level = max(set(phong_levels), key=phong_levels.count) if phong_levels else 0
    # --rows: both (the bench's chart), or one row of it alone (larger, for a lesson step).
    nrows = 2 if args.rows == "both" else 1
    fig, axes = plt.subplots(nrows, len(peer), figsize=(8.2 * len(peer), 5.75 * nrows), squeeze=False)
    for col, (m, depth) in enumerate(peer):
        g = [r for r in rows if (r["map"], r["depth_scale"]) == (m, depth)]
        res = "%s, %d views" % (g[0]["resolution"], g[0]["views"])
        top = axes[0][col] if args.rows != "zoom" else None
        bottom = axes[nrows - 1][col] if args.rows != "top" else None
        drawn = [ax for ax in (top, bottom) if ax is not None]
        if top is not None:
            draw_group(top, g, mesh_level, zoom=False)
            top.set_xscale("log")
            top.set_title("%s map, depth scale %.2f: every setting" % (m, depth))
            top.legend(fontsize=8, loc="upper right", ncol=2)
        for ax in drawn:
            ax.set_xlabel("time per frame (ms; %s; median after warm-up)" % res)
            ax.set_ylabel("error against the displaced surface (RMSE, linear RGB)")
            ax.grid(True, which="both", alpha=0.3)
        if bottom is None:
            continue
        # The zoom: the parallax family against the peers, where the choice is made.
        z = [r for r in g if r["method"] in MARCHING]
        draw_group(bottom, z, mesh_level, zoom=True)
        xs = [r["ms"] for r in z]
        # The orthonormal frame's settings lie far above on the stretched patches: keep the
        # scale for the general frame's, and say where those went.
        ys = [r["rmse"] for r in z if r["frame"] != "orthonormal"]
        above = [r for r in z if r["frame"] == "orthonormal" and r["rmse"] > max(ys, default=0)]
        if above:
            bottom.annotate("off the top: orthonormal frame, RMSE " + ", ".join("%.4f" % r["rmse"] for r in above),
                            (0.02, 0.97), xycoords="axes fraction", fontsize=8, va="top")
        if xs:
            bottom.set_xlim(min(xs) * 0.9, max(xs) * 1.12)
            pad = (max(ys) - min(ys)) * 0.08 + 1e-5
            bottom.set_ylim(min(ys) - pad, max(ys) + pad)
        bottom.set_title("%s: steep, POM and relief settings against the peers (zoom)" % m)
        bottom.legend(fontsize=8, loc="upper right")
    fig.suptitle("Speed against accuracy (lower left is better). Stars: peer presets; black-edged: bumplab's "
                 "defaults; dashed: the Pareto front", fontsize=12)
    fig.tight_layout()
    save_atomically(fig, args.out, dpi=100)
    print("wrote", args.out)


def triangles(args):
    rows = read_rows(args.csv)
    fig, (left, right) = plt.subplots(1, 2, figsize=(15, 5.8))

    def curve(ax, sel, method, label):
        pts = sorted((r["triangles"], r["rmse"], r["level"]) for r in sel if r["method"] == method)
        if not pts:
            return pts
        colour, marker = style(method)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=colour, label=label)
        return pts

    def mark(ax, pts, level, text):
        hit = [p for p in pts if p[2] == level]
        if not hit:
            return
        t, e, _ = hit[0]
        ax.axvline(t, color="#555555", linestyle=":", linewidth=1)
        ax.scatter([t], [e], s=220, facecolors="none", edgecolors="red", linewidths=2, zorder=6)
        ax.annotate(text, (t, e), xytext=(-20, 45), textcoords="offset points", fontsize=9, color="red",
                    arrowprops=dict(arrowstyle="->", color="red"))

    smooth = [r for r in rows if r["map"] == "none"]
    for method in ("flat", "gouraud", "phong"):
        pts = curve(left, smooth, method, method)
        if method == "phong":
            mark(left, pts, args.chosen_level, "chosen: level %d\n(chord error < 0.5 px%s)"
                 % (args.chosen_level, ";\n%s across the views" % args.chosen_range if args.chosen_range else ""))
    left.set_title("Smooth teapot, against the exact surface")
    bumpy = [r for r in rows if r["map"] == args.bumpy_map and abs(r["depth_scale"] - args.bumpy_depth) < 1e-6
             and not r["preset"] and r["method"] in ("displaced", "normal", "phong")]
    pts = curve(right, bumpy, "displaced", "displaced (true geometry)")
    curve(right, [r for r in bumpy if r["frame"] in ("", "general")], "normal", "normal mapping (general frame)")
    rule = "displaced, quads < 0.5 px: level %d%s" % (
        args.chosen_displaced, " (%s across the views)" % args.displaced_range if args.displaced_range else "")
    if args.chosen_displaced in [p[2] for p in pts]:
        mark(right, pts, args.chosen_displaced, "chosen: " + rule)
    elif pts:
        right.annotate("chosen: " + rule + "\nbeyond the levels measured here (the reference's own level is the "
                       "limit)", xy=(0.02, 0.03), xycoords="axes fraction", fontsize=9, color="red")
    for t, e, level in pts:
        right.annotate("L%d" % level, (t, e), xytext=(4, 4), textcoords="offset points", fontsize=7)
    phong = [r for r in bumpy if r["method"] == "phong"]
    if phong:
        right.axhline(phong[0]["rmse"], color=style("phong")[0], linestyle=":", linewidth=1,
                      label="phong, no bumps (level %d)" % phong[0]["level"])
    right.set_title("Bumpy teapot (%s, depth %.2f), against the displaced reference"
                    % (args.bumpy_map, args.bumpy_depth))
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_xlabel("triangles (log scale)")
        ax.set_ylabel("error (RMSE, linear RGB)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=9)
    fig.suptitle("Error against triangle count: model no more than a scene needs", fontsize=12)
    fig.tight_layout()
    save_atomically(fig, args.out, dpi=110)
    print("wrote", args.out)


def stability(args):
    # Each sweep-*.csv (from `bumplab stability`): sweep, method, x, label, value, nonfinite, bound,
    # x_label, y_label, title. One panel per sweep.
    order = ["view-plane", "view-teapot", "light", "specular-leak", "depth", "layers", "level", "poles",
             "frame", "maps"]
    names = [n[6:-4] for n in os.listdir(args.dir) if n.startswith("sweep-") and n.endswith(".csv")]
    names.sort(key=lambda n: (order.index(n) if n in order else len(order), n))
    sweeps = {}
    for name in names:
        with open(os.path.join(args.dir, "sweep-%s.csv" % name), newline="") as f:
            sweeps[name] = list(csv.DictReader(f))
    if not sweeps:
        sys.exit("charts.py: no sweep-*.csv in " + args.dir)
    if args.sweeps:
        wanted = args.sweeps.split(",")
        missing = [w for w in wanted if w not in sweeps]
        if missing:
            sys.exit("charts.py: no sweep-%s.csv in %s" % (missing[0], args.dir))
        sweeps = {w: sweeps[w] for w in wanted}
    cols = len(sweeps) if args.sweeps else 3
    nrows = (len(sweeps) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(6.4 * cols, 4.8 * nrows), squeeze=False)
    for ax, (name, rows) in zip(axes.flat, sweeps.items()):
        categorical = any(not _is_number(r["label"]) for r in rows)
        for method in dict.fromkeys(r["method"] for r in rows):
            sel = [r for r in rows if r["method"] == method]
            colour, marker = style(method.split("-")[0] if method.startswith("normal-") else method)
            if method == "normal-orthonormal":
                colour = "#98df8a"
            xs = [float(r["x"]) for r in sel]
            ys = [float(r["value"]) for r in sel]
            ax.plot(xs, ys, marker=marker, color=colour, label=method, markersize=5,
                    linestyle="none" if categorical else "-")
            bad = [(x, y) for x, y, r in zip(xs, ys, sel) if int(r["nonfinite"]) > 0]
            if bad:
                ax.scatter([b[0] for b in bad], [b[1] if math.isfinite(b[1]) else 0 for b in bad], s=140,
                           marker="x", c="red", zorder=6)
        bound = float(rows[0]["bound"])
        if bound > 0:
            ax.axhline(bound, color="red", linestyle="--", linewidth=1, label="bound %.3g" % bound)
        if categorical:
            ticks = list(dict.fromkeys((float(r["x"]), r["label"]) for r in rows))
            ax.set_xticks([t[0] for t in ticks])
            ax.set_xticklabels([t[1] for t in ticks], rotation=15, fontsize=8, ha="right")
            ax.set_xlim(min(t[0] for t in ticks) - 0.5, max(t[0] for t in ticks) + 0.5)
        elif name == "layers" or name == "level":
            ax.set_xscale("log", base=2)
        elif name == "depth":
            ax.set_xscale("symlog", linthresh=0.05)  # the small scales, where methods part, get room
            ax.set_xlim(left=0)
        if name == "specular-leak":
            ax.set_ylim(bottom=0, top=max(0.05, max(float(r["value"]) for r in rows) * 1.2))
        ax.set_xlabel(rows[0]["x_label"])
        ax.set_ylabel(rows[0]["y_label"])
        ax.set_title(rows[0]["title"], fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    for ax in list(axes.flat)[len(sweeps):]:
        ax.axis("off")
    fig.suptitle("Where methods break (red x: NaN or Inf pixels; dashed red: the stated error bound)", fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.975))
    out = args.out or os.path.join(args.dir, "stability.png")
    save_atomically(fig, out, dpi=100)
    print("wrote", out)


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="chart", required=True)
    t = sub.add_parser("tradeoff")
    t.add_argument("csv")
    t.add_argument("out")
    t.add_argument("--peer-depth", type=float, default=0.1)
    t.add_argument("--rows", choices=("both", "top", "zoom"), default="both",
                   help="top: every setting; zoom: the parallax family against the peers")
    n = sub.add_parser("triangles")
    n.add_argument("csv")
    n.add_argument("out")
    n.add_argument("--chosen-level", type=int, required=True)
    n.add_argument("--chosen-displaced", type=int, required=True)
    n.add_argument("--chosen-range", default="")
    n.add_argument("--displaced-range", default="")
    n.add_argument("--bumpy-map", default="bricks")
    n.add_argument("--bumpy-depth", type=float, default=0.08)
    s = sub.add_parser("stability")
    s.add_argument("dir")
    s.add_argument("--sweeps", default="", help="only these sweeps, comma-separated, in one row (for a lesson)")
    s.add_argument("--out", default="", help="the PNG (default DIR/stability.png)")
    args = p.parse_args()
    {"tradeoff": tradeoff, "triangles": triangles, "stability": stability}[args.chart](args)


if __name__ == "__main__":
    main()
