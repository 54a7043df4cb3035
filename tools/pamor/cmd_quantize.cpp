#include <cstdio>

#include "args.hpp"
#include "command_table.hpp"
#include "commands.hpp"
#include "quantize_model.hpp"

namespace pamor::cli {

int cmd_quantize(int argc, char** argv) {
  const Args args(argc, argv, command_spec("quantize"));
  if (!args.positional().empty()) throw UsageError("unexpected argument " + args.positional()[0]);
  Precision p;
  try {
    p = parse_precision(args.str("--precision"));
  } catch (const Error& e) {
    throw UsageError(std::string("--precision: ") + e.what());
  }
  const std::size_t n = quantize_model_folder(args.str("--model"), args.str("--out"), p);
  std::printf("pamor quantize: %zu weight matrices stored as %s -> %s\n", n, precision_name(p), args.str("--out").c_str());
  return 0;
}

}  // namespace pamor::cli
