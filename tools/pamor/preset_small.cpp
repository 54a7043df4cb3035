// The model commands compiled for the small preset (model_commands.hpp).
#include "generate_command.hpp"
#include "info_command.hpp"

namespace pamor::cli {

template int run_generate<model::SmallPreset>(const Args&);
template int run_info<model::SmallPreset>(const Args&);

}  // namespace pamor::cli
