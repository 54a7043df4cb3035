// Which Linear kernel a consumer's translation unit gets: with pamor::core alone, the compiler's
// default ISA (on x86-64: SSE2, the row kernels); with pamor::native beside it, this machine's
// panel kernel. One Linear at a panel-sized shape is checked against a plain loop either way.
#include <cmath>
#include <cstdio>
#include <vector>

#include <pamor/nn/linear.hpp>

int main() {
  constexpr std::size_t kIn = 64, kOut = 64, kRows = 3;
  std::vector<float> w(kIn * kOut), b(kOut), x(kRows * kIn), y(kRows * kOut);
  unsigned s = 1;
  auto next = [&s] { return float((s = s * 1664525u + 1013904223u) >> 8) / float(1u << 24) - 0.5f; };
  for (float& v : w) v = next();
  for (float& v : b) v = next();
  for (float& v : x) v = next();
  std::vector<unsigned char> bytes(reinterpret_cast<unsigned char*>(w.data()), reinterpret_cast<unsigned char*>(w.data() + w.size()));
  pamor::nn::LinearWeights lw;
  lw.bias = b.data();
  if (pamor::nn::panels_available(lw.format, kIn, kOut)) {  // as the loader does
    pamor::nn::pack_panels(lw.format, kIn, kOut, bytes.data());
    lw.layout = pamor::nn::kPanelLayout;
  }
  lw.weight = bytes.data();
  pamor::nn::Linear<kIn, kOut>(lw).forward<kRows>(x.data(), y.data());
  double worst = 0.0;
  for (std::size_t r = 0; r < kRows; ++r)
    for (std::size_t o = 0; o < kOut; ++o) {
      double ref = b[o];
      for (std::size_t i = 0; i < kIn; ++i) ref += double(w[o * kIn + i]) * double(x[r * kIn + i]);
      worst = std::fmax(worst, std::fabs(ref - double(y[r * kOut + o])));
    }
  std::printf("kernel: %s; worst error %.2e\n", pamor::nn::linear_kernel_name(), worst);
  return worst < 1e-4 ? 0 : 1;
}
