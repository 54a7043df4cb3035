# The layer order of the core headers, include/pamor/ (README.md, "Layout"), bottom to top.
# Each entry is one layer: the folders in it, separated by spaces; "." is include/pamor/ itself
# (generator.hpp, selftest.hpp). A header may include headers of its own folder and of strictly
# lower layers, never a higher layer nor another folder of its own layer, never a plugin's headers
# (PAMOR_PLUGIN_FOLDERS) and never another folder's detail/ headers (implementation pieces).
# tests/layering checks every header against this list; a new folder goes in here first.
set(PAMOR_LAYERS
  "util math"            # L0: errors, RNG, SHA-256; rotations
  "io robot"             # L1: JSON, CSV, safetensors; the G1 model and its pose type
  "text nn mocap"        # L2: tokenizer; network layers and kernels; BVH
  "kinematics"           # L3: forward kinematics, ground contact
  "motion"               # L4: features, resampling, blending, motion CSV
  "affect retarget"      # L5: valence/arousal labeller; BVH-to-G1 retargeting
  "model"                # L6: model folder, networks, guidance and schedule values
  "diffusion"            # L7: sampler, composer
  "."                    # L8: the generator and its self-test
  "runtime"              # L9: the player, its command queue and the transport interface
)

# Folders under include/pamor/ that belong to plugins (plugins/<name>/include/pamor/<name>/).
set(PAMOR_PLUGIN_FOLDERS mujoco lcm dds)
