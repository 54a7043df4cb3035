#!/usr/bin/env bash
# The tracking picture of docs/g1.md: `pamor g1 --mode lowcmd` on `pamor sim --band` for 10 s of
# "wave right hand", in a private network namespace; then a contact sheet of the executed motion
# above the commanded one (pamor render) and the right arm's joint traces (matplotlib).
#   scripts/g1-sim-figure.sh [OUT_DIR]      (default docs/figures; needs the DDS and MuJoCo plugins)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/figures}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pamor=$PWD/build/tools/pamor
sh plugins/dds/tests/netns.sh sh -c "
  '$pamor' sim --band --duration 14 --record '$tmp/exec.csv' --record-commanded '$tmp/cmd.csv' > '$tmp/sim.out' &
  sleep 1
  '$pamor' g1 --model weights/pamor-small --prompt 'wave right hand' --valence 0.5 --arousal 0.3 --domain 1 --iface lo \
    --mode lowcmd --duration 10 < /dev/null > '$tmp/g1.out'
  wait"
tail -1 "$tmp/sim.out"
# 4.5 .. 8.5 s: tracking (after the 2 s ramp), before the stop.
for f in exec cmd; do
  awk -F, 'NR > 225 && NR <= 425' "$tmp/$f.csv" > "$tmp/${f}_cut.csv"
done
"$pamor" render --in "$tmp/cmd_cut.csv,$tmp/exec_cut.csv" --fps 50 --frames 8 --cols 8 --size 200x260 \
  --title "commanded (lowcmd, 500 Hz)|executed in MuJoCo (band on)" --out "$out/g1_sim_contact.png"
/usr/bin/python3 - "$tmp" "$out/g1_sim_tracking.png" <<'PY'
import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
tmp, png = sys.argv[1], sys.argv[2]
e = np.loadtxt(tmp + "/exec.csv", delimiter=",")
c = np.loadtxt(tmp + "/cmd.csv", delimiter=",")
t = np.arange(len(e)) / 50.0
names = ["right shoulder pitch", "right shoulder roll", "right shoulder yaw", "right elbow"]
fig, ax = plt.subplots(4, 1, figsize=(8, 7), sharex=True)
for k, j in enumerate(range(22, 26)):
    ax[k].plot(t, c[:, 7 + j], label="commanded", lw=1.5)
    ax[k].plot(t, e[:, 7 + j], label="executed", lw=1.0)
    ax[k].set_ylabel(names[k] + "\n(rad)", fontsize=8)
sel = (t >= 4.5) & (t < 8.5)
err = e[sel, 7:] - c[sel, 7:]
ax[0].set_title("pamor g1 --mode lowcmd on pamor sim --band: 'wave right hand', v 0.5 a 0.3\n"
                "tracking 4.5-8.5 s, all joints: RMS %.3f rad, max %.3f rad" % (np.sqrt((err ** 2).mean()), np.abs(err).max()),
                fontsize=9)
ax[0].legend(fontsize=8, loc="upper right")
ax[-1].set_xlabel("time (s): ramp 0-2 s, tracking, stop at 10 s (hold 0.5 s, damp 1 s)")
fig.tight_layout()
fig.savefig(png, dpi=90)
print("wrote", png)
PY
