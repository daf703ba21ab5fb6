// Placeholder: the 'valve-demo' and 'retarget' subcommands are not registered yet.
#include "commands.hpp"

namespace predik::cli {
void add_retarget_commands(CLI::App&) {}
}  // namespace predik::cli
