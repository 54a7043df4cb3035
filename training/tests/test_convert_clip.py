"""convert_clip: public CLIP text-tower checkpoints -> the project's text_encoder.safetensors.

A full-size CLIP ViT-B/32 text tower (width 512, 8 heads, 12 layers, context 77, vocab 49408) with
every parameter random is written the ways users get it: OpenAI's TorchScript archive (fp16, with a
visual tower and logit_scale), a plain torch.save state dict, and Hugging Face names (a CLIPModel
safetensors file written here by hand, header not padded, keys in no particular order, and a
CLIPTextModelWithProjection pytorch_model.bin). The Hugging Face tensors come from a mapping written
in this file (OpenAI -> HF, the opposite direction of the converter) and are checked with a forward
pass written here from the Hugging Face model's definition (separate q/k/v, q scaled by
head_dim^-0.5, causal mask, quick_gelu, final layer norm, pooled token at argmax(ids), bias-free
text_projection), in float64. Every converted file is read back with the project's loader.
"""
import contextlib
import io
import json
import os
import random
import struct
import subprocess
import sys
import tempfile
import unittest
from collections import OrderedDict

import math

import numpy as np
import torch
from torch import nn

from pamor_train import config as C
from pamor_train import convert_clip as cc
from pamor_train import export
from pamor_train.text_encoder import TextEncoder
from pamor_train.tokenizer import default_tokenizer

TRAINING = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WIDTH, HEADS, LAYERS, CONTEXT, VOCAB, EMBED = 512, 8, 12, 77, 49408, 512
PROMPTS = [
    "a person walks happily",
    "An angry man stomps forward, fists clenched!",
    "",
    "she jumps 3 times & waves — excited",
    "slowly " * 100,  # longer than the context: cut, EOT last
]


# ----------------------------------------------------------------------------- independent HF side

def openai_to_hf(sd):
    """OpenAI CLIP text names -> Hugging Face CLIPTextModelWithProjection names (written from the
    HF module layout: q/k/v are the three row blocks of in_proj; text_projection.weight = P^T)."""
    hf = OrderedDict()
    hf["text_model.embeddings.token_embedding.weight"] = sd["token_embedding.weight"]
    hf["text_model.embeddings.position_embedding.weight"] = sd["positional_embedding"]
    n_layers = len({k.split(".")[2] for k in sd if k.startswith("transformer.resblocks.")})
    for i in range(n_layers):
        o, h = f"transformer.resblocks.{i}.", f"text_model.encoder.layers.{i}."
        w = sd[o + "attn.in_proj_weight"]
        b = sd[o + "attn.in_proj_bias"]
        d = w.shape[1]
        for j, name in enumerate(("q_proj", "k_proj", "v_proj")):
            hf[h + f"self_attn.{name}.weight"] = w[j * d:(j + 1) * d].clone()
            hf[h + f"self_attn.{name}.bias"] = b[j * d:(j + 1) * d].clone()
        hf[h + "self_attn.out_proj.weight"] = sd[o + "attn.out_proj.weight"]
        hf[h + "self_attn.out_proj.bias"] = sd[o + "attn.out_proj.bias"]
        hf[h + "layer_norm1.weight"] = sd[o + "ln_1.weight"]
        hf[h + "layer_norm1.bias"] = sd[o + "ln_1.bias"]
        hf[h + "mlp.fc1.weight"] = sd[o + "mlp.c_fc.weight"]
        hf[h + "mlp.fc1.bias"] = sd[o + "mlp.c_fc.bias"]
        hf[h + "mlp.fc2.weight"] = sd[o + "mlp.c_proj.weight"]
        hf[h + "mlp.fc2.bias"] = sd[o + "mlp.c_proj.bias"]
        hf[h + "layer_norm2.weight"] = sd[o + "ln_2.weight"]
        hf[h + "layer_norm2.bias"] = sd[o + "ln_2.bias"]
    hf["text_model.final_layer_norm.weight"] = sd["ln_final.weight"]
    hf["text_model.final_layer_norm.bias"] = sd["ln_final.bias"]
    hf["text_projection.weight"] = sd["text_projection"].t().contiguous()
    return hf


