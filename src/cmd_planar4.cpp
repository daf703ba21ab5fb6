// Placeholder: the 'planar4' subcommand is not registered yet (see its issue).
#include "commands.hpp"

namespace predik::cli {
void add_planar4_command(CLI::App&) {}
}  // namespace predik::cli
