// The safetensors loader: reading a file the Python writer made (values known by hand), every kind
// of malformed file giving a pamor::Error that names the file and the tensor, and thousands of
// random damages of a valid file that must each load or throw pamor::Error, never crash (CI runs
// this under ASan/UBSan).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pamor/io/safetensors.hpp"

namespace {

using pamor::io::SafeTensors;
using Bytes = std::vector<unsigned char>;

const std::string kFixture = std::string(PAMOR_WEIGHTS_TEST_DIR) + "/data/known.safetensors";

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A file image built by hand: the length as given (or the real one), the header text padded with
/// spaces to the 64-byte boundary, then the data bytes.
Bytes make_file(const std::string& header, const Bytes& data, std::uint64_t length = UINT64_MAX) {
  std::string h = header;
  while ((8 + h.size()) % 64 != 0) h += ' ';
  const std::uint64_t n = length == UINT64_MAX ? h.size() : length;
  Bytes out;
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<unsigned char>(n >> (8 * i)));
  out.insert(out.end(), h.begin(), h.end());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

Bytes floats(std::initializer_list<float> values) {
  Bytes out(values.size() * 4);
  std::memcpy(out.data(), values.begin(), out.size());
  return out;
}

SafeTensors load(const Bytes& b) { return SafeTensors::from_bytes(b.data(), b.size(), "test.safetensors"); }

/// Loading must fail with a pamor::Error whose message contains every given fragment.
void expect_error(const Bytes& b, std::initializer_list<const char*> fragments) {
  try {
    load(b);
    ADD_FAILURE() << "loaded, but should have been rejected (expected: " << *fragments.begin() << ")";
  } catch (const pamor::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.safetensors"), std::string::npos) << what;
    for (const char* f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
  }
}

const char* kOneTensor = R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})";

TEST(SafeTensors, ReadsThePythonWritersFileValueByValue) {
  const SafeTensors f = SafeTensors::load(kFixture);
  EXPECT_EQ(f.size(), 10u);
  EXPECT_EQ(f.names().front(), "bf16");  // sorted
  EXPECT_TRUE(f.contains("u8"));
  EXPECT_FALSE(f.contains("missing"));

  const float* m = f.tensor<float>("f32", {2, 3});
  for (int i = 0; i < 6; ++i) EXPECT_EQ(m[i], float(i) - 2.5f);
  const double* d = f.tensor<double>("f64", {2});
  EXPECT_EQ(d[0], 0.25);
  EXPECT_EQ(d[1], -1.5);
  const auto* h = f.tensor<pamor::io::F16>("f16", {3});
  EXPECT_EQ(h[0].bits, 0x3C00);  // 1.0
  EXPECT_EQ(h[1].bits, 0xB800);  // -0.5
  EXPECT_EQ(h[2].bits, 0x7BFF);  // 65504, the largest finite half
  const auto* b = f.tensor<pamor::io::Bf16>("bf16", {4});
  EXPECT_EQ(b[0].bits, 0x3F80);  // 1.0
  EXPECT_EQ(b[1].bits, 0xC000);  // -2.0
  EXPECT_EQ(b[2].bits, 0x3F00);  // 0.5
  EXPECT_EQ(b[3].bits, 0x4040);  // 3.0
  const std::int64_t* l = f.tensor<std::int64_t>("i64", {2});
  EXPECT_EQ(l[0], -(std::int64_t(1) << 40));
  EXPECT_EQ(l[1], 7);
  const std::int32_t* i = f.tensor<std::int32_t>("i32", {2, 2});
  EXPECT_EQ(i[3], -4);
  const std::int8_t* c = f.tensor<std::int8_t>("i8", {3});
  EXPECT_EQ(c[0], -128);
  EXPECT_EQ(c[2], 127);
  const std::uint8_t* u = f.tensor<std::uint8_t>("u8", {3});
  EXPECT_EQ(u[1], 200);
  EXPECT_EQ(*f.tensor<float>("scalar", {}), 4.0f);
  EXPECT_EQ(f.tensor<float>("empty").numel, 0u);
  EXPECT_EQ(f.info("empty").shape, (std::vector<std::size_t>{0, 3}));

  EXPECT_EQ(f.metadata("format"), "pamor");
  EXPECT_EQ(f.metadata("fps"), "20");
  EXPECT_EQ(f.metadata("config"), R"({"d_model": 8})");
  EXPECT_EQ(f.find_metadata("nope"), nullptr);
  EXPECT_EQ(f.metadata().size(), 6u);
}

