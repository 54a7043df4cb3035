"""The torch modules against an independent numpy implementation of the conventions.

The numpy code below is written from the brief's text (token layout, pre/post-norm, GELU erf,
QuickGELU, causal mask, EOT pick), reading weights by their state-dict names; the C++ core
implements the same math, so this pins down what the names and shapes mean.
"""
import math
import unittest

import numpy as np
import torch

from pamor_train import config as C
from pamor_train.mvae import MotionVAE
from pamor_train.prior import LatentPrior, timestep_embedding
from pamor_train.randomize import randomize_
from pamor_train.text_encoder import TextEncoder

erf = np.vectorize(math.erf)


def layer_norm(x, w, b):
    mu = x.mean(-1, keepdims=True)
    var = ((x - mu) ** 2).mean(-1, keepdims=True)
    return (x - mu) / np.sqrt(var + 1e-5) * w + b


def attention(x, sd, p, heads, mask=None):
    d = x.shape[-1]
    qkv = x @ sd[p + "in_proj_weight"].T + sd[p + "in_proj_bias"]
    q, k, v = qkv[:, :d], qkv[:, d:2 * d], qkv[:, 2 * d:]
    dh = d // heads
    out = np.zeros_like(x)
    for h in range(heads):
        s = slice(h * dh, (h + 1) * dh)
        logits = q[:, s] @ k[:, s].T / math.sqrt(dh)
        if mask is not None:
            logits = logits + mask
        a = np.exp(logits - logits.max(-1, keepdims=True))
        out[:, s] = (a / a.sum(-1, keepdims=True)) @ v[:, s]
    return out @ sd[p + "out_proj.weight"].T + sd[p + "out_proj.bias"]


def torch_layer(x, sd, p, heads, norm_first):
    """nn.TransformerEncoderLayer, GELU (erf), on one sequence [n, d]."""
    lin = lambda y, n: y @ sd[p + n + ".weight"].T + sd[p + n + ".bias"]
    ff = lambda y: lin(0.5 * (z := lin(y, "linear1")) * (1 + erf(z / math.sqrt(2))), "linear2")
    ln = lambda y, n: layer_norm(y, sd[p + n + ".weight"], sd[p + n + ".bias"])
    if norm_first:
        x = x + attention(ln(x, "norm1"), sd, p + "self_attn.", heads)
        return x + ff(ln(x, "norm2"))
    x = ln(x + attention(x, sd, p + "self_attn.", heads), "norm1")
    return ln(x + ff(x), "norm2")


def state(module):
    return {k: v.detach().double().numpy() for k, v in module.state_dict().items()}


CFG = C.preset("tiny")


