// Placeholder: the 'qp' subcommand is not registered yet (see its issue).
#include "commands.hpp"

namespace predik::cli {
void add_qp_command(CLI::App&) {}
}  // namespace predik::cli
