// Reading safetensors files (docs/design.md §8): 8-byte little-endian header length N, N bytes of JSON
// header, then the raw little-endian tensors.
//
//   auto file = pamor::io::SafeTensors::load("mvae.safetensors");
//   const float* w = file.tensor<float>("decoder.out.weight", {69, 512});   // dtype and shape checked
//   auto any = file.tensor<float>("stats.mean");                            // TensorRef: data + shape
//   file.names();  file.info(name);  file.bytes(name);  file.metadata("config");  file.find_metadata("fps");
//   file.rearrange(name, layout, fn);     // the loader's in-place reordering for a kernel (nn/load_weights.hpp)
//
// The file is untrusted input and is validated completely before anything is used: the length
// (present, <= 64 MiB, inside the file), the header (JSON object; `__metadata__` maps strings to
// strings; each tensor has a known dtype, a shape of non-negative integers and data_offsets with
// end - begin = numel * element size, naturally aligned), the data section (tensors cover it
// exactly: no overlaps, no holes, nothing past the end) and every floating-point value (finite).
// Each defect is a pamor::Error "<file>: tensor '<name>': <what>". The data section is copied into
// one 64-byte-aligned buffer that lives as long as the SafeTensors object: weights are views into it.
#pragma once

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/util/error.hpp"

// Typed access reads the little-endian data in place.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "pamor::io::SafeTensors reads little-endian data in place and needs a little-endian target"
#endif

