"""The training configs (training/configs/*.json) name a preset and set training hyper-parameters
only: the network sizes have one Python source, the presets of pamor_train/config.py (which
tests/model/check_presets.py compares with the C++ build's)."""
import glob
import json
import os
import unittest

from pamor_train import config as C

CONFIGS = sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs", "*.json")))


class TrainingConfigs(unittest.TestCase):
    def test_every_config_names_a_preset_and_no_sizes(self):
        self.assertGreater(len(CONFIGS), 0)
        for path in CONFIGS:
            with open(path, encoding="utf-8") as f:
                tc = json.load(f)
            cfg = C.training_preset(tc, path)
            self.assertEqual(cfg.preset, tc["preset"], path)

    def test_sizes_in_a_training_config_are_refused(self):
        with self.assertRaisesRegex(ValueError, r"x.json: network sizes come from the preset.*'mvae.d_model'"):
            C.training_preset({"preset": "small", "mvae": {"steps": 10, "d_model": 512}}, "x.json")
        with self.assertRaisesRegex(ValueError, r"'layers'"):
            C.training_preset({"preset": "small", "layers": 3}, "x.json")
        with self.assertRaisesRegex(ValueError, r"'preset' must be one of"):
            C.training_preset({"preset": "huge"}, "x.json")
        with self.assertRaisesRegex(ValueError, r"'preset' must be one of"):
            C.training_preset({}, "x.json")

    def test_every_preset_builds(self):
        for name in C.PRESETS:
            self.assertEqual(C.preset(name).preset, name)
        with self.assertRaisesRegex(ValueError, "unknown preset 'huge'"):
            C.preset("huge")


if __name__ == "__main__":
    unittest.main()
