"""Minimal safetensors reader/writer (pure Python + numpy).

Layout written (the safetensors format, as fixed in docs/design.md §8, docs/weights-format.md):
  8 bytes   little-endian uint64 N = header length
  N bytes   UTF-8 JSON header, padded with spaces so that 8 + N is a multiple of 64
  data      raw little-endian tensors, back to back, no holes, ordered by element
            size descending (then by name) so every tensor is naturally aligned.

torch is imported lazily, only when a torch.Tensor is passed in, so this module
imports with numpy alone.
"""
from __future__ import annotations

import json
import os
import struct
import uuid
from typing import Any, Callable, Dict, Mapping, Optional, Tuple

import numpy as np

# safetensors dtype tag -> (numpy dtype used in memory, element size in bytes)
_DTYPES: Dict[str, Tuple[np.dtype, int]] = {
    "F64": (np.dtype("<f8"), 8),
    "F32": (np.dtype("<f4"), 4),
    "F16": (np.dtype("<f2"), 2),
    "BF16": (np.dtype("<u2"), 2),  # kept as raw bit patterns
    "I64": (np.dtype("<i8"), 8),
    "I32": (np.dtype("<i4"), 4),
    "I8": (np.dtype("i1"), 1),
    "U8": (np.dtype("u1"), 1),
}

_NUMPY_TO_TAG = {
    np.dtype("float64"): "F64",
    np.dtype("float32"): "F32",
    np.dtype("float16"): "F16",
    np.dtype("int64"): "I64",
    np.dtype("int32"): "I32",
    np.dtype("int8"): "I8",
    np.dtype("uint8"): "U8",
    np.dtype("uint16"): "BF16",  # uint16 arrays are taken as bf16 bit patterns
}

HEADER_ALIGN = 64


class SafetensorsError(ValueError):
    """A malformed or unsupported safetensors file; the message names the file."""


def bf16_bits_to_f32(bits: np.ndarray) -> np.ndarray:
    """bf16 bit patterns (uint16) -> float32 (exact: bf16 is the top half of fp32)."""
    bits = np.asarray(bits, dtype=np.uint16)
    return (bits.astype(np.uint32) << 16).view(np.float32)


def f32_to_bf16_bits(x: np.ndarray) -> np.ndarray:
    """float32 -> bf16 bit patterns, round to nearest even (as torch does)."""
    u = np.ascontiguousarray(x, dtype=np.float32).view(np.uint32).astype(np.uint64)
    rounding = ((u >> 16) & 1) + 0x7FFF
    out = ((u + rounding) >> 16).astype(np.uint16)
    nan = np.isnan(np.asarray(x, dtype=np.float32))
    out[nan] = 0x7FC0
    return out


def _to_numpy(name: str, value: Any) -> Tuple[str, np.ndarray]:
    """Returns (dtype tag, contiguous little-endian array)."""
    if not isinstance(value, np.ndarray) and type(value).__module__.startswith("torch"):
        import torch  # lazy: only callers that pass tensors pay for torch

        t = value.detach().cpu().contiguous()
        if t.dtype == torch.bfloat16:
            bits = t.view(torch.int16).numpy().view(np.uint16)
            return "BF16", bits.astype(np.uint16, order="C", copy=False)
        value = t.numpy()
    arr = np.asarray(value)
    key = arr.dtype if arr.dtype.byteorder == "|" else arr.dtype.newbyteorder("<")
    tag = _NUMPY_TO_TAG.get(key)
    if tag is None:
        raise SafetensorsError(f"tensor '{name}': unsupported dtype {arr.dtype}")
    # astype keeps 0-d arrays 0-d (np.ascontiguousarray would make them 1-d).
    return tag, arr.astype(_DTYPES[tag][0], order="C", copy=False)


