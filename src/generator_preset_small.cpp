// pamor::Generator<model::SmallPreset>, compiled once for the library pamor::generator_presets
// (include/pamor/generator_presets.hpp). One preset per file, so the three build in parallel.
#include "pamor/generator_presets.hpp"

namespace pamor {

template class Generator<model::SmallPreset>;

}  // namespace pamor
