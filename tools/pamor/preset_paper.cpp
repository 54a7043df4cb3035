// The model commands compiled for the paper preset (model_commands.hpp).
#include "generate_command.hpp"
#include "info_command.hpp"

namespace pamor::cli {

template int run_generate<model::PaperPreset>(const Args&);
template int run_info<model::PaperPreset>(const Args&);

}  // namespace pamor::cli