def _ln(x, w, b, eps=1e-5):
    mean = x.mean(-1, keepdim=True)
    var = ((x - mean) ** 2).mean(-1, keepdim=True)
    return (x - mean) / torch.sqrt(var + eps) * w + b


def hf_text_forward(hf, ids, heads, projection=True):
    """Hugging Face CLIPTextModel(WithProjection) forward in float64 -> L2-normalised embeddings."""
    g = lambda k: hf[k].to(torch.float64)  # noqa: E731
    ids = torch.as_tensor(ids, dtype=torch.int64)
    bsz, n = ids.shape
    x = hf["text_model.embeddings.token_embedding.weight"][ids].to(torch.float64) + g("text_model.embeddings.position_embedding.weight")[:n]
    allowed = torch.tensor([[j <= i for j in range(n)] for i in range(n)])
    layer = 0
    while f"text_model.encoder.layers.{layer}.layer_norm1.weight" in hf:
        p = f"text_model.encoder.layers.{layer}."
        lin = lambda t, name: t @ g(p + name + ".weight").T + g(p + name + ".bias")  # noqa: E731
        residual = x
        h = _ln(x, g(p + "layer_norm1.weight"), g(p + "layer_norm1.bias"))
        hd = h.shape[-1] // heads
        split = lambda t: t.view(bsz, n, heads, hd).transpose(1, 2)  # noqa: E731
        q = split(lin(h, "self_attn.q_proj") * hd ** -0.5)
        k = split(lin(h, "self_attn.k_proj"))
        v = split(lin(h, "self_attn.v_proj"))
        scores = (q @ k.transpose(-1, -2)).masked_fill(~allowed, float("-inf"))
        a = torch.softmax(scores, dim=-1) @ v
        x = residual + lin(a.transpose(1, 2).reshape(bsz, n, -1), "self_attn.out_proj")
        residual = x
        h = lin(_ln(x, g(p + "layer_norm2.weight"), g(p + "layer_norm2.bias")), "mlp.fc1")
        h = h * torch.sigmoid(1.702 * h)  # quick_gelu
        x = residual + lin(h, "mlp.fc2")
        layer += 1
    x = _ln(x, g("text_model.final_layer_norm.weight"), g("text_model.final_layer_norm.bias"))
    pooled = x[torch.arange(bsz), ids.argmax(dim=-1)]
    out = pooled @ g("text_projection.weight").T if projection else pooled
    return out / out.norm(dim=-1, keepdim=True)


def write_safetensors_foreign(path, tensors, seed=0):
    """A safetensors file as other writers make it: keys shuffled, data in yet another order,
    header not padded, HF's {"format": "pt"} metadata."""
    tags = {np.dtype("float32"): "F32", np.dtype("float16"): "F16", np.dtype("int64"): "I64",
            np.dtype("uint16"): "BF16"}
    arrays = {k: (v.detach().cpu().numpy() if isinstance(v, torch.Tensor) else np.asarray(v)) for k, v in tensors.items()}
    rng = random.Random(seed)
    data_order = list(arrays)
    rng.shuffle(data_order)
    offsets, pos = {}, 0
    for k in data_order:
        nbytes = arrays[k].nbytes
        offsets[k] = (pos, pos + nbytes)
        pos += nbytes
    header_order = list(arrays)
    rng.shuffle(header_order)
    header = {k: {"dtype": tags[arrays[k].dtype], "shape": list(arrays[k].shape), "data_offsets": list(offsets[k])}
              for k in header_order}
    header["__metadata__"] = {"format": "pt"}
    raw = json.dumps(header).encode()
    if (8 + len(raw)) % 64 == 0:
        raw += b" "  # make sure the data does not start on a 64-byte boundary
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(raw)))
        f.write(raw)
        for k in data_order:
            f.write(np.ascontiguousarray(arrays[k]).astype(arrays[k].dtype.newbyteorder("<")).tobytes())