TEST(SafeTensors, DataIsAlignedForEveryElementType) {
  const SafeTensors f = SafeTensors::load(kFixture);
  for (const std::string& name : f.names())
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f.bytes(name)) % pamor::io::dtype_size(f.info(name).dtype), 0u) << name;
  // The buffer itself starts on a 64-byte boundary: the first tensor (offset 0) is f64.
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f.tensor<double>("f64", {2})) % 64, 0u);
}

TEST(SafeTensors, TypedAccessChecksNameDtypeAndShape) {
  const SafeTensors f = SafeTensors::load(kFixture);
  auto message = [&](auto&& fn) {
    try {
      fn();
    } catch (const pamor::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = message([&] { f.tensor<float>("nope", {1}); });
  EXPECT_NE(missing.find(kFixture), std::string::npos) << missing;
  EXPECT_NE(missing.find("'nope'"), std::string::npos) << missing;
  const std::string dtype = message([&] { f.tensor<float>("f64"); });
  EXPECT_NE(dtype.find("tensor 'f64': dtype F64, expected F32"), std::string::npos) << dtype;
  const std::string shape = message([&] { f.tensor<float>("f32", {3, 2}); });
  EXPECT_NE(shape.find("tensor 'f32': shape [2, 3], expected [3, 2]"), std::string::npos) << shape;
  const std::string rank = message([&] { f.tensor<float>("f32", {6}); });
  EXPECT_NE(rank.find("expected [6]"), std::string::npos) << rank;
  const std::string meta = message([&] { f.metadata("weights_of"); });
  EXPECT_NE(meta.find("'weights_of'"), std::string::npos) << meta;
}

TEST(SafeTensors, MissingFileNamesIt) {
  try {
    SafeTensors::load("/nonexistent/dir/x.safetensors");
    ADD_FAILURE() << "loaded a file that does not exist";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.safetensors: cannot open"), std::string::npos) << e.what();
  }
}

TEST(SafeTensors, HandBuiltValidFileLoads) {
  const SafeTensors f = load(make_file(kOneTensor, floats({1.0f, -2.0f})));
  EXPECT_EQ(f.tensor<float>("w", {2})[1], -2.0f);
  // No tensors at all, only metadata, is a valid (empty) file.
  EXPECT_EQ(load(make_file(R"({"__metadata__":{"a":"b"}})", {})).size(), 0u);
}

// A kernel's in-place reordering: done once per tag, refused for tag 0 or a second tag, and the
// tensor's typed access (which would read the new order as the file's) refused afterwards.
TEST(SafeTensors, RearrangeRunsOnceAndHidesTheFileOrder) {
  SafeTensors f = load(make_file(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"v":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}})",
                                 floats({1.0f, -2.0f, 5.0f})));
  int calls = 0;
  auto swap_two = [&calls](unsigned char* bytes, std::size_t size) {
    ++calls;
    ASSERT_EQ(size, 8u);
    for (std::size_t i = 0; i < 4; ++i) std::swap(bytes[i], bytes[4 + i]);
  };
  EXPECT_THROW(f.rearrange("w", 0, swap_two), pamor::Error);
  EXPECT_THROW(f.rearrange("missing", 7, swap_two), pamor::Error);
  const unsigned char* p = f.rearrange("w", 7, swap_two);
  EXPECT_EQ(f.rearrange("w", 7, swap_two), p);  // already in layout 7: not swapped back
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(f.info("w").layout, 7u);
  float first;
  std::memcpy(&first, p, 4);
  EXPECT_EQ(first, -2.0f);
  try {
    f.rearrange("w", 8, swap_two);
    ADD_FAILURE() << "a second layout was accepted";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("already rearranged"), std::string::npos) << e.what();
  }
  try {
    (void)f.tensor<float>("w");
    ADD_FAILURE() << "typed access to a rearranged tensor";
  } catch (const pamor::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'w'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rearranged"), std::string::npos) << e.what();
  }
  EXPECT_EQ(f.tensor<float>("v", {1})[0], 5.0f);  // the neighbour is untouched
}

TEST(SafeTensors, RejectsBadLengths) {
  expect_error({}, {"too short"});
  expect_error(Bytes(7, 0), {"too short"});
  const Bytes data = floats({1.0f, 2.0f});
  expect_error(make_file(kOneTensor, data, (64ull << 20) + 1), {"exceeds the 64 MiB limit"});
  expect_error(make_file(kOneTensor, data, UINT64_MAX - 1), {"exceeds the 64 MiB limit"});  // "negative"
  expect_error(make_file(kOneTensor, data, std::uint64_t(1) << 63), {"exceeds the 64 MiB limit"});
  Bytes b = make_file(kOneTensor, data);
  expect_error(make_file(kOneTensor, data, b.size() - 7), {"runs past the end"});
  b.resize(30);  // truncated inside the header
  expect_error(b, {"runs past the end"});
}

