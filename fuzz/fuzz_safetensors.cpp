// safetensors (include/pamor/io/safetensors.hpp): the same bytes through from_bytes (memory) and
// load (a file), which must agree; then every accessor on every tensor of an accepted file.
#include <cstring>
#include <functional>

#include "fuzz_common.hpp"
#include "pamor/io/safetensors.hpp"

namespace {

bool accepts(const std::function<pamor::io::SafeTensors()>& open, pamor::io::SafeTensors& out) {
  try {
    out = open();
    return true;
  } catch (const pamor::Error&) {
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pamor::io;
  static const std::string path = pamor::fuzz::scratch_dir() + "/fuzz.safetensors";
  pamor::fuzz::write_file(path, pamor::fuzz::as_text(data, size));
  SafeTensors mem, file;
  const bool a = accepts([&] { return SafeTensors::from_bytes(data, size, "fuzz"); }, mem);
  const bool b = accepts([&] { return SafeTensors::load(path); }, file);
  if (a != b) pamor::fuzz::finding("safetensors: from_bytes and load disagree on the same bytes");
  if (!a) return 0;
  if (mem.names() != file.names() || mem.metadata() != file.metadata()) pamor::fuzz::finding("safetensors: the two readers differ");
  std::size_t covered = 0;
  for (const std::string& name : mem.names()) {
    const TensorInfo& t = mem.info(name);
    covered += t.end - t.begin;
    if (std::memcmp(mem.bytes(name), file.bytes(name), t.end - t.begin) != 0) pamor::fuzz::finding("safetensors: bytes differ");
    try {
      switch (t.dtype) {
        case Dtype::F32: (void)mem.tensor<float>(name); break;
        case Dtype::F64: (void)mem.tensor<double>(name); break;
        case Dtype::BF16: (void)mem.tensor<Bf16>(name); break;
        case Dtype::F16: (void)mem.tensor<F16>(name); break;
        case Dtype::I64: (void)mem.tensor<std::int64_t>(name); break;
        case Dtype::I32: (void)mem.tensor<std::int32_t>(name); break;
        case Dtype::I8: (void)mem.tensor<std::int8_t>(name); break;
        case Dtype::U8: (void)mem.tensor<std::uint8_t>(name); break;
      }
      (void)mem.tensor<float>(name, {t.numel});  // a wrong dtype or shape must be an Error
    } catch (const pamor::Error&) {
    }
    // In place, as the weight loader reorders a tensor for a kernel: the bytes stay inside it.
    mem.rearrange(name, 7, [](unsigned char* p, std::size_t n) {
      for (std::size_t i = 0; i + 1 < n; i += 2) std::swap(p[i], p[i + 1]);
    });
  }
  const std::uint64_t header = size >= 8 ? [&] {
    std::uint64_t n = 0;
    for (int i = 7; i >= 0; --i) n = (n << 8) | data[i];
    return n;
  }() : 0;
  if (covered != size - 8 - header) pamor::fuzz::finding("safetensors: accepted tensors do not tile the data section");
  return 0;
}
