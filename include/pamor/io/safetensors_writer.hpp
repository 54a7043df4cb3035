// Writing safetensors files in the project's layout (docs/weights-format.md): the JSON header padded
// with spaces so the data starts at a multiple of 64, tensors ordered by element size (then name) so
// each is naturally aligned, no holes. Used by tools (random benchmark models, quantisation); the
// Python exporter writes the same layout.
//
//   io::SafeTensorsWriter w;
//   w.metadata("format", "pamor");
//   w.add("layers.0.linear1.weight", io::Dtype::F32, {1024, 512}, bytes);
//   io::SafeTensors f = io::SafeTensors::from_bytes(image.data(), image.size(), "random model");
//   w.write("model.safetensors");   // atomically: temporary file, then rename
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "pamor/io/json.hpp"
#include "pamor/io/numeric_csv.hpp"
#include "pamor/io/safetensors.hpp"

namespace pamor::io {

class SafeTensorsWriter {
 public:
  void metadata(const std::string& key, const std::string& value) { metadata_.emplace_back(key, value); }

  /// Adds a tensor; `bytes` must hold numel * element size little-endian bytes.
  void add(const std::string& name, Dtype dtype, const std::vector<std::size_t>& shape, const void* bytes) {
    std::size_t numel = 1;
    for (std::size_t d : shape) numel *= d;
    Entry e{name, dtype, shape, std::vector<unsigned char>(numel * dtype_size(dtype))};
    if (!e.data.empty()) std::memcpy(e.data.data(), bytes, e.data.size());
    entries_.push_back(std::move(e));
  }
  void add_f32(const std::string& name, const std::vector<std::size_t>& shape, const std::vector<float>& v) {
    add(name, Dtype::F32, shape, v.data());
  }

  /// The whole file image.
  std::vector<unsigned char> bytes() const {
    std::vector<const Entry*> order;
    for (const Entry& e : entries_) order.push_back(&e);
    std::stable_sort(order.begin(), order.end(), [](const Entry* a, const Entry* b) {
      const std::size_t sa = dtype_size(a->dtype), sb = dtype_size(b->dtype);
      return sa != sb ? sa > sb : a->name < b->name;
    });
    std::string header = "{";
    if (!metadata_.empty()) {
      header += "\"__metadata__\":{";
      for (std::size_t i = 0; i < metadata_.size(); ++i)
        header += (i ? "," : "") + json::quote(metadata_[i].first) + ":" + json::quote(metadata_[i].second);
      header += "}";
    }
    std::size_t offset = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Entry& e = *order[i];
      header += (i || !metadata_.empty() ? "," : "") + json::quote(e.name) + ":{\"dtype\":\"" + dtype_name(e.dtype) + "\",\"shape\":[";
      for (std::size_t d = 0; d < e.shape.size(); ++d) header += (d ? "," : "") + std::to_string(e.shape[d]);
      header += "],\"data_offsets\":[" + std::to_string(offset) + "," + std::to_string(offset + e.data.size()) + "]}";
      offset += e.data.size();
    }
    header += "}";
    while ((8 + header.size()) % SafeTensors::kAlignment != 0) header += ' ';
    std::vector<unsigned char> out(8 + header.size() + offset);
    const std::uint64_t n = header.size();
    for (int i = 0; i < 8; ++i) out[std::size_t(i)] = static_cast<unsigned char>(n >> (8 * i));
    std::memcpy(out.data() + 8, header.data(), header.size());
    unsigned char* p = out.data() + 8 + header.size();
    for (const Entry* e : order) {
      if (!e->data.empty()) std::memcpy(p, e->data.data(), e->data.size());
      p += e->data.size();
    }
    return out;
  }

  void write(const std::string& path) const {
    const std::vector<unsigned char> image = bytes();
    AtomicFileWriter w(path);
    w.stream().write(reinterpret_cast<const char*>(image.data()), std::streamsize(image.size()));
    w.commit();
  }

 private:
  struct Entry {
    std::string name;
    Dtype dtype;
    std::vector<std::size_t> shape;
    std::vector<unsigned char> data;
  };
  std::vector<std::pair<std::string, std::string>> metadata_;
  std::vector<Entry> entries_;
};

}  // namespace pamor::io