TEST(SafeTensors, RejectsBadJson) {
  const Bytes none;
  expect_error(make_file("", none, 0), {"header"});
  expect_error(make_file("{", none), {"header"});
  expect_error(make_file(R"({"w":1,})", none), {"header"});
  expect_error(make_file(R"([1,2])", none), {"not a JSON object"});
  expect_error(make_file(R"("text")", none), {"not a JSON object"});
  expect_error(make_file(R"({"a":{"dtype":"F32","shape":[0],"data_offsets":[0,0]},"a":{"dtype":"F32","shape":[0],"data_offsets":[0,0]}})", none),
               {"header"});  // duplicate names
}

TEST(SafeTensors, RejectsBadMetadata) {
  expect_error(make_file(R"({"__metadata__":[1]})", {}), {"__metadata__ is not an object"});
  expect_error(make_file(R"({"__metadata__":{"fps":20}})", {}), {"__metadata__ 'fps' is not a string"});
}

TEST(SafeTensors, RejectsBadEntries) {
  const Bytes d = floats({1.0f, 2.0f});
  auto entry = [](const std::string& body) { return std::string(R"({"w":)") + body + "}"; };
  expect_error(make_file(entry(R"(5)"), d), {"tensor 'w'", "not an object"});
  expect_error(make_file(entry(R"({"dtype":"F8","shape":[2],"data_offsets":[0,8]})"), d), {"tensor 'w'", "unknown dtype 'F8'"});
  expect_error(make_file(entry(R"({"dtype":"f32","shape":[2],"data_offsets":[0,8]})"), d), {"unknown dtype 'f32'"});
  expect_error(make_file(entry(R"({"dtype":4,"shape":[2],"data_offsets":[0,8]})"), d), {"dtype"});
  expect_error(make_file(entry(R"({"shape":[2],"data_offsets":[0,8]})"), d), {"missing or non-string dtype"});
  expect_error(make_file(entry(R"({"dtype":"F32","data_offsets":[0,8]})"), d), {"shape"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":2,"data_offsets":[0,8]})"), d), {"shape"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[-2],"data_offsets":[0,8]})"), d), {"non-negative integers"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[1.5],"data_offsets":[0,8]})"), d), {"non-negative integers"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":["2"],"data_offsets":[0,8]})"), d), {"non-negative integers"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[1e300],"data_offsets":[0,8]})"), d), {"non-negative integers"});
  // Dimensions whose product overflows 64 bits (each alone is a valid integer).
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[4294967296,4294967296,16],"data_offsets":[0,8]})"), d),
               {"more bytes than the whole data section"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2]})"), d), {"data_offsets"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0]})"), d), {"data_offsets must be an array"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,4,8]})"), d), {"data_offsets must be an array"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[-8,0]})"), d), {"non-negative integers"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[8,0]})"), d), {"begin after they end"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,16]})"), d), {"past the 8-byte data section"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[3],"data_offsets":[0,8]})"), floats({1, 2, 3, 4})),
               {"hold 8 bytes", "needs 12"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[3],"data_offsets":[0,8]})"), d),
               {"more bytes than the whole data section"});
  expect_error(make_file(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,8],"extra":1})"), d), {"unknown header field 'extra'"});
}

TEST(SafeTensors, RejectsBadLayouts) {
  const Bytes d = floats({1, 2, 3, 4});
  expect_error(make_file(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,12]},"b":{"dtype":"F32","shape":[2],"data_offsets":[8,16]}})", d),
               {"tensor 'b'", "overlaps tensor 'a'"});
  expect_error(make_file(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", floats({1, 2})),
               {"overlaps"});
  expect_error(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"b":{"dtype":"F32","shape":[2],"data_offsets":[8,16]}})", d),
               {"tensor 'b'", "hole"});
  expect_error(make_file(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})", floats({1, 2, 3})), {"hole"});
  expect_error(make_file(kOneTensor, d), {"8 bytes after the last tensor"});
  Bytes odd = floats({1, 2});
  odd.insert(odd.begin(), 0);  // the F32 starts at byte 1
  expect_error(make_file(R"({"p":{"dtype":"U8","shape":[1],"data_offsets":[0,1]},"w":{"dtype":"F32","shape":[2],"data_offsets":[1,9]}})", odd),
               {"tensor 'w'", "not aligned"});
}