def save(path: str, tensors: Mapping[str, Any], metadata: Mapping[str, str] | None = None) -> None:
    """Writes `tensors` (name -> numpy array / torch tensor) and string `metadata` to `path`.

    The file is written to a temporary file in the same folder and moved into place
    with os.replace, so a reader never sees a half-written file.
    """
    path = os.fspath(path)
    meta = dict(metadata or {})
    for k, v in meta.items():
        if not isinstance(k, str) or not isinstance(v, str):
            raise SafetensorsError(f"{path}: __metadata__ keys and values must be strings ({k!r})")
    items = []
    for name, value in tensors.items():
        if name == "__metadata__":
            raise SafetensorsError(f"{path}: '__metadata__' is not a valid tensor name")
        tag, arr = _to_numpy(name, value)
        items.append((name, tag, arr))
    # Element size descending keeps every tensor naturally aligned without padding.
    items.sort(key=lambda it: (-_DTYPES[it[1]][1], it[0]))

    header: Dict[str, Any] = {}
    if meta:
        header["__metadata__"] = meta
    offset = 0
    for name, tag, arr in items:
        nbytes = arr.size * _DTYPES[tag][1]
        header[name] = {"dtype": tag, "shape": list(arr.shape), "data_offsets": [offset, offset + nbytes]}
        offset += nbytes
    header_bytes = json.dumps(header, separators=(",", ":")).encode("utf-8")
    padded = -(8 + len(header_bytes)) % HEADER_ALIGN
    header_bytes += b" " * padded

    # A unique sibling temp file, created with the umask's permissions (mkstemp would force 0600).
    tmp = f"{path}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(struct.pack("<Q", len(header_bytes)))
            f.write(header_bytes)
            for _, _, arr in items:
                f.write(arr.tobytes(order="C"))
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_header(path: str) -> Tuple[Dict[str, Any], int]:
    """Returns (parsed JSON header, byte offset where the data section starts)."""
    path = os.fspath(path)
    with open(path, "rb") as f:
        raw = f.read(8)
        if len(raw) != 8:
            raise SafetensorsError(f"{path}: file too short for a safetensors header")
        (n,) = struct.unpack("<Q", raw)
        size = os.fstat(f.fileno()).st_size
        if n > size - 8 or n > 100_000_000:
            raise SafetensorsError(f"{path}: header length {n} exceeds the file size {size}")
        text = f.read(n)
    try:
        header = json.loads(text.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise SafetensorsError(f"{path}: header is not valid JSON ({e})") from None
    if not isinstance(header, dict):
        raise SafetensorsError(f"{path}: header is not a JSON object")
    return header, 8 + n


def load(path: str, keep: Callable[[str], bool] | None = None,
         bf16_as_f32: bool = False) -> Tuple[Dict[str, Optional[np.ndarray]], Dict[str, str]]:
    """Reads a safetensors file -> (name -> numpy array, metadata).

    Reads files written by others too (any key order, header not padded). BF16 tensors come back
    as np.uint16 bit patterns (bf16_bits_to_f32 widens them), or as float32 with bf16_as_f32.
    With `keep`, only the tensors whose name passes it are read (and their dtype and offsets
    checked); the others map to None, so a caller still sees every name (a full CLIPModel file
    holds a vision tower the text converter skips).
    """
    path = os.fspath(path)
    header, data_start = read_header(path)
    data_size = os.path.getsize(path) - data_start
    meta = header.pop("__metadata__", {}) or {}
    if not isinstance(meta, dict) or not all(isinstance(v, str) for v in meta.values()):
        raise SafetensorsError(f"{path}: __metadata__ must map strings to strings")
    out: Dict[str, Optional[np.ndarray]] = {}
    with open(path, "rb") as f:
        for name, info in header.items():
            try:
                tag = info["dtype"]
                shape = tuple(int(s) for s in info["shape"])
                begin, end = (int(v) for v in info["data_offsets"])
            except (KeyError, TypeError, ValueError):
                raise SafetensorsError(f"{path}: tensor '{name}' has a malformed header entry") from None
            if keep is not None and not keep(name):
                out[name] = None  # present, not read
                continue
            if tag not in _DTYPES:
                raise SafetensorsError(f"{path}: tensor '{name}' has unsupported dtype {tag}")
            dtype, size = _DTYPES[tag]
            count = int(np.prod(shape, dtype=np.int64)) if shape else 1
            if end - begin != count * size or begin < 0 or end > data_size:
                raise SafetensorsError(
                    f"{path}: tensor '{name}' offsets [{begin}, {end}) do not match shape {list(shape)} {tag} "
                    f"or exceed the data section ({data_size} bytes)"
                )
            buf = bytearray(end - begin)
            f.seek(data_start + begin)
            f.readinto(buf)
            arr = np.frombuffer(buf, dtype=dtype, count=count).reshape(shape)
            out[name] = bf16_bits_to_f32(arr) if bf16_as_f32 and tag == "BF16" else arr
    return out, dict(meta)


def sha256_file(path: str) -> str:
    """Hex SHA-256 of a file's bytes (the digests model manifests record), read 1 MiB at a time."""
    import hashlib
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()
