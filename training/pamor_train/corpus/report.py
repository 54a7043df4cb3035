"""The corpus report: counts, what was dropped and why, retargeting quality, and the per-style
affect table (mean and spread of measured valence and arousal for every Bandai style)."""
import math
import os
from collections import Counter, defaultdict
from typing import Dict, List

import numpy as np


def _numeric_leaves(d, prefix=""):
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, bool):
            continue
        if isinstance(v, (int, float)) and math.isfinite(v):
            yield key, float(v)
        elif isinstance(v, dict):
            yield from _numeric_leaves(v, key + ".")


def _spearman(x, y) -> float:
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    if np.std(rx) == 0 or np.std(ry) == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def style_table(records: List[dict], windows: np.ndarray, window_va: np.ndarray, expected: Dict) -> List[dict]:
    """Per (dataset, style): the labels of non-overlapping windows (stride 8) of its segments, and
    the style's offset within action: each clip's mean label minus the mean over its (dataset,
    action)'s clips of every style, averaged over the style's clips. The offset is what the style
    adds; the plain mean also carries which actions the style's surviving clips happen to be."""
    per = defaultdict(list)
    clip_labels = defaultdict(list)
    clip_key = {}
    for (seq, start), lab in zip(windows, window_va):
        r = records[seq]
        if r["kind"] != "segment" or not r["source"].startswith("bandai") or start % 8 or "tempo" in r:
            continue
        per[(r["source"], r["style"])].append(lab)
        clip_labels[r["clip"]].append(lab)
        clip_key[r["clip"]] = (r["source"], r["action_name"], r["style"])
    clip_mean = {c: np.mean(v, axis=0) for c, v in clip_labels.items()}
    by_action = defaultdict(list)
    for c, (src, act, _) in clip_key.items():
        by_action[(src, act)].append(clip_mean[c])
    action_mean = {k: np.mean(v, axis=0) for k, v in by_action.items()}
    offsets = defaultdict(list)
    for c, (src, act, style) in clip_key.items():
        offsets[(src, style)].append(clip_mean[c] - action_mean[(src, act)])
    rows = []
    for (src, style), labs in sorted(per.items()):
        labs = np.asarray(labs)
        off = np.asarray(offsets[(src, style)])
        rows.append({"source": src, "style": style, "clips": len(off), "windows": len(labs),
                     "v_mean": float(labs[:, 0].mean()), "v_std": float(labs[:, 0].std()),
                     "a_mean": float(labs[:, 1].mean()), "a_std": float(labs[:, 1].std()),
                     "v_offset": float(off[:, 0].mean()), "a_offset": float(off[:, 1].mean()),
                     "v_offset_sem": float(off[:, 0].std() / np.sqrt(len(off))), "a_offset_sem": float(off[:, 1].std() / np.sqrt(len(off))),
                     "expected": expected.get(style)})
    return rows


COVERAGE_BINS = 5   # the valence-arousal plane cut into 5 x 5 cells for the coverage figures


def coverage_table(records: List[dict], windows: np.ndarray, window_va: np.ndarray, names: List[str]) -> List[dict]:
    """Per action, over the training split's windows: the 5-95 % range of each axis and the share of
    the 5 x 5 valence-arousal cells holding at least 1 % of the action's windows, for the real
    segments alone ("before") and with the time-warped copies ("after")."""
    rows = []
    acts = np.array([records[s].get("action", -1) if records[s]["kind"] == "segment" else -1 for s in windows[:, 0]])
    train = np.array([records[s]["split"] == "train" for s in windows[:, 0]])
    warped = np.array(["tempo" in records[s] for s in windows[:, 0]])
    edges = np.linspace(-1, 1, COVERAGE_BINS + 1)
    for a, name in enumerate(names):
        row = {"action": name}
        for tag, sel in (("before", (acts == a) & train & ~warped), ("after", (acts == a) & train)):
            lab = window_va[sel]
            if len(lab) == 0:
                row[tag] = None
                continue
            h, _, _ = np.histogram2d(lab[:, 0], lab[:, 1], bins=[edges, edges])
            row[tag] = {"windows": int(len(lab)),
                        "v_p5_p95": [float(np.percentile(lab[:, 0], 5)), float(np.percentile(lab[:, 0], 95))],
                        "a_p5_p95": [float(np.percentile(lab[:, 1], 5)), float(np.percentile(lab[:, 1], 95))],
                        "cells": float((h >= 0.01 * len(lab)).sum() / h.size)}
        rows.append(row)
    return rows


