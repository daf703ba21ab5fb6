#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include "commands.hpp"

// ---- cli.hpp over CLI11 (the only file that includes CLI11) ---------------
namespace predik::cli {

Option& Option::required() {
  option_->required();
  return *this;
}
Option& Option::show_default() {
  option_->capture_default_str();
  return *this;
}
Option& Option::choices(const std::vector<std::string>& allowed) {
  option_->check(CLI::IsMember(allowed));
  return *this;
}
Option& Option::needs(const Option& other) {
  option_->needs(other.option_);
  return *this;
}
Option& Option::excludes(const Option& other) {
  option_->excludes(other.option_);
  return *this;
}

Command Command::subcommand(const std::string& name, const std::string& help) {
  return Command(app_->add_subcommand(name, help));
}
Option Command::option(const std::string& name, std::string& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Command::option(const std::string& name, double& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Command::option(const std::string& name, int& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Command::option(const std::string& name, std::size_t& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option Command::flag(const std::string& name, bool& value, const std::string& help) {
  return Option(app_->add_flag(name, value, help));
}
void Command::callback(std::function<void()> f) { app_->callback(std::move(f)); }

}  // namespace predik::cli

int main(int argc, char** argv) {
  CLI::App app{"predik: predictive inverse kinematics"};
  app.require_subcommand(1);
  const predik::cli::Command root(&app);
  predik::cli::add_kinematics_command(root);
  predik::cli::add_qp_command(root);
  predik::cli::add_planar4_command(root);
  predik::cli::add_retarget_commands(root);
  predik::cli::add_bvh_commands(root);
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
