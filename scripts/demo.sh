#!/usr/bin/env bash
# The Quick start's first command: builds `pamor`, generates 10 s of "wave right hand" twice with
# the shipped weights — sad (valence -0.7) and happy (valence +0.7), same seed and arousal — and
# renders them as the two rows of one contact sheet when the MuJoCo plugin is built; then labels a
# shipped G1 clip — forward kinematics, 20 Hz features, corpus statistics and the valence/arousal of
# every 400 ms primitive. Outputs land in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh build mujoco
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target pamor
pamor=build/tools/pamor
clips=assets/motions/g1-moves
mkdir -p out

for v in -0.7 0.7; do
  name=$([ "$v" = -0.7 ] && echo sad || echo happy)
  echo "generating 10 s of 'wave right hand' at valence $v, arousal +0.3 with weights/pamor-small"
  $pamor generate --model weights/pamor-small --prompt "wave right hand" --valence "$v" --arousal 0.3 \
    --seconds 10 --seed 1 --out "out/wave_$name.csv"
  echo
done
if $pamor help 2>&1 | grep -q '^  render '; then
  $pamor render --in out/wave_sad.csv,out/wave_happy.csv --fps 20 --out out/wave.png --frames 8 \
    --title "valence -0.7|valence +0.7"
  echo "wrote out/wave_sad.csv, out/wave_happy.csv and their contact sheet out/wave.png (one row each)"
else
  echo "wrote out/wave_sad.csv and out/wave_happy.csv (no MuJoCo renderer in this build: no contact sheet)"
fi
echo

$pamor fk --in $clips/B_HandsUp.csv --fps 60 --out out/B_HandsUp.keypoints.csv
$pamor features --in $clips/B_HandsUp.csv --fps 60 --out out/B_HandsUp.features.csv
$pamor stats --fps 60 --out out/stats.json $clips/B_HandsUp.csv $clips/M_ShortMove14.csv
$pamor label --in $clips/B_HandsUp.csv --fps 60 --stats out/stats.json \
  --out out/B_HandsUp.labels.csv --primitives out/B_HandsUp.primitives.csv

echo
echo "B_HandsUp: valence and arousal of each 400 ms primitive (statistics of the two shipped clips)"
awk -F, 'NR==1 { printf "%9s %7s %7s %7s %7s\n", "primitive", "from_s", "s_m", "v", "a"; next }
         { printf "%9d %7.1f %7.3f %+7.2f %+7.2f\n", $1, ($2 + 2) / 20, $3, $(NF-1), $NF }' out/B_HandsUp.primitives.csv
echo
echo "wrote out/B_HandsUp.{keypoints,features,labels,primitives}.csv and out/stats.json"
