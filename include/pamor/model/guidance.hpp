// Guidance weights λ and the composer's variants (docs/design.md §7): a plain value type. A model
// folder's manifest carries defaults (ModelFolder::default_guidance); the composer
// (diffusion/composer.hpp, which names it diffusion::Guidance) applies them.
#pragma once

#include "pamor/model/architecture.hpp"

namespace pamor::model {

/// Guidance weights λ and the variants, settable at run time.
struct Guidance {
  float text = 5.0f;
  float valence = 2.0f;
  float arousal = 2.0f;
  int affect_steps = int(kSampleSteps);  ///< 1..10: the valence/arousal terms apply on the first this many steps
  float rescale = 0.0f;                  ///< φ in [0, 1]: guidance rescaling (0: off)
};

}  // namespace pamor::model