def random_init_(model, seed):
    """Every parameter its own values (float32 for speed; scales as pamor_train.randomize)."""
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for name, p in model.named_parameters():
            noise = torch.randn(p.shape, generator=gen)
            if ".ln_" in name or name.startswith("ln_"):
                p.copy_(1.0 + 0.1 * noise if name.endswith("weight") else 0.1 * noise)
            elif name.endswith("bias"):
                p.copy_(0.1 * noise)
            elif name.endswith("weight") and p.dim() == 2 and "embedding" not in name:
                p.copy_(noise / math.sqrt(p.shape[1]))
            elif name == "text_projection":
                p.copy_(noise / math.sqrt(p.shape[0]))
            else:
                p.copy_(0.5 * noise)
    return model


class _Scripted(nn.Module):
    """Holds a state dict under its dotted names (floats as parameters, integers as buffers), as
    OpenAI's TorchScript CLIP archive does; tracing keeps every one of them."""

    def __init__(self, state):
        super().__init__()
        for name, value in state.items():
            *path, leaf = name.split(".")
            mod = self
            for part in path:
                if not hasattr(mod, part):
                    mod.add_module(part, nn.Module())
                mod = getattr(mod, part)
            if value.is_floating_point():
                mod.register_parameter(leaf, nn.Parameter(value.clone(), requires_grad=False))
            else:
                mod.register_buffer(leaf, value.clone())

    def forward(self, x):
        return x * self.logit_scale


def fake_visual():
    g = torch.Generator().manual_seed(3)
    return {"visual.class_embedding": torch.randn(768, generator=g), "visual.proj": torch.randn(768, 512, generator=g),
            "visual.transformer.resblocks.0.ln_1.weight": torch.randn(768, generator=g),
            "logit_scale": torch.tensor(4.6052)}


def fake_vision_hf():
    g = torch.Generator().manual_seed(4)
    return {"vision_model.embeddings.class_embedding": torch.randn(768, generator=g),
            "vision_model.encoder.layers.0.self_attn.q_proj.weight": torch.randn(768, 768, generator=g),
            "visual_projection.weight": torch.randn(512, 768, generator=g),
            "logit_scale": torch.tensor(2.6592),
            "text_model.embeddings.position_ids": torch.arange(77).unsqueeze(0)}


class ConvertClipTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        torch.set_num_threads(1)
        cls.tmp = tempfile.TemporaryDirectory()
        cls.cfg = C.TextEncoderConfig(width=WIDTH, heads=HEADS, layers=LAYERS, context=CONTEXT, vocab=VOCAB, embed_dim=EMBED)
        model = random_init_(TextEncoder(cls.cfg), 2026).eval()
        cls.sd = OrderedDict((k, v.detach().clone()) for k, v in model.state_dict().items())
        cls.ids = torch.from_numpy(default_tokenizer().tokenize(PROMPTS, context=CONTEXT))
        cls.hf = openai_to_hf(cls.sd)
        cls.ref = hf_text_forward(cls.hf, cls.ids, HEADS)  # float64, independent
        with torch.no_grad():
            cls.ours = model(cls.ids).double()  # the project's encoder on the original weights
        cls.loaded = model  # reused as the target of every converted file

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def embed_file(self, path, model=None):
        tensors, meta = export._load_component(path, "text_encoder")
        self.assertEqual(C.from_json(C.TextEncoderConfig, meta["config"]), self.cfg)
        model = model or self.loaded
        export._fill(model, tensors, path)
        with torch.no_grad():
            return model(self.ids).double(), tensors, meta

    def assert_same_tensors(self, tensors, want):
        self.assertEqual(set(tensors), set(want))
        for k, v in want.items():
            self.assertEqual(tensors[k].dtype, np.float32, k)
            self.assertTrue(torch.equal(torch.from_numpy(tensors[k]), v), k)

    def assert_embeddings(self, got, want, tol=1e-5):
        err = float((got - want).abs().max())
        self.assertLess(err, tol, f"max |diff| {err:.3g}")

    def test_0_independent_reference_matches_project_encoder(self):
        # Pins the test's HF mapping + forward to the project's encoder on the original weights.
        self.assert_embeddings(self.ours, self.ref)
        self.assertGreater(float((self.ref[0] - self.ref[1]).abs().max()), 0.05)  # prompts differ
        self.assertEqual(int(self.ids[4, -1]), 49407)
        self.assertEqual(len({tuple(r.tolist()) for r in self.ids}), len(PROMPTS))

    def test_openai_torchscript_fp16_archive(self):
        src = self.path("ViT-B-32.pt")
        state = OrderedDict((k, v.half()) for k, v in self.sd.items())  # OpenAI ships fp16
        rounded = OrderedDict((k, v.float()) for k, v in state.items())
        state.update((k, v.half()) for k, v in fake_visual().items())
        for k, v in (("input_resolution", 224), ("context_length", 77), ("vocab_size", 49408)):
            state[k] = torch.tensor(v)
        with torch.no_grad():
            traced = torch.jit.trace(_Scripted(state), torch.ones(2, dtype=torch.half))
        torch.jit.save(traced, src)
        del traced
        out_dir = self.path("jit_model")
        os.makedirs(out_dir)
        self.assertEqual(cc.convert(src, out_dir), self.cfg)  # an existing folder gets text_encoder.safetensors
        got, tensors, meta = self.embed_file(os.path.join(out_dir, "text_encoder.safetensors"))
        self.assert_same_tensors(tensors, rounded)
        self.assert_embeddings(got, hf_text_forward(openai_to_hf(rounded), self.ids, HEADS))
        self.assertTrue(meta["source"].startswith("clip-openai TorchScript archive ViT-B-32.pt sha256 "), meta["source"])

    def test_openai_plain_state_dict(self):
        src = self.path("clip_plain.pth")
        sd = OrderedDict(self.sd)
        sd.update(fake_visual())
        sd["input_resolution"] = torch.tensor(224)
        torch.save(sd, src)
        out = self.path("plain/text_encoder.safetensors")
        cfg = cc.convert(src, out)
        self.assertEqual(cfg, self.cfg)
        got, tensors, _ = self.embed_file(out)
        self.assert_same_tensors(tensors, self.sd)
        self.assert_embeddings(got, self.ref)

    def test_hf_clipmodel_safetensors_foreign_writer_and_load_model(self):
        folder = self.path("hf_clip")
        os.makedirs(folder)
        tensors = OrderedDict(self.hf)
        tensors.update(fake_vision_hf())
        write_safetensors_foreign(os.path.join(folder, "model.safetensors"), tensors, seed=1)
        with open(os.path.join(folder, "config.json"), "w") as f:
            json.dump({"architectures": ["CLIPModel"], "projection_dim": 512,
                       "text_config": {"hidden_act": "quick_gelu", "hidden_size": 512, "num_attention_heads": 8,
                                       "num_hidden_layers": 12, "layer_norm_eps": 1e-05,
                                       "max_position_embeddings": 77, "vocab_size": 49408}}, f)
        # Into a model folder: export a tiny model, swap its text encoder, load it with load_model.
        model_dir = self.path("tiny_with_clip")
        export.export_model(export.random_model("tiny", 1), model_dir, source="test")
        cfg = cc.convert(folder, model_dir)  # a folder in, a folder out
        self.assertEqual(cfg, self.cfg)
        bundle = export.load_model(model_dir)
        self.assertEqual(bundle["text_encoder"].cfg, self.cfg)
        with torch.no_grad():
            got = bundle["text_encoder"](self.ids).double()
        self.assert_embeddings(got, self.ref)
        converted = bundle["text_encoder"].state_dict()
        for k, v in self.sd.items():
            self.assertTrue(torch.equal(converted[k], v), k)

    def test_hf_without_projection(self):
        plain = OrderedDict((k, v) for k, v in self.hf.items() if k != "text_projection.weight")
        with self.assertRaisesRegex(cc.ConversionError, "no text_projection.*--identity-projection"):
            cc.convert_state_dict(plain)
        out, cfg, kind = cc.convert_state_dict(plain, identity_projection=True)
        self.assertEqual((cfg, kind), (self.cfg, "huggingface"))
        np.testing.assert_array_equal(out["text_projection"], np.eye(512, dtype=np.float32))
        self.loaded.load_state_dict({k: torch.from_numpy(v) for k, v in out.items()})
        with torch.no_grad():
            got = self.loaded(self.ids).double()
        self.assert_embeddings(got, hf_text_forward(plain, self.ids, HEADS, projection=False))
        with self.assertRaisesRegex(cc.ConversionError, "has a text_projection"):
            cc.convert_state_dict(self.hf, identity_projection=True)

    def test_read_safetensors_dtypes_and_ignored(self):
        path = self.path("small.safetensors")
        x = np.linspace(-3, 3, 12, dtype=np.float32).reshape(3, 4)
        bf = ((x.view(np.uint32) >> 16).astype(np.uint16))
        write_safetensors_foreign(path, {"a": x, "b": x.astype(np.float16), "c": bf, "visual.x": x}, seed=5)
        got = cc._read_safetensors(path, cc._keep_text)
        np.testing.assert_array_equal(got["a"], x)
        np.testing.assert_array_equal(got["b"], x.astype(np.float16))
        np.testing.assert_array_equal(got["c"], (bf.astype(np.uint32) << 16).view(np.float32))
        self.assertIsNone(got["visual.x"])

    def assert_error(self, tensors, pattern, **kw):
        with self.assertRaisesRegex(cc.ConversionError, pattern):
            cc.convert_state_dict(tensors, **kw)

    def test_errors_openai(self):
        sd = self.sd
        def without(name):
            return OrderedDict((k, v) for k, v in sd.items() if k != name)
        def replaced(name, value):
            d = OrderedDict(sd)
            d[name] = value
            return d
        self.assert_error(without("transformer.resblocks.5.mlp.c_fc.bias"),
                          r"layer 5 of 12 is incomplete: missing \['transformer.resblocks.5.mlp.c_fc.bias'\]")
        self.assert_error(without("ln_final.weight"), "missing tensor 'ln_final.weight'")
        self.assert_error(without("text_projection"), "no text_projection")
        self.assert_error(replaced("transformer.resblocks.3.attn.in_proj_weight", torch.zeros(1536, 500)),
                          r"'transformer.resblocks.3.attn.in_proj_weight' has shape \[1536, 500\], expected \[1536, 512\]")
        self.assert_error(replaced("positional_embedding", torch.zeros(77, 256)), r"positional_embedding.*\[77, 256\]")
        self.assert_error(replaced("text_projection", torch.zeros(512, 768)), "768 dims.*512")
        self.assert_error(replaced("token_embedding.weight", torch.zeros(1000, 512)), "vocabulary of 1000")
        bad = sd["transformer.resblocks.7.mlp.c_proj.weight"].clone()
        bad[3, 5] = float("nan")
        self.assert_error(replaced("transformer.resblocks.7.mlp.c_proj.weight", bad),
                          "'transformer.resblocks.7.mlp.c_proj.weight' has 1 non-finite")
        big = sd["ln_final.bias"].double().clone()
        big[0] = 1e300
        self.assert_error(replaced("ln_final.bias", big), "non-finite values.*after conversion to float32")
        self.assert_error(replaced("transformer.resblocks.2.attn.extra", torch.zeros(3)),
                          "unexpected tensor 'transformer.resblocks.2.attn.extra'")
        self.assert_error(replaced("text_encoder.something", torch.zeros(3)), "unexpected tensors.*text_encoder.something")
        self.assert_error({"foo.weight": torch.zeros(2)}, "no CLIP text tower found")
        self.assert_error(sd, "not divisible by 7 heads", heads=7)
        out, cfg, kind = cc.convert_state_dict(sd, heads=16)  # an explicit head count is honoured
        self.assertEqual((cfg.heads, kind), (16, "openai"))
        int_emb = replaced("token_embedding.weight", torch.zeros(49408, 512, dtype=torch.int32))
        self.assert_error(int_emb, "dtype int32")

    def test_errors_hf(self):
        hf = self.hf
        def without(name):
            return OrderedDict((k, v) for k, v in hf.items() if k != name)
        def replaced(name, value):
            d = OrderedDict(hf)
            d[name] = value
            return d
        self.assert_error(without("text_model.encoder.layers.4.self_attn.k_proj.bias"),
                          r"missing tensors \['text_model.encoder.layers.4.self_attn.k_proj.bias'\]")
        self.assert_error(without("text_model.encoder.layers.9.mlp.fc2.weight"), "layer 9 of 12 is incomplete")
        self.assert_error(without("text_model.final_layer_norm.bias"), "missing tensor 'text_model.final_layer_norm.bias'")
        self.assert_error(replaced("text_model.encoder.layers.0.self_attn.v_proj.weight", torch.zeros(512, 256)),
                          r"\{q,k,v\}_proj.weight have shapes")
        self.assert_error(replaced("text_projection.weight", torch.zeros(512, 256)),
                          r"'text_projection.weight \(transposed\)' has shape \[256, 512\]")
        self.assert_error(replaced("text_model.encoder.layers.1.mlp.fc1.weight", torch.zeros(2048, 511)),
                          r"'text_model.encoder.layers.1.mlp.fc1.weight' has shape \[2048, 511\]")
        bad = hf["text_model.embeddings.token_embedding.weight"].clone()
        bad[49407, 0] = float("inf")
        self.assert_error(replaced("text_model.embeddings.token_embedding.weight", bad),
                          "'text_model.embeddings.token_embedding.weight' has 1 non-finite")
        self.assert_error(replaced("text_model.encoder.layers.0.self_attn.rotary.weight", torch.zeros(3)),
                          "unexpected tensors in a Hugging Face")
        gelu = {"text_config": {"hidden_act": "gelu", "num_attention_heads": 8}}
        self.assert_error(hf, "hidden_act 'gelu'", hf_config=gelu)
        self.assert_error(hf, "num_hidden_layers 24",
                          hf_config={"text_config": {"hidden_act": "quick_gelu", "num_hidden_layers": 24}})
        self.assert_error(hf, "projection_dim 768 but the tensors give 512",
                          hf_config={"projection_dim": 768, "text_config": {"hidden_act": "quick_gelu"}})
        self.assert_error(hf, "layer_norm_eps 1e-06", hf_config={"hidden_act": "quick_gelu", "layer_norm_eps": 1e-6})
        self.assert_error(hf, "--heads 4 but config.json says num_attention_heads 8", heads=4,
                          hf_config={"num_attention_heads": 8, "hidden_act": "quick_gelu"})