def coverage_figure(records: List[dict], windows: np.ndarray, window_va: np.ndarray, names: List[str], path: str) -> None:
    """One panel per action: the training windows' labels (every 8th window) of the real segments
    and of the time-warped copies, on the valence-arousal plane."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    acts = np.array([records[s].get("action", -1) if records[s]["kind"] == "segment" else -1 for s in windows[:, 0]])
    train = np.array([records[s]["split"] == "train" for s in windows[:, 0]])
    warped = np.array(["tempo" in records[s] for s in windows[:, 0]])
    stride = windows[:, 1] % 8 == 0
    cols = 6
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.3 * cols, 2.3 * rows), squeeze=False, sharex=True, sharey=True)
    for a, name in enumerate(names):
        ax = axes[a // cols][a % cols]
        for sel, colour, label in (((acts == a) & train & warped & stride, "tab:orange", "time-warped"),
                                   ((acts == a) & train & ~warped & stride, "tab:blue", "real")):
            lab = window_va[sel]
            ax.scatter(lab[:, 0], lab[:, 1], s=1.5, alpha=0.35, color=colour, label=label, rasterized=True)
        ax.set_title(name, fontsize=8)
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-1.05, 1.05)
        ax.axhline(0, color="0.8", lw=0.5)
        ax.axvline(0, color="0.8", lw=0.5)
        ax.tick_params(labelsize=6)
    for k in range(len(names), rows * cols):
        axes[k // cols][k % cols].axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("valence", fontsize=7)
    for r in axes:
        r[0].set_ylabel("arousal", fontsize=7)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower right", fontsize=8, markerscale=6)
    fig.suptitle("Training windows per action: real segments and their time-warped copies", fontsize=10)
    fig.tight_layout()
    tmp = path + ".partial.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)


def build_report(records, va_all, window_va, windows, actions, drops, retarget_reports, clips) -> dict:
    seg = [r for r in records if r["kind"] == "segment" and "tempo" not in r]
    chains = [r for r in records if r["kind"] == "chain"]
    counts = {
        "clips_catalogued": len(clips),
        "clips_dropped": len({k for k in drops if not k.startswith("chain_")}),
        "segments": len(seg), "chains": len(chains), "sequences": len(records),
        "time_warped": sum(1 for r in records if "tempo" in r),
        "frames": int(sum(r["frames"] for r in records)),
        "windows": int(len(windows)),
        "hours_at_20hz": round(sum(r["frames"] for r in records) / 20.0 / 3600.0, 3),
        "by_split": {side: {"segments": sum(1 for r in seg if r["split"] == side),
                            "time_warped": sum(1 for r in records if r["split"] == side and "tempo" in r),
                            "chains": sum(1 for r in chains if r["split"] == side),
                            "frames": int(sum(r["frames"] for r in records if r["split"] == side))}
                     for side in ("train", "held_out")},
        "segments_by_action": dict(Counter(r["action_name"] for r in seg)),
        "segments_by_source": dict(Counter(r["source"] for r in seg)),
    }
    # Counted by check (the text before the first ':'); the full reasons stay in dropped_items.
    drop_summary = defaultdict(Counter)
    for k, d in drops.items():
        for reason in d["reasons"] or ["unspecified"]:
            drop_summary[d["stage"]][reason.split(":")[0].strip()] += 1
    quality = {}
    if retarget_reports:
        leaves = defaultdict(list)
        for rep in retarget_reports.values():
            for key, v in _numeric_leaves(rep):
                leaves[key].append(v)
        quality = {k: {"mean": float(np.mean(v)), "max": float(np.max(v)), "min": float(np.min(v))} for k, v in sorted(leaves.items())}
        quality["passed"] = sum(1 for r in retarget_reports.values() if r.get("pass"))
        quality["clips"] = len(retarget_reports)
    styles = style_table(records, windows, window_va, actions.expected_va)
    with_exp = [r for r in styles if r["expected"] is not None]
    agreement = {}
    if len(with_exp) >= 3:
        agreement = {"styles": len(with_exp),
                     "spearman_v_mean": _spearman([r["expected"][0] for r in with_exp], [r["v_mean"] for r in with_exp]),
                     "spearman_a_mean": _spearman([r["expected"][1] for r in with_exp], [r["a_mean"] for r in with_exp]),
                     "spearman_v_offset": _spearman([r["expected"][0] for r in with_exp], [r["v_offset"] for r in with_exp]),
                     "spearman_a_offset": _spearman([r["expected"][1] for r in with_exp], [r["a_offset"] for r in with_exp])}
    return {"counts": counts, "dropped": {k: dict(v) for k, v in drop_summary.items()},
            "dropped_items": drops, "retarget_quality": quality, "styles": styles,
            "coverage": coverage_table(records, windows, window_va, actions.names),
            "style_agreement_with_expected": agreement}


def style_figure(report: dict, path: str) -> None:
    """The valence-arousal plane, two panels: each Bandai style's mean label (± 1 std over its
    400 ms windows), and its offset within action (± 1 standard error over its clips), with the
    expected circumplex position where one is proposed."""
    import os

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.4))
    colours = {"bandai-1": "tab:blue", "bandai-2": "tab:orange"}
    panels = (("v_mean", "a_mean", "v_std", "a_std", "measured mean ± std (windows)", 1.05),
              ("v_offset", "a_offset", "v_offset_sem", "a_offset_sem", "offset within action ± s.e. (clips)", 1.05))
    for ax, (vk, ak, vs, as_, title, lim) in zip(axes, panels):
        for r in report["styles"]:
            c = colours.get(r["source"], "k")
            ax.errorbar(r[vk], r[ak], xerr=r[vs], yerr=r[as_], fmt="o", color=c, alpha=0.85, elinewidth=0.8, capsize=2)
            ax.annotate(r["style"], (r[vk], r[ak]), textcoords="offset points", xytext=(4, 4), fontsize=7.5, color=c)
            if r["expected"] is not None:
                ex, ey = r["expected"]
                ax.plot([ex], [ey], marker="x", color=c, alpha=0.5)
                ax.plot([ex, r[vk]], [ey, r[ak]], color=c, alpha=0.25, lw=0.8, ls="--")
        for src, c in colours.items():
            ax.plot([], [], "o", color=c, label=src)
        ax.plot([], [], "x", color="gray", label="expected (motion-data.md 1.10)")
        ax.axhline(0, color="gray", lw=0.5)
        ax.axvline(0, color="gray", lw=0.5)
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("valence")
        ax.set_ylabel("arousal")
        ax.set_title(title, fontsize=10)
        ax.legend(loc="lower left", fontsize=7.5)
    ag = report.get("style_agreement_with_expected") or {}
    if ag:
        fig.suptitle("Bandai styles retargeted to the G1, labelled by the closed-form measure — rank agreement with the "
                     f"expected positions (offsets): valence ρ = {ag['spearman_v_offset']:+.2f}, arousal ρ = {ag['spearman_a_offset']:+.2f}",
                     fontsize=10)
    fig.tight_layout()
    tmp = path + ".partial.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)


def markdown(report: dict, manifest: dict) -> str:
    """The report's tables as Markdown (docs/corpus.md is written from this)."""
    c = report["counts"]
    out = ["| | segments | time-warped copies | chains | frames (20 Hz) |", "|---|---|---|---|---|"]
    for side in ("train", "held_out"):
        b = c["by_split"][side]
        out.append(f"| {side.replace('_', '-')} | {b['segments']} | {b.get('time_warped', 0)} | {b['chains']} | {b['frames']:,} |")
    out.append(f"| **all** | **{c['segments']}** | **{c.get('time_warped', 0)}** | **{c['chains']}** | **{c['frames']:,}** "
               f"({c['hours_at_20hz']:.2f} h; {c['windows']:,} windows) |")
    files = manifest.get("files", {})
    out += ["", f"Sizes: {', '.join(f'`{k}` {v / 1e6:.1f} MB' for k, v in files.items() if v > 1e6)}; "
            f"{sum(files.values()) / 1e6:.0f} MB in all. Built in {manifest['built']['seconds']:.0f} s "
            f"(retargeting {manifest['built']['retarget_seconds']:.0f} s), {manifest['built']['threads']} threads.", ""]
    out += ["| action | segments |", "|---|---|"]
    out += [f"| {k} | {v} |" for k, v in sorted(c["segments_by_action"].items(), key=lambda kv: -kv[1])]
    out += ["", "| stage | check | dropped |", "|---|---|---|"]
    for stage, checks in report["dropped"].items():
        for check, n in sorted(checks.items(), key=lambda kv: -kv[1]):
            out.append(f"| {stage} | {check} | {n} |")
    out += ["", "| dataset | style | clips | windows | valence mean ± std | arousal mean ± std | valence offset | arousal offset | expected (V, A) |",
            "|---|---|---|---|---|---|---|---|---|"]
    for r in report["styles"]:
        exp = "—" if r["expected"] is None else f"{r['expected'][0]:+.1f}, {r['expected'][1]:+.1f}"
        out.append(f"| {r['source']} | {r['style']} | {r['clips']} | {r['windows']} | {r['v_mean']:+.2f} ± {r['v_std']:.2f} | "
                   f"{r['a_mean']:+.2f} ± {r['a_std']:.2f} | {r['v_offset']:+.2f} ± {r['v_offset_sem']:.2f} | "
                   f"{r['a_offset']:+.2f} ± {r['a_offset_sem']:.2f} | {exp} |")
    cov = [r for r in report.get("coverage", []) if r.get("before")]
    if cov:
        out += ["", f"Valence-arousal coverage of the training windows per action, real segments alone (before) and with "
                f"their {c.get('time_warped', 0):,} time-warped copies (after): 5-95 % range per axis and the share of the "
                f"{COVERAGE_BINS} x {COVERAGE_BINS} cells holding >= 1 % of the action's windows.", "",
                "| action | windows before / after | valence 5-95 % before / after | arousal 5-95 % before / after | cells before / after |",
                "|---|---|---|---|---|"]
        for r in cov:
            b, a = r["before"], r["after"]
            out.append(f"| {r['action']} | {b['windows']:,} / {a['windows']:,} | {b['v_p5_p95'][0]:+.2f}..{b['v_p5_p95'][1]:+.2f} / "
                       f"{a['v_p5_p95'][0]:+.2f}..{a['v_p5_p95'][1]:+.2f} | {b['a_p5_p95'][0]:+.2f}..{b['a_p5_p95'][1]:+.2f} / "
                       f"{a['a_p5_p95'][0]:+.2f}..{a['a_p5_p95'][1]:+.2f} | {b['cells']:.2f} / {a['cells']:.2f} |")
    ag = report.get("style_agreement_with_expected") or {}
    if ag:
        out += ["", f"Rank agreement (Spearman ρ) of the {ag['styles']} styles with an expected position: offsets within action "
                f"valence {ag['spearman_v_offset']:+.2f}, arousal {ag['spearman_a_offset']:+.2f}; plain means valence "
                f"{ag['spearman_v_mean']:+.2f}, arousal {ag['spearman_a_mean']:+.2f}."]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    import json
    import os
    import sys
    root = sys.argv[1]
    with open(os.path.join(root, "report.json")) as f:
        rep = json.load(f)
    with open(os.path.join(root, "manifest.json")) as f:
        man = json.load(f)
    print(markdown(rep, man))
