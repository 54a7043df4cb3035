#!/usr/bin/python3
"""Draws docs/figures/architecture.png: the layers of include/pamor/ with the plugins, tools and
training around them (left), and how data flows from a BVH file to a robot command (right).

    /usr/bin/python3 docs/figures/make_architecture.py      (needs python3-matplotlib)

The layer list is read from cmake/PamorLayers.cmake, the one place the order is written, so the
picture follows it; everything else is drawn from the tables below (docs/architecture.md).
"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
OUT = os.path.join(HERE, "architecture.png")

# What each folder holds, for the labels (one short phrase each).
ABOUT = {
    "util": "errors, RNG, SHA-256",
    "math": "rotations",
    "io": "JSON, CSV, safetensors",
    "robot": "G1 model, RobotPose",
    "text": "CLIP tokenizer",
    "nn": "layers, SIMD kernels, pool",
    "mocap": "BVH, human FK",
    "kinematics": "forward kinematics, soles",
    "motion": "features, CSV, resample, blend",
    "affect": "cues, V-A labeller",
    "retarget": "human to G1: targets, IK",
    "model": "MVAE, priors, text encoder, model folder,\nguidance and schedule values",
    "diffusion": "composer, sampler",
    ".": "generator.hpp, selftest.hpp",
}


def read_layers():
    """The PAMOR_LAYERS list of cmake/PamorLayers.cmake: one list of folders per layer, bottom first."""
    path = os.path.join(ROOT, "cmake", "PamorLayers.cmake")
    text = open(path, encoding="utf-8").read()
    m = re.search(r"set\(PAMOR_LAYERS(.*?)\n\)", text, re.S)
    if not m:
        sys.exit(f"{path}: no set(PAMOR_LAYERS ...) block")
    layers = [s.split() for s in re.findall(r'^\s*"([^"]*)"', m.group(1), re.M)]
    if not layers:
        sys.exit(f"{path}: PAMOR_LAYERS is empty")
    return layers


def box(ax, x, y, w, h, text, face, edge="#333333", size=8.5, weight="normal", style="round,pad=0.02"):
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle=style, fc=face, ec=edge, lw=1.0))
    ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=size, weight=weight, wrap=True)


def arrow(ax, a, b, color="#333333", style="-|>", lw=1.2, ls="-", rad=0.0):
    ax.add_patch(FancyArrowPatch(a, b, arrowstyle=style, mutation_scale=11, color=color, lw=lw, ls=ls,
                                 connectionstyle=f"arc3,rad={rad}", shrinkA=2, shrinkB=2))


def draw_layers(ax, layers):
    ax.set_xlim(0, 10)
    ax.set_ylim(-2.6, len(layers) + 1.5)
    ax.axis("off")
    ax.set_title("include/pamor/: the header-only core, bottom to top", fontsize=11, weight="bold", loc="left")
    core_x, core_w = 0.9, 6.0
    for i, folders in enumerate(layers):
        y = i
        ax.text(0.45, y + 0.4, f"L{i}", ha="center", va="center", fontsize=9, weight="bold", color="#555555")
        n = len(folders)
        gap = 0.12
        w = (core_w - gap * (n - 1)) / n
        for j, f in enumerate(folders):
            name = "pamor/ (top level)" if f == "." else f + "/"
            face = "#fde2c8" if f == "." else ("#dbe9f6" if i % 2 == 0 else "#e8f1fa")
            box(ax, core_x + j * (w + gap), y + 0.08, w, 0.72, f"{name}\n{ABOUT.get(f, '')}", face, size=8)
    top = len(layers)
    ax.annotate("", xy=(0.45, top - 0.1), xytext=(0.45, -0.15),
                arrowprops=dict(arrowstyle="-|>", color="#999999", lw=1.0))
    ax.text(core_x, top + 0.25,
            "a header includes its own folder and strictly lower layers only;\n"
            "detail/ subfolders are internal; order written once in cmake/PamorLayers.cmake, ctest 'layering'",
            fontsize=8, va="bottom", color="#444444")

    # Plugins, tools and training stand beside the core and depend on it, never the reverse.
    side_x, side_w = 7.35, 2.55
    box(ax, side_x, top - 2.2, side_w, 1.9,
        "plugins/\nmujoco: replay, plausibility,\noffscreen render\nlcm, dds: transports\n(not built yet)",
        "#e3f2d9", size=8)
    box(ax, side_x, top - 4.4, side_w, 1.7, "tools/pamor\nthe command line:\nfk, features, label, stats,\n"
        "retarget, check, render,\ngenerate, info, bench, quantize", "#f3e3f3", size=7.6)
    box(ax, side_x, top - 6.6, side_w, 1.7, "examples/\nminimal programs\n(run as tests)", "#f0f0f0", size=8)
    for yy in (top - 1.25, top - 3.55, top - 5.75):
        arrow(ax, (side_x, yy), (core_x + core_w + 0.05, yy), color="#4d7f3a")
    ax.text(side_x + side_w / 2, top - 0.15, "depend on pamor::core\n(never the reverse)",
            ha="center", va="bottom", fontsize=8, color="#4d7f3a")

    box(ax, core_x, -2.45, core_w + 3.0, 1.55,
        "training/pamor_train (Python, PyTorch): the same definitions written independently —\n"
        "corpus builder, features, labeller, MVAE, priors, text encoder, training, export to the weights format,\n"
        "golden vectors the C++ tests compare against. It calls the pamor tool; the core never calls it.",
        "#fff6cc", size=8)
    arrow(ax, (core_x + core_w / 2, -0.9), (core_x + core_w / 2, 0.05), color="#8a6d00", ls="--")
    ax.text(core_x + core_w / 2 + 0.1, -0.48, "weights folder, golden vectors", fontsize=7.5, color="#8a6d00")


def draw_flow(ax):
    ax.set_xlim(0, 11.2)
    ax.set_ylim(0, 12.6)
    ax.axis("off")
    ax.set_title("Data flow: from motion capture to a robot command", fontsize=11, weight="bold", loc="left")
    off = "#e8f1fa"   # offline, once
    train = "#fff6cc"  # training (Python)
    live = "#fde2c8"  # on the robot
    steps = [
        # (x, y, w, h, text, face)
        (0.2, 11.2, 4.4, 1.0, "BVH clip (human mocap)\nmocap/bvh.hpp", off),
        (0.2, 9.7, 4.4, 1.0, "retarget to the G1\nretarget/, pamor retarget", off),
        (0.2, 8.2, 4.4, 1.0, "motion CSV, 20 Hz (36 columns)\nmotion/motion_csv.hpp", off),
        (0.2, 6.7, 4.4, 1.0, "69-d features\nmotion/features.hpp", off),
        (0.2, 5.2, 4.4, 1.0, "valence-arousal labeller\naffect/, pamor label / stats", off),
        (0.2, 3.7, 4.4, 1.0, "corpus: motion, windows,\nlabels, V-A statistics", train),
        (0.2, 2.2, 4.4, 1.0, "training (PyTorch)\nMVAE, text encoder, 3 priors", train),
        (0.2, 0.7, 4.4, 1.0, "weights folder\nsafetensors + manifest.json", train),
        (5.4, 0.7, 4.4, 1.0, "Generator::load\npamor/generator.hpp", live),
        (5.4, 2.2, 4.4, 1.0, "prompt, valence, arousal\n(live, between primitives)", live),
        (5.4, 3.7, 4.4, 1.0, "10 denoising steps x 3 priors\ncomposed (diffusion/)", live),
        (5.4, 5.2, 4.4, 1.0, "MVAE decoder -> 8 feature frames\n-> poses (model/, motion/)", live),
        (5.4, 6.7, 4.4, 1.0, "Primitive: 8 poses, 400 ms\nblend, clamp, lift onto the floor", live),
        (5.4, 8.2, 4.4, 1.0, "transports: LCM, DDS (planned)\nor MuJoCo replay / render", live),
        (5.4, 9.7, 4.4, 1.0, "robot command\n(G1 joint targets)", live),
    ]
    for x, y, w, h, t, f in steps:
        box(ax, x, y, w, h, t, f, size=8.2)
    for i in range(7):
        x, y, w, h = steps[i][:4]
        arrow(ax, (x + w / 2, y), (x + w / 2, steps[i + 1][1] + steps[i + 1][3]))
    arrow(ax, (4.6, 1.2), (5.4, 1.2))
    for i in range(8, 14):
        x, y, w, h = steps[i][:4]
        arrow(ax, (x + w / 2, y + h), (x + w / 2, steps[i + 1][1]))
    # The last two frames of each primitive are the next one's history.
    arrow(ax, (9.8, 7.2), (9.8, 4.2), color="#b35900", rad=-0.45, ls="--")
    ax.text(10.5, 5.7, "last 2 frames:\nnext history", fontsize=7.5, color="#b35900", ha="left", va="center")
    # Labeller statistics ship with the model and measure what it generates.
    arrow(ax, (4.6, 5.9), (5.4, 6.95), color="#4d7f3a", ls="--")
    ax.text(5.0, 5.45, "measures\nthe output", fontsize=7, color="#4d7f3a", ha="center", va="top")
    # g1-moves clips are G1 motion CSVs already.
    ax.text(5.0, 9.45, "G1 clips\n(g1-moves)", fontsize=7, color="#555555", ha="center", va="center")
    arrow(ax, (5.0, 9.1), (4.62, 8.75), color="#555555")
    handles = [FancyBboxPatch((0, 0), 1, 1, fc=c, ec="#333333") for c in (off, train, live)]
    ax.legend(handles, ["offline, C++ (pamor tool)", "offline, Python (training/)", "on the robot, C++ core"],
              loc="upper right", fontsize=8, frameon=False, bbox_to_anchor=(1.0, 1.0))


def main():
    layers = read_layers()
    fig, (a, b) = plt.subplots(1, 2, figsize=(17, 9.2), gridspec_kw={"width_ratios": [1.0, 1.05]})
    draw_layers(a, layers)
    draw_flow(b)
    fig.tight_layout()
    fig.savefig(OUT, dpi=110)
    print(f"wrote {os.path.relpath(OUT, ROOT)} ({len(layers)} layers from cmake/PamorLayers.cmake)")


if __name__ == "__main__":
    main()
