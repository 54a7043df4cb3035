"""The G1 text-motion evaluator (pamor_train/evaluator.py): its contrastive loss worked by hand,
the compact prompt vocabulary, the interleaved window draws, the self-verifying folder (changed
bytes, changed outputs and wrong files refused), and the shipped weights/evaluator-small."""
import json
import math
import os
import shutil
import tempfile
import unittest

import numpy as np
import torch

from pamor_train import config as C
from pamor_train import evaluator as E
from pamor_train.randomize import randomize_

SHIPPED = os.path.join(os.path.dirname(__file__), "..", "..", "weights", "evaluator-small")


def small_evaluator(seed: int = 3) -> E.Evaluator:
    cfg = E.EvaluatorConfig(window=6, width=16, heads=2, ff=32, motion_layers=1, text_layers=1, embed=8,
                            classes=3, token_rows=4, dropout=0.0)
    ev = randomize_(E.Evaluator(cfg), seed)
    tok = ev.text.tokenizer
    ids = sorted({i for p in ("walk forward", "wave") for i in tok.encode(p)})[:3]
    ev.text.token_ids.copy_(torch.as_tensor(ids))
    g = torch.Generator().manual_seed(seed)
    ev.motion.mean.copy_(torch.randn(C.NUM_FEATURES, generator=g))
    ev.motion.std.copy_(0.5 + torch.rand(C.NUM_FEATURES, generator=g))
    return ev.eval()


class ContrastiveLossTest(unittest.TestCase):
    def test_by_hand_with_a_same_class_pair_removed(self):
        # motions m0 = m1 = e1, m2 = e2; texts t0 = e1, t1 = e2, t2 = e2; classes 0, 0, 1; scale 1.
        # logits m @ t.T = [[1,0,0],[1,0,0],[0,1,1]]; (0,1) and (1,0) are the same class: removed.
        # rows:    r0 = [1, -, 0] -> CE -log(e/(e+1));  r1 = [-, 0, 0] -> -log(1/2);
        #          r2 = [0, 1, 1] -> -log(e/(1+2e))
        # columns: c0 = [1, -, 0] -> -log(e/(e+1));  c1 = [-, 0, 1] -> -log(1/(1+e));
        #          c2 = [0, 0, 1] -> -log(e/(2+e))
        e1, e2 = torch.tensor([1.0, 0.0]), torch.tensor([0.0, 1.0])
        m, t = torch.stack([e1, e1, e2]), torch.stack([e1, e2, e2])
        cls = torch.tensor([0, 0, 1])
        E_ = math.e
        rows = -math.log(E_ / (E_ + 1)) - math.log(0.5) - math.log(E_ / (1 + 2 * E_))
        cols = -math.log(E_ / (E_ + 1)) - math.log(1 / (1 + E_)) - math.log(E_ / (2 + E_))
        want = 0.5 * (rows / 3 + cols / 3)
        got = E.contrastive_loss(m, t, cls, torch.tensor(1.0)).item()
        self.assertAlmostEqual(got, want, places=6)

    def test_distinct_classes_give_plain_infonce(self):
        g = torch.Generator().manual_seed(1)
        m = torch.nn.functional.normalize(torch.randn(5, 4, generator=g), dim=-1)
        t = torch.nn.functional.normalize(torch.randn(5, 4, generator=g), dim=-1)
        logits = 7.0 * m @ t.T
        target = torch.arange(5)
        want = 0.5 * (torch.nn.functional.cross_entropy(logits, target) + torch.nn.functional.cross_entropy(logits.T, target))
        self.assertAlmostEqual(E.contrastive_loss(m, t, torch.arange(5), torch.tensor(7.0)).item(), want.item(), places=6)