class ConvertClipCliTest(unittest.TestCase):
    """The command line on a small tower of the same architecture (width 64 -> 1 head of 64)."""

    def test_cli_hf_bin_with_check_and_error_exit(self):
        torch.set_num_threads(1)
        cfg = C.TextEncoderConfig(width=64, heads=1, layers=2)
        sd = OrderedDict((k, v.detach().clone()) for k, v in random_init_(TextEncoder(cfg), 9).state_dict().items())
        hf = openai_to_hf(sd)
        hf.update(fake_vision_hf())
        with tempfile.TemporaryDirectory() as tmp:
            src = os.path.join(tmp, "pytorch_model.bin")
            torch.save(hf, src)
            out = os.path.join(tmp, "model", "text_encoder.safetensors")
            env = dict(os.environ, PYTHONPATH=TRAINING, OMP_NUM_THREADS="1")
            r = subprocess.run([sys.executable, "-m", "pamor_train.convert_clip", "--in", src, "--out", out],
                               cwd=TRAINING, env=env, capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("width 64, heads 1, layers 2, context 77, vocab 49408, embed 512", r.stdout)
            self.assertIn("check: reloaded with the project's loader", r.stdout)
            model = cc.load_text_encoder(out)
            self.assertEqual(model.cfg, cfg)
            ids = torch.from_numpy(default_tokenizer().tokenize(PROMPTS, context=77))
            with torch.no_grad():
                got = model(ids).double()
            want = hf_text_forward(hf, ids, heads=1)
            self.assertLess(float((got - want).abs().max()), 1e-5)

            bad = os.path.join(tmp, "not_clip.safetensors")
            write_safetensors_foreign(bad, {"foo": np.zeros(3, dtype=np.float32)})
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                rc = cc.main(["--in", bad, "--out", os.path.join(tmp, "never.safetensors")])
            self.assertEqual(rc, 2)
            self.assertIn("no CLIP text tower found", err.getvalue())
            self.assertFalse(os.path.exists(os.path.join(tmp, "never.safetensors")))


if __name__ == "__main__":
    unittest.main()
