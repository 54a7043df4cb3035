// The respaced DDPM schedule (docs/design.md §7): T = 100 training steps (cosine ᾱ stored with every
// prior), sampled at 10 steps {0, 11, ..., 99}. The respaced β' and the posterior coefficients are
// recomputed from ᾱ in double precision:
//   ᾱ'_k = ᾱ[s_k], ᾱ'_{-1} = 1, β'_k = 1 - ᾱ'_k / ᾱ'_{k-1}
//   z_{k-1} = coef_x0_k ẑ0 + coef_xt_k z_k + sigma_k ε,   sigma_k² = β'_k (1 - ᾱ'_{k-1}) / (1 - ᾱ'_k)
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "pamor/model/architecture.hpp"
#include "pamor/util/error.hpp"

namespace pamor::model {

// Lives with the model because a model folder carries it (ModelFolder::schedule()); the sampler
// (diffusion/) uses it as diffusion::RespacedSchedule.
struct RespacedSchedule {
  std::array<int, kSampleSteps> timesteps{};  ///< s_k, the original step index the network sees
  std::array<double, kSampleSteps> coef_x0{}, coef_xt{}, sigma{};

  /// From ᾱ over the T training steps; `source` names the file in errors.
  static RespacedSchedule from_alphas_cumprod(const double* abar, std::size_t n, const std::string& source) {
    if (n != std::size_t(kTrainSteps))
      throw Error(source + ": the schedule has " + std::to_string(n) + " steps, expected " + std::to_string(kTrainSteps));
    for (std::size_t i = 0; i < n; ++i) {
      if (!(abar[i] > 0.0 && abar[i] < 1.0) || (i > 0 && !(abar[i] < abar[i - 1])))
        throw Error(source + ": diffusion.alphas_cumprod must decrease strictly inside (0, 1); entry " +
                    std::to_string(i) + " does not");
    }
    RespacedSchedule s;
    const int stride = (kTrainSteps - 1) / int(kSampleSteps - 1);
    double prev = 1.0;
    for (std::size_t k = 0; k < kSampleSteps; ++k) {
      s.timesteps[k] = int(k) * stride;
      const double a = abar[s.timesteps[k]];
      const double beta = 1.0 - a / prev;
      s.coef_x0[k] = beta * std::sqrt(prev) / (1.0 - a);
      s.coef_xt[k] = (1.0 - prev) * std::sqrt(1.0 - beta) / (1.0 - a);
      s.sigma[k] = std::sqrt(beta * (1.0 - prev) / (1.0 - a));
      prev = a;
    }
    return s;
  }
};

}  // namespace pamor::model