class PromptVocabularyTest(unittest.TestCase):
    def test_known_tokens_get_their_rows_and_unknown_share_row_zero(self):
        ev = small_evaluator()
        ids = ev.text.token_ids.tolist()
        tok = ev.text.tokenizer
        rows = ev.text.rows("walk forward")
        for token, row in zip(tok.encode("walk forward"), rows):
            self.assertEqual(row, ids.index(token) + 1 if token in ids else 0)
        self.assertEqual(ev.text.rows("zebra"), [0] * len(tok.encode("zebra")))
        self.assertEqual(E.PromptEncoder.rows(ev.text, "wave wave wave " * 10)[: ev.cfg.context],
                         ev.text.rows("wave wave wave " * 10))
        self.assertLessEqual(len(ev.text.rows("wave " * 40)), ev.cfg.context)

    def test_embeddings_are_unit_vectors(self):
        ev = small_evaluator()
        t = ev.embed_text(["walk forward", "wave", "zebra"])
        x = np.random.default_rng(0).normal(size=(3, ev.cfg.window, C.NUM_FEATURES))
        m = ev.embed_motion(x)
        np.testing.assert_allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-6)
        np.testing.assert_allclose(np.linalg.norm(m, axis=1), 1.0, atol=1e-6)


class WindowsTest(unittest.TestCase):
    def test_draws_interleave_one_window_per_class(self):
        feats = [np.full((10, C.NUM_FEATURES), 10.0 * k + np.arange(10)[:, None]) for k in range(5)]
        seg = E.Segments(feats, np.array([2, 0, 2, 1, 0]), [["a"], ["b"], ["c"]], ["a", "b", "c"])
        x, y = E.draw_windows(seg, 4, 6, np.random.default_rng(1))
        self.assertEqual(x.shape, (12, 6, C.NUM_FEATURES))
        self.assertEqual(y.tolist(), [0, 1, 2] * 4)
        for win, c in zip(x, y):
            k = int(win[0, 0] // 10)
            self.assertEqual(seg.action[k], c)            # a crop of a segment of its class
            np.testing.assert_array_equal(win[:, 0], win[0, 0] + np.arange(6))  # consecutive frames


class FolderTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.ev = small_evaluator()
        E.save(self.ev, self.dir, {"note": "test"})

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_round_trip_gives_the_same_embeddings(self):
        back = E.load(self.dir)
        x = np.random.default_rng(2).normal(size=(2, 6, C.NUM_FEATURES))
        np.testing.assert_array_equal(back.embed_motion(x), self.ev.embed_motion(x))
        np.testing.assert_array_equal(back.embed_text(["wave"]), self.ev.embed_text(["wave"]))

    def test_a_changed_byte_is_refused(self):
        path = os.path.join(self.dir, E.WEIGHTS)
        with open(path, "rb") as f:
            data = bytearray(f.read())
        data[-5] ^= 0x40
        with open(path, "wb") as f:
            f.write(bytes(data))
        with self.assertRaisesRegex(ValueError, "SHA-256"):
            E.load(self.dir)

    def test_outputs_that_differ_from_the_self_check_are_refused(self):
        mpath = os.path.join(self.dir, "manifest.json")
        with open(mpath) as f:
            m = json.load(f)
        m["selfcheck"]["text"][0][0] += 1e-3
        with open(mpath, "w") as f:
            json.dump(m, f)
        with self.assertRaisesRegex(ValueError, "self-check"):
            E.load(self.dir)

    def test_wrong_files_are_refused(self):
        with self.assertRaisesRegex(ValueError, "manifest"):
            E.load(os.path.join(self.dir, "missing"))
        mpath = os.path.join(self.dir, "manifest.json")
        with open(mpath) as f:
            m = json.load(f)
        m["format"] = "pamor-model"
        with open(mpath, "w") as f:
            json.dump(m, f)
        with self.assertRaisesRegex(ValueError, "format"):
            E.load(self.dir)


class ShippedEvaluatorTest(unittest.TestCase):
    def test_loads_and_verifies_itself(self):
        ev = E.load(SHIPPED)
        with open(os.path.join(SHIPPED, "manifest.json")) as f:
            m = json.load(f)
        self.assertEqual(ev.cfg.classes, 18)
        # Its recorded sanity on real held-out motion meets the bar the docs state.
        self.assertGreaterEqual(m["held_out_sanity"]["accuracy"], 0.8)
        self.assertGreater(m["held_out_sanity"]["r1"], 3 / 18)
        # Paraphrases of one action sit nearer each other than different actions do.
        t = ev.embed_text(["wave right hand", "wave with the right hand", "walk forward"])
        self.assertGreater(t[0] @ t[1], t[0] @ t[2])


if __name__ == "__main__":
    unittest.main()
