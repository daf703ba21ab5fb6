#include <cstdio>
#include <exception>
#include <new>
#include <string>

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
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "predik: error: out of memory (an input or an option asks for more than this machine has)\n");
    return 1;
  } catch (const std::exception& e) {
    // one line, of bounded length, whatever the message quotes
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    if (what.size() > 600) what = what.substr(0, 600) + "... (message cut)";
    std::fprintf(stderr, "predik: error: %s\n", what.c_str());
    return 1;
  }
  return 0;
}
