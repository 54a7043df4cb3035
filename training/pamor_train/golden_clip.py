"""Golden embeddings for a FULL-SIZE CLIP ViT-B/32 text tower, through the real-weights path.

No real CLIP weights can be downloaded here, so a text tower of exactly ViT-B/32's shape (width 512,
8 heads, 12 layers, context 77, vocab 49408) gets random values in every parameter, is saved as an
OpenAI-style state dict with a (fake) vision tower beside it, and converted with convert_clip.py,
exactly as a user converts the public checkpoint. The golden file holds the token ids and the
reference's float64 embeddings of a few prompts; the C++ test loads the converted file.

  /usr/bin/python3 -m pamor_train.golden_clip --out-dir DIR
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

import numpy as np
import torch

from . import config as C
from . import safetensors_io
from .convert_clip import convert, load_text_encoder
from .randomize import randomize_
from .text_encoder import TextEncoder
from .tokenizer import default_tokenizer

PROMPTS = ["wave right hand", "a photo of a cat", "walk forward, then turn left and bow!", "jump"]


@torch.no_grad()
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--random-seed", type=int, default=21)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    cfg = C.TextEncoderConfig(width=512, heads=8, layers=12)
    model = randomize_(TextEncoder(cfg), args.random_seed).eval()
    os.makedirs(args.out_dir, exist_ok=True)
    out_file = os.path.join(args.out_dir, "text_encoder.safetensors")
    with tempfile.TemporaryDirectory() as tmp:
        state = {k: v.clone() for k, v in model.state_dict().items()}
        state["visual.proj"] = torch.randn(768, 512)  # the image tower a real checkpoint carries
        state["logit_scale"] = torch.tensor(4.6052)
        ckpt = os.path.join(tmp, "ViT-B-32-random.pt")
        torch.save(state, ckpt)
        convert(ckpt, out_file)
    converted = load_text_encoder(out_file).to(torch.float64).eval()
    ids = torch.from_numpy(default_tokenizer().tokenize(PROMPTS, cfg.context))
    emb = converted(ids)
    reference = model.to(torch.float64)(ids)
    assert torch.allclose(emb, reference, atol=1e-12), "conversion changed the embeddings"
    safetensors_io.save(os.path.join(args.out_dir, "clip-golden.safetensors"),
                        {"ids": ids.numpy().astype(np.int64), "embedding": emb.numpy()},
                        {"format": "pamor-golden-clip", "prompts": "\n".join(PROMPTS)})
    print(f"wrote {out_file} and clip-golden.safetensors in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
