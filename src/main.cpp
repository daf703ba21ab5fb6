#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"predik: predictive inverse kinematics"};
  app.require_subcommand(1);
  predik::cli::add_kinematics_command(app);
  predik::cli::add_qp_command(app);
  predik::cli::add_planar4_command(app);
  predik::cli::add_retarget_commands(app);
  predik::cli::add_bvh_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --help-all, --version
  } catch (const CLI::ParseError& e) {
    // Bad command line: one line naming the problem, like every other error.
    std::fprintf(stderr, "predik: error: %s (see 'predik --help')\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "predik: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
