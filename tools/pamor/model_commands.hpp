// The commands that run a model, one instantiation per compiled preset. Instantiating the
// Generator is the heaviest compile in the project, so each preset's instantiations live in their
// own translation unit (preset_small.cpp, preset_paper.cpp, preset_tiny.cpp): they build in
// parallel and once, not once per command.
#pragma once

#include "args.hpp"

namespace pamor::cli {

template <class Preset> int run_generate(const Args& args);
template <class Preset> int run_info(const Args& args);

}  // namespace pamor::cli
