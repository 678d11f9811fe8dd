#pragma once
// A subcommand's command line, parsed by CLI11 and reported in pdamp's way: `--help` prints one line per
// option and exits 0; an unknown option, a missing value or a stray argument is an InputError naming the
// command, the argument and what is allowed (exit 2). Values are taken as text and checked by the command,
// so that a wrong value is reported against its flag with the range it needs.
#include <CLI/CLI.hpp>

#include <deque>
#include <string>
#include <vector>

namespace pdamp {

class CommandLine {
public:
  // `command` as the user types it ("pdamp run"), `description` the first line of its help.
  CommandLine(std::string command, const std::string& description);

  CLI::App& app() { return app_; }
  const std::string& command() const { return command_; }

  // An option that takes a value; given twice, the last one counts.
  CLI::Option* value(const std::string& name, std::string& into, const std::string& typeName,
                     const std::string& help);
  // An option that may be repeated (--set KEY=VALUE ...), every value kept in command-line order.
  CLI::Option* repeated(const std::string& name, std::vector<std::string>& into, const std::string& typeName,
                        const std::string& help);
  CLI::Option* flag(const std::string& name, bool& into, const std::string& help);
  // The next positional argument (a file), shown in the help as `name typeName`; count() checks how many
  // were given.
  void positional(const std::string& name, const std::string& typeName, const std::string& help);

  // Parses `args` (without the command's name). False when help was asked for: it has then been printed.
  bool parse(const std::vector<std::string>& args);

  const std::vector<std::string>& files() const { return files_; }
  // Throws unless between `min` and `max` positional arguments were given; `what` names one ("scenario
  // file") and `usage` is the short usage line for the message.
  void count(std::size_t min, std::size_t max, const std::string& what, const std::string& usage) const;

  // The options in the form "--json, --set KEY=VALUE, ..." (for messages).
  std::string allowed() const;

private:
  std::string command_;
  CLI::App app_;
  std::deque<std::string> slots_; // the positional arguments' values (a deque: CLI11 keeps references)
  std::vector<CLI::Option*> positionals_;
  std::vector<std::string> files_; // those given, in order, and any beyond them
};

} // namespace pdamp
