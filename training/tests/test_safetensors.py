"""safetensors writer/reader: round trip, header layout, errors."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
import torch

from pamor_train import safetensors_io as st

SIZES = {"F64": 8, "F32": 4, "F16": 2, "BF16": 2, "I64": 8, "I32": 4, "I8": 1, "U8": 1}


class SafetensorsTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "t.safetensors")
        rng = np.random.default_rng(0)
        self.tensors = {
            "u8": rng.integers(0, 255, size=(3,), dtype=np.uint8),
            "f16": rng.standard_normal((2, 3)).astype(np.float16),
            "f64": rng.standard_normal((5,)),
            "i8": np.array([-3, 4, 5], dtype=np.int8),
            "f32": rng.standard_normal((4, 2, 3)).astype(np.float32),
            "i64": np.array([1, -(2 ** 40)], dtype=np.int64),
            "i32": np.array([[7]], dtype=np.int32),
            "scalar": np.float32(2.5) * np.ones((), np.float32),
            "bf16_bits": np.array([0x3F80, 0xC000], dtype=np.uint16),  # 1.0, -2.0
        }
        self.meta = {"format": "pamor", "format_version": "1", "config": json.dumps({"a": 1})}

    def tearDown(self):
        self.dir.cleanup()

    def test_round_trip(self):
        st.save(self.path, self.tensors, self.meta)
        out, meta = st.load(self.path)
        self.assertEqual(meta, self.meta)
        self.assertEqual(set(out), set(self.tensors))
        for k, v in self.tensors.items():
            self.assertEqual(out[k].shape, v.shape, k)
            self.assertEqual(out[k].dtype, v.dtype, k)
            self.assertTrue(np.array_equal(out[k], v), k)
        self.assertEqual(st.bf16_bits_to_f32(out["bf16_bits"]).tolist(), [1.0, -2.0])

    def test_header_layout(self):
        st.save(self.path, self.tensors, self.meta)
        raw = Path(self.path).read_bytes()
        (n,) = struct.unpack("<Q", raw[:8])
        self.assertEqual((8 + n) % 64, 0)
        text = raw[8:8 + n].decode("utf-8")
        self.assertEqual(text, text.rstrip(" ") + " " * (len(text) - len(text.rstrip(" "))))
        header = json.loads(text)
        self.assertEqual(header.pop("__metadata__"), self.meta)
        entries = sorted(header.values(), key=lambda e: e["data_offsets"][0])
        # Tensors back to back from offset 0 to the end of the file: no holes.
        end = 0
        for e in entries:
            begin, stop = e["data_offsets"]
            self.assertEqual(begin, end)
            self.assertEqual(stop - begin, SIZES[e["dtype"]] * int(np.prod(e["shape"], dtype=np.int64)))
            self.assertEqual((8 + n + begin) % SIZES[e["dtype"]], 0)  # naturally aligned in the file
            end = stop
        self.assertEqual(8 + n + end, len(raw))
        # Ordered by element size, descending.
        sizes = [SIZES[e["dtype"]] for e in entries]
        self.assertEqual(sizes, sorted(sizes, reverse=True))
        # Little-endian payload: the first F64 value reads back from raw bytes.
        f64 = header["f64"]["data_offsets"][0]
        self.assertEqual(struct.unpack("<d", raw[8 + n + f64:8 + n + f64 + 8])[0], self.tensors["f64"][0])

    def test_torch_inputs_and_bf16(self):
        x = torch.randn(7)
        st.save(self.path, {"w": x, "b": x.to(torch.bfloat16), "d": x.double()}, {})
        out, meta = st.load(self.path)
        self.assertEqual(meta, {})
        self.assertTrue(np.array_equal(out["w"], x.numpy()))
        self.assertEqual(out["b"].dtype, np.uint16)
        self.assertTrue(np.array_equal(st.bf16_bits_to_f32(out["b"]), x.to(torch.bfloat16).float().numpy()))
        # The numpy rounding matches torch's round-to-nearest-even.
        self.assertTrue(np.array_equal(st.f32_to_bf16_bits(x.numpy()), out["b"]))

    def test_big_endian_input_is_stored_little_endian(self):
        st.save(self.path, {"x": np.arange(3, dtype=">f4")}, {})
        out, _ = st.load(self.path)
        self.assertEqual(out["x"].tolist(), [0.0, 1.0, 2.0])

    def test_failed_write_keeps_old_file(self):
        st.save(self.path, {"a": np.zeros(2, np.float32)}, {})
        with self.assertRaises(st.SafetensorsError):
            st.save(self.path, {"a": np.zeros(2, np.complex64)}, {})
        with self.assertRaises(st.SafetensorsError):
            st.save(self.path, {"a": np.zeros(2, np.float32)}, {"n": 3})  # metadata must be strings
        out, _ = st.load(self.path)
        self.assertEqual(out["a"].tolist(), [0.0, 0.0])
        self.assertEqual(os.listdir(self.dir.name), ["t.safetensors"])  # no temp files left

    def test_imports_without_torch(self):
        code = "import sys; import pamor_train.safetensors_io; sys.exit(int('torch' in sys.modules))"
        training = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        self.assertEqual(subprocess.run([sys.executable, "-c", code], cwd=training, timeout=60).returncode, 0)

    def test_bad_files_name_the_file(self):
        with open(self.path, "wb") as f:
            f.write(b"\x01\x02")
        with self.assertRaisesRegex(st.SafetensorsError, "t.safetensors"):
            st.load(self.path)
        st.save(self.path, self.tensors, self.meta)
        raw = Path(self.path).read_bytes()
        with open(self.path, "wb") as f:
            f.write(raw[:-4])  # truncated data section
        with self.assertRaisesRegex(st.SafetensorsError, "t.safetensors.*exceed"):
            st.load(self.path)
        with open(self.path, "wb") as f:
            f.write(struct.pack("<Q", 1000) + b"{}")
        with self.assertRaisesRegex(st.SafetensorsError, "header length"):
            st.load(self.path)


if __name__ == "__main__":
    unittest.main()
