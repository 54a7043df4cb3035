// A model folder's manifest.json (include/pamor/model/model_folder.hpp). The folder is made once:
// small valid component files under the names the shipped manifest uses (mvae.safetensors, ...),
// and one file beside the folder that no manifest may reach. Each input becomes manifest.json;
// the folder is opened without and then with the SHA-256 check, and every file it opened must be
// a plain name inside the folder.
#include <cstring>
#include <vector>

#include "fuzz_common.hpp"
#include "pamor/model/model_folder.hpp"

namespace {

// A safetensors image: 8-byte little-endian header length, header, data.
std::string safetensors(const std::string& header, const std::vector<double>& values) {
  std::string out(8, '\0');
  std::uint64_t n = header.size();
  for (int i = 0; i < 8; ++i) out[std::size_t(i)] = char((n >> (8 * i)) & 0xFF);
  out += header;
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  return out;
}

const std::string& model_dir() {
  static const std::string dir = [] {
    const std::string root = pamor::fuzz::scratch_dir();
    const std::string d = root + "/model";
    std::filesystem::create_directories(d);
    // The labeller statistics the folder must carry in its mvae file (the values are arbitrary).
    const std::string mvae = safetensors(
        R"({"va.mean":{"dtype":"F64","shape":[5],"data_offsets":[0,40]},)"
        R"("va.std":{"dtype":"F64","shape":[5],"data_offsets":[40,80]},)"
        R"("va.q_v":{"dtype":"F64","shape":[2],"data_offsets":[80,96]},)"
        R"("va.q_a":{"dtype":"F64","shape":[2],"data_offsets":[96,112]}})",
        {0.1, 0.2, 0.3, 0.4, 0.5, 1, 1, 1, 1, 1, -0.5, 0.5, -0.5, 0.5});
    std::vector<double> abar(100);
    for (std::size_t i = 0; i < abar.size(); ++i) abar[i] = 0.999 - 0.009 * double(i);
    const std::string prior =
        safetensors(R"({"diffusion.alphas_cumprod":{"dtype":"F64","shape":[100],"data_offsets":[0,800]}})", abar);
    pamor::fuzz::write_file(d + "/mvae.safetensors", mvae);
    pamor::fuzz::write_file(d + "/text_encoder.safetensors", safetensors("{}", {}));
    for (const char* p : {"prior_text", "prior_valence", "prior_arousal"}) pamor::fuzz::write_file(d + "/" + p + ".safetensors", prior);
    pamor::fuzz::write_file(root + "/outside.safetensors", prior);
    return d;
  }();
  return dir;
}

void check_inside(const pamor::io::SafeTensors& f) {
  const std::string& src = f.source();
  const std::string prefix = model_dir() + "/";
  if (src.compare(0, prefix.size(), prefix) != 0) pamor::fuzz::finding("model folder: a component outside the folder was read");
  const std::string name = src.substr(prefix.size());
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.find('\0') != std::string::npos)
    pamor::fuzz::finding("model folder: a component name that is not a plain file name was read");
}

void open(bool verify) {
  pamor::model::ModelFolder f;
  try {
    f = pamor::model::ModelFolder::open(model_dir(), verify);
  } catch (const pamor::Error&) {
    return;
  }
  check_inside(f.mvae);
  check_inside(f.text_encoder);
  check_inside(f.prior_text);
  if (f.prior_valence) check_inside(*f.prior_valence);
  if (f.prior_arousal) check_inside(*f.prior_arousal);
  try {
    (void)f.schedule();
  } catch (const pamor::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)model_dir();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pamor::fuzz::write_file(model_dir() + "/manifest.json", pamor::fuzz::as_text(data, size));
  open(false);
  open(true);
  return 0;
}
