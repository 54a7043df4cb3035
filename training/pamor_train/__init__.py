"""PAMoR training package: the PyTorch reference models, diffusion, features and export.

Submodules import torch where they need it; `pamor_train.safetensors_io` needs numpy only.
"""
