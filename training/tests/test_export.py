"""Model folder export -> load round trip, metadata, manifest, and clear errors."""
import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
import torch

from pamor_train import safetensors_io as st
from pamor_train.diffusion import cosine_alphas_cumprod
from pamor_train.export import export_model, load_model, random_model
from pamor_train.kinematics import JOINT_ORDER

TRAINING = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class ExportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = os.path.join(cls.tmp.name, "model")
        cls.bundle = random_model("tiny", 3)
        cls.manifest = export_model(cls.bundle, cls.dir, source="test")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_files_and_manifest(self):
        self.assertEqual(sorted(os.listdir(self.dir)), sorted([
            "manifest.json", "mvae.safetensors", "text_encoder.safetensors",
            "prior_text.safetensors", "prior_valence.safetensors", "prior_arousal.safetensors",
            "clip_bpe_merges.txt", "LICENSE-CLIP"]))
        m = json.loads(Path(self.dir, "manifest.json").read_text())
        self.assertEqual((m["format"], m["format_version"], m["fps"]), ("pamor", 1, 20))
        self.assertEqual(m["joint_order"], list(JOINT_ORDER))
        self.assertEqual(m["diffusion"]["timesteps"], list(range(0, 100, 11)))
        # The tokenizer's merges travel with the model, byte for byte, under its digest.
        self.assertEqual(m["tokenizer"]["merges"], "clip_bpe_merges.txt")
        self.assertEqual(Path(self.dir, "clip_bpe_merges.txt").read_bytes(),
                         Path(__file__).parents[2].joinpath("assets", "text", "clip_bpe_merges.txt").read_bytes())
        self.assertIn("clip_bpe_merges.txt", m["sha256"])
        self.assertEqual(m["components"]["priors"], {"text": "prior_text.safetensors",
                                                     "valence": "prior_valence.safetensors",
                                                     "arousal": "prior_arousal.safetensors"})

    def test_metadata_and_extra_tensors(self):
        tensors, meta = st.load(os.path.join(self.dir, "mvae.safetensors"))
        self.assertEqual(meta["format"], "pamor")
        self.assertEqual(meta["format_version"], "1")
        self.assertEqual(meta["component"], "mvae")
        self.assertEqual(meta["fps"], "20")
        self.assertEqual(meta["joint_order"].split(","), list(JOINT_ORDER))
        self.assertEqual(json.loads(meta["config"])["d_model"], 64)
        for name, shape in (("norm.mean", (69,)), ("norm.std", (69,)), ("latent_scale", (1,)),
                            ("va.mean", (5,)), ("va.std", (5,)), ("va.q_v", (2,)), ("va.q_a", (2,))):
            self.assertEqual(tensors[name].shape, shape, name)
            self.assertEqual(tensors[name].dtype, np.float32, name)
        self.assertTrue((tensors["norm.std"] >= 1e-3).all())
        for cond in ("text", "valence", "arousal"):
            t, meta = st.load(os.path.join(self.dir, f"prior_{cond}.safetensors"))
            self.assertEqual(meta["component"], "prior")
            self.assertEqual(json.loads(meta["config"])["condition"], cond)
            self.assertEqual(t["diffusion.alphas_cumprod"].dtype, np.float64)
            self.assertTrue(np.array_equal(t["diffusion.alphas_cumprod"], cosine_alphas_cumprod()))
            self.assertEqual(t["cond_in.weight"].shape, (64, 512 if cond == "text" else 1))
        _, meta = st.load(os.path.join(self.dir, "text_encoder.safetensors"))
        self.assertEqual(json.loads(meta["config"]), {"width": 64, "heads": 4, "layers": 2, "context": 77,
                                                      "vocab": 49408, "embed_dim": 512, "embedding_rows": 0})

    def test_round_trip(self):
        loaded = load_model(self.dir)
        pairs = [(self.bundle["mvae"], loaded["mvae"]), (self.bundle["text_encoder"], loaded["text_encoder"])]
        pairs += [(self.bundle["priors"][c], loaded["priors"][c]) for c in ("text", "valence", "arousal")]
        for a, b in pairs:
            sa, sb = a.state_dict(), b.state_dict()
            self.assertEqual(list(sa), list(sb))
            for k in sa:
                self.assertTrue(torch.equal(sa[k], sb[k]), k)
        self.assertEqual(loaded["config"].diffusion.guidance, (5.0, 2.0, 2.0))

    def test_guidance_variants_in_the_manifest(self):
        import copy
        import dataclasses
        import shutil
        # Written always (defaults here), read back; absent (older folders): the defaults.
        m = json.loads(Path(self.dir, "manifest.json").read_text())
        self.assertEqual(m["diffusion"]["guidance"], {"text": 5.0, "valence": 2.0, "arousal": 2.0,
                                                      "affect_steps": 10, "rescale": 0.0})
        d = self.bundle["config"].diffusion
        self.assertEqual((load_model(self.dir)["config"].diffusion.affect_steps, d.affect_steps, d.rescale), (10, 10, 0.0))
        folder = os.path.join(self.tmp.name, "variants")
        bundle = copy.copy(self.bundle)
        bundle["config"] = dataclasses.replace(self.bundle["config"],
                                               diffusion=dataclasses.replace(d, affect_steps=4, rescale=0.7))
        export_model(bundle, folder)
        loaded = load_model(folder)["config"].diffusion
        self.assertEqual((loaded.affect_steps, loaded.rescale, loaded.guidance), (4, 0.7, (5.0, 2.0, 2.0)))
        path = os.path.join(folder, "manifest.json")
        m = json.loads(Path(path).read_text())
        for key in ("affect_steps", "rescale"):
            m["diffusion"]["guidance"].pop(key)
        Path(path).write_text(json.dumps(m))
        loaded = load_model(folder)["config"].diffusion
        self.assertEqual((loaded.affect_steps, loaded.rescale), (10, 0.0))
        for key, value in (("affect_steps", 0), ("affect_steps", 11), ("affect_steps", 2.5), ("affect_steps", "3"),
                           ("rescale", -0.1), ("rescale", 1.5), ("rescale", True)):
            bad = copy.deepcopy(m)
            bad["diffusion"]["guidance"][key] = value
            Path(path).write_text(json.dumps(bad))
            with self.assertRaisesRegex(ValueError, f"manifest.json: diffusion.guidance.{key} must be"):
                load_model(folder)
        shutil.rmtree(folder)

    def test_config_json_round_trip(self):
        from pamor_train import config as C
        cfg = C.DiffusionConfig(affect_steps=3, rescale=0.25)
        self.assertEqual(C.from_json(C.DiffusionConfig, C.to_json(cfg)), cfg)
        # A config written before the variants existed reads with the defaults.
        old = {k: v for k, v in json.loads(C.to_json(C.DiffusionConfig())).items() if k not in ("affect_steps", "rescale")}
        self.assertEqual(C.from_json(C.DiffusionConfig, json.dumps(old)), C.DiffusionConfig())

    def test_errors_name_the_file(self):
        bad = os.path.join(self.tmp.name, "bad")
        export_model(self.bundle, bad)
        path = os.path.join(bad, "prior_valence.safetensors")
        t, meta = st.load(path)
        st.save(path, t, dict(meta, component="mvae"))
        with self.assertRaisesRegex(ValueError, "prior_valence.safetensors.*component"):
            load_model(bad)
        t.pop("latent_out.bias")
        st.save(path, t, meta)
        with self.assertRaisesRegex(ValueError, "prior_valence.safetensors.*missing.*latent_out.bias"):
            load_model(bad)
        with self.assertRaisesRegex(ValueError, "manifest.json"):
            load_model(os.path.join(self.tmp.name, "nowhere"))

    def test_command_line(self):
        out = os.path.join(self.tmp.name, "cli")
        r = subprocess.run([sys.executable, "-m", "pamor_train.export", "--preset", "tiny", "--random-seed", "3",
                            "--out", out], cwd=TRAINING, capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        # Same seed, same bytes as the in-process export.
        for name in ("mvae.safetensors", "prior_text.safetensors"):
            self.assertEqual(Path(out, name).read_bytes(), Path(self.dir, name).read_bytes())


if __name__ == "__main__":
    unittest.main()
