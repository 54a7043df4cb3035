// The cosine noise schedule (Nichol & Dhariwal 2021), as the trainer builds it: for u = i/T,
// f(u) = cos²((u + s)/(1 + s) · π/2), β_i = min(1 − f((i+1)/T)/f(i/T), max_beta), ᾱ_i = Π_{j≤i}(1 − β_j).
// Models carry their own ᾱ; this is for tools that build a model from scratch (the benchmark).
#pragma once

#include <array>
#include <cmath>

#include "pamor/model/architecture.hpp"

namespace pamor::diffusion {

inline std::array<double, model::kTrainSteps> cosine_alphas_cumprod(double s = 0.008, double max_beta = 0.999) {
  const double half_pi = 1.57079632679489661923;
  auto f = [&](double u) {
    const double c = std::cos((u + s) / (1.0 + s) * half_pi);
    return c * c;
  };
  std::array<double, model::kTrainSteps> abar{};
  double prod = 1.0;
  const double T = double(model::kTrainSteps);
  for (int i = 0; i < model::kTrainSteps; ++i) {
    const double beta = std::min(1.0 - f((i + 1) / T) / f(i / T), max_beta);
    prod *= 1.0 - beta;
    abar[std::size_t(i)] = prod;
  }
  return abar;
}

}  // namespace pamor::diffusion
