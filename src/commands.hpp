#pragma once
// Each subcommand of the `predik` tool lives in its own translation unit and
// registers itself here. A command reports bad input by throwing
// predik::cli::Error (or any std::exception) with a one-line message that names
// the offending file / element / value; main() prints it on stderr and exits 1.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace predik::cli {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_kinematics_command(CLI::App& app);  // src/cmd_kinematics.cpp
void add_qp_command(CLI::App& app);          // src/cmd_qp.cpp
void add_planar4_command(CLI::App& app);     // src/cmd_planar4.cpp
void add_retarget_commands(CLI::App& app);   // src/cmd_retarget.cpp (valve-demo, retarget)
void add_bvh_commands(CLI::App& app);        // src/cmd_bvh.cpp (bvh-demo, bvh-targets)

}  // namespace predik::cli
