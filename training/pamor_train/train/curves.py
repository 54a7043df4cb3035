"""One picture of a run's loss curves, every stage side by side:

  /usr/bin/python3 -m pamor_train.train.curves RUN OUT.png

Reads RUN/<stage>_losses.jsonl (written by each stage as it trains)."""
import json
import os
import sys

PANELS = (("mvae", ("recon", "held_out_recon", "fk"), "MVAE (normalised MSE; FK m^2)"),
          ("text_encoder", ("loss", "text_to_motion_acc"), "text encoder (InfoNCE; retrieval accuracy)"),
          ("prior_text", ("huber", "recon"), "text prior"),
          ("prior_valence", ("huber", "recon"), "valence prior"),
          ("prior_arousal", ("huber", "recon"), "arousal prior"))


def read(run: str, stage: str):
    path = os.path.join(run, f"{stage}_losses.jsonl")
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run, out = argv
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(PANELS), figsize=(3.4 * len(PANELS), 3.0))
    for ax, (stage, keys, title) in zip(axes, PANELS):
        rows = read(run, stage)
        steps = [r["step"] for r in rows]
        for k in keys:
            if k in rows[0]:
                ax.plot(steps, [r[k] for r in rows], lw=0.9, label=k)
        if stage != "text_encoder":
            ax.set_yscale("log")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("step", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out + ".partial.png", dpi=100)
    os.replace(out + ".partial.png", out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
