// Placeholder: the 'kinematics' subcommand is not registered yet (see its issue).
#include "commands.hpp"

namespace predik::cli {
void add_kinematics_command(CLI::App&) {}
}  // namespace predik::cli
