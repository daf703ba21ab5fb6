#pragma once
// Each subcommand of the `predik` tool lives in its own translation unit and
// registers itself here, through the small interface of cli.hpp (CLI11 itself
// is compiled in main.cpp only). A command reports bad input by throwing
// predik::cli::Error (or any std::exception) with a one-line message that names
// the offending file / element / value; main() prints it on stderr and exits 1.
#include <stdexcept>
#include <string>

#include "cli.hpp"

namespace predik::cli {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_kinematics_command(Command app);  // src/cmd_kinematics.cpp
void add_qp_command(Command app);          // src/cmd_qp.cpp
void add_planar4_command(Command app);     // src/cmd_planar4.cpp
void add_retarget_commands(Command app);   // src/cmd_retarget.cpp (valve-demo, retarget)
void add_bvh_commands(Command app);        // src/cmd_bvh.cpp (bvh-demo, bvh-targets)

}  // namespace predik::cli
