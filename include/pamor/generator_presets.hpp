// pamor::Generator for the three model sizes the project ships (model/architecture.hpp), compiled
// once into the library pamor::generator_presets instead of in every translation unit that uses
// them. Include this header instead of pamor/generator.hpp and link the library:
//
//   find_package(pamor 0.1 REQUIRED COMPONENTS presets)
//   target_link_libraries(my_robot PRIVATE pamor::generator_presets)
//
//   #include <pamor/generator_presets.hpp>
//   auto gen = pamor::Generator<pamor::model::SmallPreset>::load("weights/pamor-small");
//
// The declarations below (explicit instantiation declarations) tell the compiler that the
// library holds every member of these Generators, so a translation unit that calls load(), next()
// and the setters mostly parses headers (README.md gives the compile times measured). Another
// preset, and the member templates (the golden tests' noise hooks), are instantiated where used,
// as with pamor/generator.hpp alone. The library is compiled with the SIMD flags of the build
// that made it (-march=native with PAMOR_NATIVE=ON) and hands them on to whatever links it: the
// Generator's layout (Eigen's alignment) depends on them, so both sides must agree.
#pragma once

#include "pamor/generator.hpp"
#include "pamor/model/architecture.hpp"

namespace pamor {

extern template class Generator<model::SmallPreset>;
extern template class Generator<model::PaperPreset>;
extern template class Generator<model::TinyPreset>;

}  // namespace pamor