TEST(SafeTensors, RejectsNonFiniteValues) {
  expect_error(make_file(kOneTensor, floats({1.0f, std::nanf("")})), {"tensor 'w'", "element 1 is not finite"});
  expect_error(make_file(kOneTensor, floats({-INFINITY, 0.0f})), {"element 0 is not finite"});
  Bytes d(16);
  const double inf = HUGE_VAL;
  std::memcpy(d.data() + 8, &inf, 8);
  expect_error(make_file(R"({"d":{"dtype":"F64","shape":[2],"data_offsets":[0,16]}})", d), {"tensor 'd'", "element 1"});
  const Bytes half_nan = {0x00, 0x3C, 0x01, 0x7E};  // 1.0, NaN
  expect_error(make_file(R"({"h":{"dtype":"F16","shape":[2],"data_offsets":[0,4]}})", half_nan), {"tensor 'h'", "element 1"});
  const Bytes bf16_inf = {0x80, 0x7F, 0x80, 0x3F};  // +inf, 1.0
  expect_error(make_file(R"({"b":{"dtype":"BF16","shape":[2],"data_offsets":[0,4]}})", bf16_inf), {"tensor 'b'", "element 0"});
  // Integer tensors may hold any bit pattern.
  const Bytes ints = {0xFF, 0xFF, 0x80, 0x7F};
  EXPECT_NO_THROW(load(make_file(R"({"i":{"dtype":"I32","shape":[1],"data_offsets":[0,4]}})", ints)));
}

/// Reads every byte of every tensor, so ASan sees any view that reaches outside the buffer.
std::uint64_t touch_all(const SafeTensors& f) {
  std::uint64_t sum = 0;
  for (const std::string& name : f.names()) {
    const auto& t = f.info(name);
    const unsigned char* p = f.bytes(name);
    for (std::size_t i = 0; i < t.numel * pamor::io::dtype_size(t.dtype); ++i) sum += p[i];
  }
  return sum;
}

/// Loads (and reads everything) or throws pamor::Error. Any other exception propagates and fails
/// the test; a crash or an out-of-bounds read fails it under the sanitizers.
bool loads(const Bytes& b) {
  try {
    const SafeTensors f = load(b);
    (void)touch_all(f);
    return true;
  } catch (const pamor::Error&) {
    return false;
  }
}

TEST(SafeTensorsFuzz, RandomByteFlipsLoadOrThrow) {
  const Bytes valid = read_file(kFixture);
  ASSERT_GT(valid.size(), 64u);
  std::mt19937 gen(12345);
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Bytes b = valid;
    const int flips = 1 + int(gen() % 4);
    for (int k = 0; k < flips; ++k) {
      // Mostly the length and the header, where a flip changes the structure.
      const std::size_t header_end = 8 + std::size_t(valid[0]) + 256 * std::size_t(valid[1]);
      const std::size_t at = gen() % 4 != 0 ? gen() % header_end : gen() % b.size();
      b[at] = static_cast<unsigned char>(gen() % 4 == 0 ? b[at] ^ (1u << (gen() % 8)) : gen());
    }
    (loads(b) ? loaded : rejected) += 1;
  }
  std::printf("[fuzz] 4000 damaged copies: %d loaded, %d rejected with pamor::Error\n", loaded, rejected);
  // Both outcomes occur: the damage is real, and harmless damage (inside values) still loads.
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 1000);
}

TEST(SafeTensorsFuzz, EveryTruncationThrows) {
  const Bytes valid = read_file(kFixture);
  for (std::size_t n = 0; n < valid.size(); ++n) {
    const Bytes b(valid.begin(), valid.begin() + std::ptrdiff_t(n));
    EXPECT_THROW(load(b), pamor::Error) << "truncated to " << n << " bytes";
  }
  // And appending anything is rejected too (bytes that belong to no tensor).
  Bytes longer = valid;
  longer.push_back(0);
  EXPECT_THROW(load(longer), pamor::Error);
}

TEST(SafeTensorsFuzz, RandomHeaderLengthsAndGarbage) {
  const Bytes valid = read_file(kFixture);
  std::mt19937_64 gen(99);
  int rejected = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes b = valid;
    if (trial % 2 == 0) {
      const std::uint64_t n = trial % 4 == 0 ? gen() : gen() % (valid.size() + 16);
      for (int i = 0; i < 8; ++i) b[std::size_t(i)] = static_cast<unsigned char>(n >> (8 * i));
    } else {
      b.resize(8 + gen() % 300);
      for (std::size_t i = 8; i < b.size(); ++i) b[i] = static_cast<unsigned char>(gen());
    }
    rejected += loads(b) ? 0 : 1;
  }
  EXPECT_GT(rejected, 1900);
}

}  // namespace
