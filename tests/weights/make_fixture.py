#!/usr/bin/python3
"""Writes tests/weights/data/known.safetensors: one small tensor of every dtype, with values
chosen by hand so the C++ loader's reading can be checked value by value (and a valid file for
the fuzz tests to damage). Uses the project's numpy writer: /usr/bin/python3 tests/weights/make_fixture.py
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "training"))
from pamor_train import safetensors_io  # noqa: E402

tensors = {
    "f64": np.array([0.25, -1.5], dtype=np.float64),
    "f32": np.arange(6, dtype=np.float32).reshape(2, 3) - 2.5,      # [[-2.5 -1.5 -0.5] [0.5 1.5 2.5]]
    "f16": np.array([1.0, -0.5, 65504.0], dtype=np.float16),
    "bf16": safetensors_io.f32_to_bf16_bits(np.array([1.0, -2.0, 0.5, 3.0], dtype=np.float32)),
    "i64": np.array([-(2**40), 7], dtype=np.int64),
    "i32": np.array([[1, -2], [3, -4]], dtype=np.int32),
    "i8": np.array([-128, 0, 127], dtype=np.int8),
    "u8": np.array([0, 200, 255], dtype=np.uint8),
    "scalar": np.array(4.0, dtype=np.float32),                      # shape []
    "empty": np.zeros((0, 3), dtype=np.float32),                   # numel 0
}
metadata = {"format": "pamor", "format_version": "1", "component": "fixture", "fps": "20",
            "config": '{"d_model": 8}', "joint_order": "a,b,c"}
os.makedirs(os.path.join(HERE, "data"), exist_ok=True)
path = os.path.join(HERE, "data", "known.safetensors")
safetensors_io.save(path, tensors, metadata)
print(path, os.path.getsize(path), "bytes")