class ModelsTest(unittest.TestCase):
    def test_mvae_encoder_and_decoder(self):
        m = randomize_(MotionVAE(CFG.mvae), 11).double().eval()
        sd = state(m)
        x = np.random.default_rng(1).standard_normal((10, 69))
        with torch.no_grad():
            mu, logvar = m.encoder(torch.from_numpy(x)[None])
        e = "encoder."
        tok = np.concatenate([sd[e + "mu_token"][None], sd[e + "logvar_token"][None],
                              x @ sd[e + "frame_in.weight"].T + sd[e + "frame_in.bias"]]) + sd[e + "pos"]
        for i in range(CFG.mvae.layers):
            tok = torch_layer(tok, sd, f"{e}layers.{i}.", CFG.mvae.heads, norm_first=False)
        self.assertTrue(np.allclose(mu[0].numpy(), tok[0] @ sd[e + "mu_out.weight"].T + sd[e + "mu_out.bias"], atol=1e-10))
        self.assertTrue(np.allclose(logvar[0].numpy(), tok[1] @ sd[e + "logvar_out.weight"].T + sd[e + "logvar_out.bias"], atol=1e-10))

        z = np.random.default_rng(2).standard_normal(128)
        with torch.no_grad():
            y = m.decoder(torch.from_numpy(z)[None], torch.from_numpy(x[:2])[None])[0].numpy()
        d = "decoder."
        hist = x[:2] @ sd[d + "history_in.weight"].T + sd[d + "history_in.bias"]  # one Linear for both
        tok = np.concatenate([(z @ sd[d + "latent_in.weight"].T + sd[d + "latent_in.bias"])[None], hist,
                              sd[d + "queries"]]) + sd[d + "pos"]
        for i in range(CFG.mvae.layers):
            tok = torch_layer(tok, sd, f"{d}layers.{i}.", CFG.mvae.heads, norm_first=False)
        want = tok[3:] @ sd[d + "frame_out.weight"].T + sd[d + "frame_out.bias"]
        self.assertEqual(y.shape, (8, 69))
        self.assertTrue(np.allclose(y, want, atol=1e-10))

    def test_prior(self):
        for cond_name, cdim in (("text", 512), ("valence", 1)):
            p = randomize_(LatentPrior(CFG.prior_config(cond_name)), 12).double().eval()
            sd = state(p)
            rng = np.random.default_rng(3)
            c, h, zt = rng.standard_normal(cdim), rng.standard_normal((2, 69)), rng.standard_normal(128)
            step = 77
            with torch.no_grad():
                out = p(torch.from_numpy(np.stack([c, c])), torch.tensor([step, step]),
                        torch.from_numpy(np.stack([h, h])), torch.from_numpy(np.stack([zt, zt])),
                        uncond=torch.tensor([False, True])).numpy()
            d = CFG.prior.d_model
            half = d // 2
            freqs = np.exp(-math.log(10000.0) * np.arange(half) / half)
            emb = np.concatenate([np.cos(step * freqs), np.sin(step * freqs)])
            lin = lambda y, n: y @ sd[n + ".weight"].T + sd[n + ".bias"]
            silu = lambda y: y / (1 + np.exp(-y))
            t_tok = lin(silu(lin(emb, "time_in")), "time_out")
            for row, c_tok in enumerate((lin(c, "cond_in"), sd["null_token"])):
                tok = np.stack([c_tok, t_tok, lin(h[0], "history_in"), lin(h[1], "history_in"), lin(zt, "latent_in")])
                tok = tok + sd["pos"]
                for i in range(CFG.prior.layers):
                    tok = torch_layer(tok, sd, f"layers.{i}.", CFG.prior.heads, norm_first=True)
                tok = layer_norm(tok, sd["final_norm.weight"], sd["final_norm.bias"])
                self.assertTrue(np.allclose(out[row], lin(tok[4], "latent_out"), atol=1e-10), (cond_name, row))

    def test_timestep_embedding_by_hand(self):
        e = timestep_embedding(torch.tensor([0, 1]), 8).numpy()
        # t = 0: cos = 1, sin = 0. t = 1: freq_i = 10000^(-i/4) = 1, 0.1, 0.01, 0.001.
        self.assertEqual(e[0].tolist(), [1, 1, 1, 1, 0, 0, 0, 0])
        self.assertTrue(np.allclose(e[1], np.cos([1, .1, .01, .001]).tolist() + np.sin([1, .1, .01, .001]).tolist(), atol=1e-15))

    def test_text_encoder(self):
        te = randomize_(TextEncoder(CFG.text_encoder), 13).double().eval()
        sd = state(te)
        ids = np.zeros(CFG.text_encoder.context, dtype=np.int64)
        ids[:6] = [49406, 320, 1125, 539, 2368, 49407]
        with torch.no_grad():
            y = te(torch.from_numpy(ids)[None])[0].numpy()
        n = len(ids)
        x = sd["token_embedding.weight"][ids] + sd["positional_embedding"][:n]
        mask = np.triu(np.full((n, n), -np.inf), 1)
        for i in range(CFG.text_encoder.layers):
            p = f"transformer.resblocks.{i}."
            ln = lambda v, nm: layer_norm(v, sd[p + nm + ".weight"], sd[p + nm + ".bias"])
            lin = lambda v, nm: v @ sd[p + nm + ".weight"].T + sd[p + nm + ".bias"]
            x = x + attention(ln(x, "ln_1"), sd, p + "attn.", CFG.text_encoder.heads, mask)
            hdn = lin(ln(x, "ln_2"), "mlp.c_fc")
            x = x + lin(hdn / (1 + np.exp(-1.702 * hdn)), "mlp.c_proj")  # QuickGELU
        x = layer_norm(x, sd["ln_final.weight"], sd["ln_final.bias"])
        f = x[5] @ sd["text_projection"]  # the EOT token, the highest id
        self.assertTrue(np.allclose(y, f / np.linalg.norm(f), atol=1e-10))
        # Causal: tokens after EOT (padding) do not change the embedding.
        ids2 = ids.copy()
        ids2[10:] = 4000
        with torch.no_grad():
            y2 = te(torch.from_numpy(ids2)[None])[0].numpy()
        self.assertTrue(np.allclose(y, y2, atol=1e-12))

    def test_compact_vocabulary_keeps_known_texts_and_shares_one_row_for_the_rest(self):
        from pamor_train.text_encoder import TextEncoder, compact_vocabulary
        from pamor_train.tokenizer import default_tokenizer
        torch.manual_seed(0)
        enc = TextEncoder(C.preset("tiny").text_encoder).eval()
        tok = default_tokenizer()
        known, unknown = "wave right hand", "wave left foot"
        small = compact_vocabulary(enc, tok.encode(known)).eval()
        self.assertEqual(small.token_embedding.weight.shape[0], len(set(tok.encode(known))) + 3 + 1)
        ids = torch.as_tensor(tok.tokenize([known, unknown], 77), dtype=torch.long)
        with torch.no_grad():
            full, compact = enc(ids), small(ids)
        torch.testing.assert_close(compact[0], full[0], rtol=1e-6, atol=1e-6)
        self.assertFalse(torch.allclose(compact[1], full[1], atol=1e-3))  # "left", "foot" share row 0 now
        rows = small.token_map[ids[1]]
        self.assertTrue(all(int(r) == 0 for i, r in zip(ids[1].tolist(), rows) if i not in set(tok.encode(known)) | {0, 49406, 49407}))

    def test_randomize_gives_every_parameter_its_own_values(self):
        for module in (MotionVAE(CFG.mvae), LatentPrior(CFG.prior_config("arousal")), TextEncoder(CFG.text_encoder)):
            randomize_(module, 5)
            seen = []
            for name, p in module.named_parameters():
                v = p.detach().flatten()
                self.assertGreater(v.std().item() if v.numel() > 1 else 1.0, 0, name)
                self.assertFalse(torch.all(v == 0) or torch.all(v == 1), name)  # not a default 0 / 1
                for other_name, o in seen:
                    if o.shape == v.shape:
                        self.assertFalse(torch.equal(o, v), f"{name} equals {other_name}")
                seen.append((name, v))
            # Same seed, same values (deterministic, device-independent CPU generator).
            again = randomize_(type(module)(module.cfg), 5)
            for (n1, a), (n2, b) in zip(module.state_dict().items(), again.state_dict().items()):
                self.assertTrue(torch.equal(a, b), n1)

    def test_parameter_counts(self):
        count = lambda m: sum(p.numel() for p in m.parameters())
        paper = C.preset("paper")
        d, ff, L = 512, 1024, 8
        per_layer = 4 * d * d + 4 * d + 2 * d * ff + ff + d + 4 * d  # attention, FF, two LayerNorms
        prior = LatentPrior(paper.prior_config("text"))
        extra = (512 * d + d) + d + 2 * (d * d + d) + (69 * d + d) + (128 * d + d) + 5 * d + 2 * d + (d * 128 + 128)
        self.assertEqual(count(prior), L * per_layer + extra)
        self.assertAlmostEqual(count(prior) / 1e6, 17.5, delta=0.5)


if __name__ == "__main__":
    unittest.main()
