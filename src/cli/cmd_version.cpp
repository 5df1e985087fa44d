// `proxnav version`: prints the version (also available as --version).
#include <iostream>

#include "command_registry.hpp"

namespace proxnav::cli {
namespace {
void register_version(CLI::App& app, Context&) {
  auto* sub = app.add_subcommand("version", "Print the proxnav version");
  sub->callback([] { std::cout << "proxnav " << PROXNAV_VERSION << "\n"; });
}
const RegisterCommand kReg(&register_version);
}  // namespace
}  // namespace proxnav::cli
