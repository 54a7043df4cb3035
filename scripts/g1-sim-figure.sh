#!/usr/bin/env bash
# The tracking table and pictures of docs/g1.md: `pamor g1 --mode lowcmd` on `pamor sim --band`,
# 10 s per prompt, in a private network namespace. Prints the joint tracking error (executed vs
# commanded, 4.5-8.5 s: after the start ramp, before the stop) per prompt; for the first prompt
# writes a contact sheet (commanded above executed) and the right arm's joint traces.
#   scripts/g1-sim-figure.sh [OUT_DIR]      (default docs/figures; needs the DDS and MuJoCo plugins)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/figures}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pamor=$PWD/build/tools/pamor
prompts=("wave right hand" "wave both hands" "raise left hand")
echo "| prompt | all joints RMS / max (rad) | waist + arms RMS / max (rad) | lowest pelvis (m) |"
echo "|---|---|---|---|"
for i in "${!prompts[@]}"; do
  p=${prompts[$i]}
  sh scripts/netns.sh sh -c "
    '$pamor' sim --band --duration 13 --record '$tmp/exec$i.csv' --record-commanded '$tmp/cmd$i.csv' > '$tmp/sim$i.out' &
    sleep 1
    '$pamor' g1 --model weights/pamor-small --prompt '$p' --valence 0.5 --arousal 0.3 --domain 1 --iface lo \
      --mode lowcmd --duration 10 < /dev/null > '$tmp/g1$i.out'
    wait" >/dev/null
  /usr/bin/python3 - "$tmp/exec$i.csv" "$tmp/cmd$i.csv" "$p" <<'PY'
import sys, numpy as np
e, c = np.loadtxt(sys.argv[1], delimiter=","), np.loadtxt(sys.argv[2], delimiter=",")
sel = slice(int(4.5 * 50), int(8.5 * 50))
d = e[sel, 7:] - c[sel, 7:]
u = d[:, 12:]
print("| %s | %.3f / %.3f | %.3f / %.3f | %.3f |" % (sys.argv[3], np.sqrt((d ** 2).mean()), np.abs(d).max(),
      np.sqrt((u ** 2).mean()), np.abs(u).max(), e[:, 2].min()))
PY
done
for f in exec0 cmd0; do awk -F, 'NR > 225 && NR <= 425' "$tmp/$f.csv" > "$tmp/${f}_cut.csv"; done
"$pamor" render --in "$tmp/cmd0_cut.csv,$tmp/exec0_cut.csv" --fps 50 --frames 8 --cols 8 --size 200x260 \
  --title "commanded (lowcmd, 500 Hz)|executed in pamor sim (band on)" --out "$out/g1_sim_contact.png" >/dev/null
/usr/bin/python3 - "$tmp" "$out/g1_sim_tracking.png" "${prompts[0]}" <<'PY'
import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
tmp, png, prompt = sys.argv[1], sys.argv[2], sys.argv[3]
e = np.loadtxt(tmp + "/exec0.csv", delimiter=",")
c = np.loadtxt(tmp + "/cmd0.csv", delimiter=",")
t = np.arange(len(e)) / 50.0
names = ["right shoulder pitch", "right shoulder roll", "right shoulder yaw", "right elbow"]
fig, ax = plt.subplots(4, 1, figsize=(8, 7), sharex=True)
for k, j in enumerate(range(22, 26)):
    ax[k].plot(t, c[:, 7 + j], label="commanded", lw=1.5)
    ax[k].plot(t, e[:, 7 + j], label="executed", lw=1.0)
    ax[k].set_ylabel(names[k] + "\n(rad)", fontsize=8)
ax[0].set_title("pamor g1 --mode lowcmd on pamor sim --band: '%s', valence 0.5, arousal 0.3" % prompt, fontsize=9)
ax[0].legend(fontsize=8, loc="upper right")
ax[-1].set_xlabel("time (s): start ramp 0-2 s, tracking, stop at 10 s (hold 0.5 s, damp 1 s)")
fig.tight_layout()
fig.savefig(png, dpi=90)
PY
echo "wrote $out/g1_sim_contact.png and $out/g1_sim_tracking.png"
