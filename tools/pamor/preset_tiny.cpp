// The model commands compiled for the tiny preset (model_commands.hpp).
#include "generate_command.hpp"
#include "info_command.hpp"

namespace pamor::cli {

template int run_generate<model::TinyPreset>(const Args&);
template int run_info<model::TinyPreset>(const Args&);

}  // namespace pamor::cli
