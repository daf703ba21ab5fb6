#pragma once
// The command line as the subcommands see it: a small interface over CLI11,
// whose header (and its inline implementation) is compiled in main.cpp only.
// Each subcommand registers its options through Command / Option; main.cpp
// implements them over CLI::App and CLI::Option.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace predik::cli {

/// One option of a command, to chain settings on: `cmd.option(...).required()`.
class Option {
 public:
  explicit Option(CLI::Option* option) : option_(option) {}
  Option& required();
  Option& show_default();                                    ///< show the initial value in --help
  Option& choices(const std::vector<std::string>& allowed);  ///< the value must be one of these
  Option& needs(const Option& other);
  Option& excludes(const Option& other);

 private:
  CLI::Option* option_;
};

/// A command (the tool itself or one of its subcommands).
class Command {
 public:
  explicit Command(CLI::App* app) : app_(app) {}
  Command subcommand(const std::string& name, const std::string& help);
  Option option(const std::string& name, std::string& value, const std::string& help);
  Option option(const std::string& name, double& value, const std::string& help);
  Option option(const std::string& name, int& value, const std::string& help);
  Option option(const std::string& name, std::size_t& value, const std::string& help);
  Option flag(const std::string& name, bool& value, const std::string& help);
  /// Runs `f` when the command was given, after its options were parsed.
  void callback(std::function<void()> f);

 private:
  CLI::App* app_;
};

}  // namespace predik::cli