namespace pamor::io {

enum class Dtype : std::uint8_t { F64, F32, F16, BF16, I64, I32, I8, U8 };

/// Raw 16-bit floats, for typed access to F16 and BF16 tensors (the bits, not a value).
struct Bf16 { std::uint16_t bits; };
struct F16 { std::uint16_t bits; };

inline const char* dtype_name(Dtype d) noexcept {
  switch (d) {
    case Dtype::F64: return "F64";
    case Dtype::F32: return "F32";
    case Dtype::F16: return "F16";
    case Dtype::BF16: return "BF16";
    case Dtype::I64: return "I64";
    case Dtype::I32: return "I32";
    case Dtype::I8: return "I8";
    case Dtype::U8: return "U8";
  }
  return "?";
}

inline std::size_t dtype_size(Dtype d) noexcept {
  switch (d) {
    case Dtype::F64: case Dtype::I64: return 8;
    case Dtype::F32: case Dtype::I32: return 4;
    case Dtype::F16: case Dtype::BF16: return 2;
    case Dtype::I8: case Dtype::U8: return 1;
  }
  return 0;
}

/// The dtype a C++ element type reads (float -> F32, Bf16 -> BF16, ...).
template <class T> struct DtypeOf;
template <> struct DtypeOf<double> { static constexpr Dtype value = Dtype::F64; };
template <> struct DtypeOf<float> { static constexpr Dtype value = Dtype::F32; };
template <> struct DtypeOf<F16> { static constexpr Dtype value = Dtype::F16; };
template <> struct DtypeOf<Bf16> { static constexpr Dtype value = Dtype::BF16; };
template <> struct DtypeOf<std::int64_t> { static constexpr Dtype value = Dtype::I64; };
template <> struct DtypeOf<std::int32_t> { static constexpr Dtype value = Dtype::I32; };
template <> struct DtypeOf<std::int8_t> { static constexpr Dtype value = Dtype::I8; };
template <> struct DtypeOf<std::uint8_t> { static constexpr Dtype value = Dtype::U8; };

struct TensorInfo {
  std::string name;
  Dtype dtype = Dtype::F32;
  std::vector<std::size_t> shape;
  std::size_t numel = 1;
  std::size_t begin = 0;  ///< byte offsets inside the data section
  std::size_t end = 0;
  std::uint32_t layout = 0;  ///< 0: the file's order; else rearranged in memory (SafeTensors::rearrange)
};

template <class T> struct TensorRef {
  const T* data = nullptr;
  std::vector<std::size_t> shape;
  std::size_t numel = 0;
};

inline std::string shape_string(const std::vector<std::size_t>& shape) {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

class SafeTensors {
 public:
  static constexpr std::uint64_t kMaxHeaderBytes = 64ull << 20;
  static constexpr std::size_t kAlignment = 64;

  /// Reads and validates the whole file (the data section goes straight into the aligned buffer).
  static SafeTensors load(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
    const std::streamoff end = in.tellg();
    if (end < 0) throw Error(path + ": cannot determine the file size");
    const auto size = static_cast<std::uint64_t>(end);
    unsigned char length_bytes[8] = {};
    in.seekg(0);
    if (size >= 8 && !in.read(reinterpret_cast<char*>(length_bytes), 8)) throw Error(path + ": read failed");
    SafeTensors st;
    st.source_ = path;
    const std::uint64_t header_len = st.header_length(length_bytes, size);
    const std::uint64_t data_size = size - 8 - header_len;
    std::string header(static_cast<std::size_t>(header_len), '\0');
    st.allocate(data_size);
    if (!in.read(header.data(), std::streamsize(header_len)) ||
        !in.read(reinterpret_cast<char*>(st.data_.get()), std::streamsize(data_size)))
      throw Error(path + ": read failed");
    st.validate(header, std::size_t(data_size));
    return st;
  }

  /// Validates a file image held in memory; `source` names it in messages.
  static SafeTensors from_bytes(const void* bytes, std::size_t size, const std::string& source) {
    const auto* b = static_cast<const unsigned char*>(bytes);
    SafeTensors st;
    st.source_ = source;
    const std::uint64_t header_len = st.header_length(b, size);
    const std::size_t data_size = size - 8 - std::size_t(header_len);
    st.allocate(data_size);
    if (data_size > 0) std::memcpy(st.data_.get(), b + 8 + header_len, data_size);
    st.validate(std::string_view(reinterpret_cast<const char*>(b + 8), std::size_t(header_len)), data_size);
    return st;
  }

  const std::string& source() const noexcept { return source_; }
  std::size_t size() const noexcept { return tensors_.size(); }
  bool contains(std::string_view name) const { return tensors_.find(name) != tensors_.end(); }

  /// Tensor names in sorted order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(tensors_.size());
    for (const auto& kv : tensors_) out.push_back(kv.first);
    return out;
  }

  const TensorInfo& info(std::string_view name) const {
    auto it = tensors_.find(name);
    if (it == tensors_.end()) throw Error(source_ + ": no tensor named '" + std::string(name) + "'");
    return it->second;
  }

  /// The raw little-endian bytes of a tensor of any dtype (info(name) gives the size), as they are
  /// in memory: the file's order unless rearrange() reordered them.
  const unsigned char* bytes(std::string_view name) const { return data_.get() + info(name).begin; }

  /// Typed view of any shape; throws unless the tensor exists with T's dtype in the file's order.
  template <class T> TensorRef<T> tensor(std::string_view name) const {
    const TensorInfo& t = info(name);
    if (t.layout != 0)
      throw Error(where(t) + "was rearranged in memory for the kernels (layout " + std::to_string(t.layout) +
                  "); its file order is no longer available");
    if (t.dtype != DtypeOf<T>::value)
      throw Error(where(t) + "dtype " + dtype_name(t.dtype) + ", expected " + dtype_name(DtypeOf<T>::value));
    return {reinterpret_cast<const T*>(data_.get() + t.begin), t.shape, t.numel};
  }

  /// Typed data with the shape required exactly (e.g. {out, in} for a Linear weight).
  template <class T> const T* tensor(std::string_view name, std::initializer_list<std::size_t> shape) const {
    TensorRef<T> ref = tensor<T>(name);
    if (!std::equal(ref.shape.begin(), ref.shape.end(), shape.begin(), shape.end()))
      throw Error(where(info(name)) + "shape " + shape_string(ref.shape) + ", expected " +
                  shape_string(std::vector<std::size_t>(shape)));
    return ref.data;
  }

  /// Puts a tensor's bytes, in place, in an order a kernel prefers (`layout`, a nonzero tag the
  /// caller defines, e.g. nn::kPanelLayoutTag): calls rearrange(bytes, size) the first time and
  /// records the layout; later calls with the same layout only return the bytes, another layout
  /// throws. Typed access (tensor<T>) refuses the tensor from then on. Load time, one thread.
  template <class F> const unsigned char* rearrange(std::string_view name, std::uint32_t layout, F&& rearrange_bytes) {
    auto it = tensors_.find(name);
    if (it == tensors_.end()) throw Error(source_ + ": no tensor named '" + std::string(name) + "'");
    TensorInfo& t = it->second;
    if (layout == 0) throw Error(where(t) + "layout 0 is the file's order, not a rearrangement");
    if (t.layout != layout) {
      if (t.layout != 0)
        throw Error(where(t) + "already rearranged into layout " + std::to_string(t.layout) + ", asked for " +
                    std::to_string(layout));
      rearrange_bytes(data_.get() + t.begin, t.end - t.begin);
      t.layout = layout;
    }
    return data_.get() + t.begin;
  }

  const std::vector<std::pair<std::string, std::string>>& metadata() const noexcept { return metadata_; }
  const std::string* find_metadata(std::string_view key) const noexcept {
    for (const auto& kv : metadata_)
      if (kv.first == key) return &kv.second;
    return nullptr;
  }
  const std::string& metadata(std::string_view key) const {
    if (const std::string* v = find_metadata(key)) return *v;
    throw Error(source_ + ": __metadata__ has no '" + std::string(key) + "'");
  }

 private:
  struct AlignedFree {
    void operator()(unsigned char* p) const noexcept { ::operator delete(p, std::align_val_t(kAlignment)); }
  };

  std::string where(const TensorInfo& t) const { return source_ + ": tensor '" + t.name + "': "; }

  /// The 8-byte little-endian header length, checked against the limit and the file size.
  std::uint64_t header_length(const unsigned char* bytes, std::uint64_t file_size) const {
    if (file_size < 8)
      throw Error(source_ + ": " + std::to_string(file_size) + " bytes is too short for a safetensors file");
    std::uint64_t n = 0;
    for (int i = 7; i >= 0; --i) n = (n << 8) | bytes[i];
    if (n > kMaxHeaderBytes)
      throw Error(source_ + ": header length " + std::to_string(n) + " exceeds the 64 MiB limit");
    if (n > file_size - 8)
      throw Error(source_ + ": header length " + std::to_string(n) + " runs past the end of the " +
                  std::to_string(file_size) + "-byte file");
    return n;
  }

  void allocate(std::uint64_t data_size) {
    if (data_size > std::uint64_t(SIZE_MAX) - kAlignment) throw Error(source_ + ": file too large for this machine");
    data_.reset(static_cast<unsigned char*>(
        ::operator new(std::max<std::size_t>(std::size_t(data_size), 1), std::align_val_t(kAlignment))));
  }

  /// Everything after the length: the header's JSON, every entry, the layout, the values.
  void validate(std::string_view header_text, std::size_t data_size) {
    const json::Value header = json::parse(header_text, source_ + ": header");
    if (!header.is_object()) throw Error(source_ + ": the header is not a JSON object");
    for (const auto& member : header.as_object()) {
      if (member.first == "__metadata__") {
        read_metadata(member.second);
        continue;
      }
      TensorInfo t = read_entry(member.first, member.second, data_size);
      tensors_.emplace(t.name, std::move(t));
    }
    std::vector<const TensorInfo*> by_offset;
    for (const auto& kv : tensors_) by_offset.push_back(&kv.second);
    check_layout(by_offset, data_size);
    for (const TensorInfo* t : by_offset) check_finite(*t);
  }

  void read_metadata(const json::Value& meta) {
    if (!meta.is_object()) throw Error(source_ + ": __metadata__ is not an object");
    for (const auto& kv : meta.as_object()) {
      if (!kv.second.is_string()) throw Error(source_ + ": __metadata__ '" + kv.first + "' is not a string");
      metadata_.emplace_back(kv.first, kv.second.as_string());
    }
  }

  /// A JSON number that is an exact non-negative integer no larger than 2^53.
  static bool to_size(const json::Value& v, std::size_t& out) noexcept {
    if (!v.is_number()) return false;
    const double x = v.as_number();
    if (!(x >= 0.0 && x <= 9007199254740992.0) || x != std::floor(x)) return false;
    out = static_cast<std::size_t>(x);
    return true;
  }

  static bool parse_dtype(const std::string& s, Dtype& out) noexcept {
    static constexpr Dtype kAll[] = {Dtype::F64, Dtype::F32, Dtype::F16, Dtype::BF16, Dtype::I64, Dtype::I32, Dtype::I8, Dtype::U8};
    for (Dtype d : kAll)
      if (s == dtype_name(d)) { out = d; return true; }
    return false;
  }

  TensorInfo read_entry(const std::string& name, const json::Value& entry, std::size_t data_size) const {
    TensorInfo t;
    t.name = name;
    if (!entry.is_object()) throw Error(where(t) + "the header entry is not an object");
    for (const auto& kv : entry.as_object())
      if (kv.first != "dtype" && kv.first != "shape" && kv.first != "data_offsets")
        throw Error(where(t) + "unknown header field '" + kv.first + "'");

    const json::Value* dtype = entry.find("dtype");
    if (!dtype || !dtype->is_string()) throw Error(where(t) + "missing or non-string dtype");
    if (!parse_dtype(dtype->as_string(), t.dtype)) throw Error(where(t) + "unknown dtype '" + dtype->as_string() + "'");

    const json::Value* shape = entry.find("shape");
    if (!shape || !shape->is_array()) throw Error(where(t) + "missing or non-array shape");
    const std::size_t elem = dtype_size(t.dtype);
    for (const json::Value& d : shape->as_array()) {
      std::size_t n = 0;
      if (!to_size(d, n)) throw Error(where(t) + "shape entries must be non-negative integers");
      // Bounded by the data section, so numel * element size cannot overflow.
      if (n != 0 && t.numel > data_size / elem / n)
        throw Error(where(t) + "the shape needs more bytes than the whole data section holds");
      t.shape.push_back(n);
      t.numel *= n;
    }

    const json::Value* offsets = entry.find("data_offsets");
    if (!offsets || !offsets->is_array() || offsets->as_array().size() != 2)
      throw Error(where(t) + "data_offsets must be an array [begin, end]");
    if (!to_size(offsets->as_array()[0], t.begin) || !to_size(offsets->as_array()[1], t.end))
      throw Error(where(t) + "data_offsets must be non-negative integers");
    if (t.begin > t.end) throw Error(where(t) + "data_offsets begin after they end");
    if (t.end > data_size)
      throw Error(where(t) + "data_offsets end at " + std::to_string(t.end) + ", past the " + std::to_string(data_size) +
                  "-byte data section");
    if (t.end - t.begin != t.numel * elem)
      throw Error(where(t) + "data_offsets hold " + std::to_string(t.end - t.begin) + " bytes but shape " +
                  shape_string(t.shape) + " of " + dtype_name(t.dtype) + " needs " + std::to_string(t.numel * elem));
    if (t.begin % elem != 0) throw Error(where(t) + "data is not aligned to its " + std::to_string(elem) + "-byte elements");
    return t;
  }

  /// Tensors must tile the data section: sorted by offset, each starts where the previous ended.
  void check_layout(std::vector<const TensorInfo*>& ts, std::size_t data_size) const {
    std::sort(ts.begin(), ts.end(), [](const TensorInfo* a, const TensorInfo* b) {
      return a->begin != b->begin ? a->begin < b->begin : a->end < b->end;
    });
    std::size_t at = 0;
    const TensorInfo* previous = nullptr;
    for (const TensorInfo* t : ts) {
      if (t->begin < at)
        throw Error(where(*t) + "overlaps tensor '" + previous->name + "' (bytes " + std::to_string(t->begin) + " < " +
                    std::to_string(at) + ")");
      if (t->begin > at)
        throw Error(where(*t) + "leaves a hole in the data section (bytes " + std::to_string(at) + " to " +
                    std::to_string(t->begin) + " belong to no tensor)");
      at = t->end;
      previous = t;
    }
    if (at != data_size)
      throw Error(source_ + ": " + std::to_string(data_size - at) + " bytes after the last tensor belong to no tensor");
  }

  void check_finite(const TensorInfo& t) const {
    const unsigned char* p = data_.get() + t.begin;
    auto fail = [&](std::size_t i) {
      throw Error(where(t) + "element " + std::to_string(i) + " is not finite (NaN or infinity)");
    };
    switch (t.dtype) {
      case Dtype::F32:
        for (std::size_t i = 0; i < t.numel; ++i)
          if (!std::isfinite(reinterpret_cast<const float*>(p)[i])) fail(i);
        break;
      case Dtype::F64:
        for (std::size_t i = 0; i < t.numel; ++i)
          if (!std::isfinite(reinterpret_cast<const double*>(p)[i])) fail(i);
        break;
      case Dtype::F16:  // exponent bits all set
        for (std::size_t i = 0; i < t.numel; ++i)
          if ((reinterpret_cast<const std::uint16_t*>(p)[i] & 0x7C00u) == 0x7C00u) fail(i);
        break;
      case Dtype::BF16:
        for (std::size_t i = 0; i < t.numel; ++i)
          if ((reinterpret_cast<const std::uint16_t*>(p)[i] & 0x7F80u) == 0x7F80u) fail(i);
        break;
      default: break;
    }
  }

  std::string source_;
  std::map<std::string, TensorInfo, std::less<>> tensors_;
  std::vector<std::pair<std::string, std::string>> metadata_;
  std::unique_ptr<unsigned char[], AlignedFree> data_;
};

}  // namespace pamor::io
