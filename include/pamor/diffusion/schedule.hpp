// The respaced DDPM schedule as the sampler names it. The type lives in model/schedule.hpp (a model
// folder carries ᾱ, and model/ sits below diffusion/); see there for the formulas (docs/design.md §7).
#pragma once

#include "pamor/model/architecture.hpp"
#include "pamor/model/schedule.hpp"

namespace pamor::diffusion {

using model::kSampleSteps;
using model::kTrainSteps;
using model::RespacedSchedule;

}  // namespace pamor::diffusion
