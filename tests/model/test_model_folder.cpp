// ModelFolder::open on a folder made here (small valid component files, no PyTorch): the names a
// manifest gives its components must be plain file names inside the folder. Found while writing
// fuzz/fuzz_model_folder.cpp (which checks every opened file is a plain name in the folder): a NUL
// inside a name made the system open a shorter name than the one the digest was looked up for, and
// "." named the folder itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "pamor/model/model_folder.hpp"

namespace {

using namespace pamor;

std::string safetensors(const std::string& header, const std::vector<double>& values) {
  std::string out(8, '\0');
  for (int i = 0; i < 8; ++i) out[std::size_t(i)] = char((std::uint64_t(header.size()) >> (8 * i)) & 0xFF);
  out += header;
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  return out;
}

class ModelFolderNames : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "pamor_model_folder_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir_);
    write("mvae.safetensors",
          safetensors(R"({"va.mean":{"dtype":"F64","shape":[5],"data_offsets":[0,40]},)"
                      R"("va.std":{"dtype":"F64","shape":[5],"data_offsets":[40,80]},)"
                      R"("va.q_v":{"dtype":"F64","shape":[2],"data_offsets":[80,96]},)"
                      R"("va.q_a":{"dtype":"F64","shape":[2],"data_offsets":[96,112]}})",
                      {0.1, 0.2, 0.3, 0.4, 0.5, 1, 1, 1, 1, 1, -0.5, 0.5, -0.5, 0.5}));
    write("empty.safetensors", safetensors("{}", {}));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << bytes;
  }
  // The shipped manifest's conventions with the components named `mvae` (a JSON string literal).
  std::string manifest(const std::string& mvae) {
    std::string joints;
    for (const auto& j : g1::kJoints) joints += (joints.empty() ? "\"" : ",\"") + std::string(j.name) + "\"";
    return R"({"format":"pamor","format_version":1,"fps":20,"history":2,"future":8,"features":69,"latent":128,)"
           R"("joint_order":[)" + joints + R"(],"tokenizer":{"type":"clip-bpe","vocab_size":49408,"context":77},)"
           R"("diffusion":{"schedule":"cosine","prediction":"x0","variance":"fixed_small","steps":100,"sample_steps":10,)"
           R"("guidance":{"text":5,"valence":4,"arousal":4}},)"
           R"("components":{"mvae":)" + mvae + R"(,"text_encoder":"empty.safetensors","priors":{"text":"empty.safetensors"}}})";
  }
  std::string error(const std::string& mvae) {
    write("manifest.json", manifest(mvae));
    try {
      model::ModelFolder::open(dir_, false);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
};

TEST_F(ModelFolderNames, APlainNameOpens) { EXPECT_EQ(error("\"mvae.safetensors\""), ""); }

TEST_F(ModelFolderNames, NamesThatLeaveTheFolderOrAreNoFileAreRefused) {
  for (const char* name : {R"(".")", R"("..")", R"("../mvae.safetensors")", R"("/tmp/mvae.safetensors")",
                           R"("sub/mvae.safetensors")", R"("a\\mvae.safetensors")", R"("")"}) {
    const std::string e = error(name);
    EXPECT_NE(e.find("is not a plain file name"), std::string::npos) << name << ": " << e;
  }
}

TEST_F(ModelFolderNames, ANulOrControlCharacterInANameIsRefused) {
  const std::string e = error(R"("mvae.safetensors\u0000.bak")");
  EXPECT_NE(e.find("components.mvae 'mvae.safetensors?.bak' is not a plain file name"), std::string::npos) << e;
  EXPECT_NE(error(R"("mvae\n.safetensors")").find("is not a plain file name"), std::string::npos);
}

}  // namespace
