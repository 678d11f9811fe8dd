// CLI11 underneath pdamp's subcommands. CLI11's own messages are rewritten into pdamp's: the command first,
// then the argument and what is allowed, as InputError (exit 2), so scripts see one kind of bad-input error.
#include "apps/pdamp/CommandLine.h"

#include "core/Errors.h"

#include <algorithm>
#include <cstdio>

namespace pdamp {

CommandLine::CommandLine(std::string command, const std::string& description)
    : command_(std::move(command)), app_(description, command_) {
  // Unknown options are collected and reported below with the list of allowed ones (CLI11's own message
  // does not say what is allowed).
  app_.allow_extras();
  app_.get_formatter()->column_width(36);
}

CLI::Option* CommandLine::value(const std::string& name, std::string& into, const std::string& typeName,
                                const std::string& help) {
  return app_.add_option(name, into, help)
      ->type_name(typeName)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option* CommandLine::repeated(const std::string& name, std::vector<std::string>& into,
                                   const std::string& typeName, const std::string& help) {
  // One value per occurrence, so `--set a=1 SCENARIO.yaml` leaves the scenario a positional argument.
  return app_.add_option(name, into, help)
      ->type_name(typeName)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* CommandLine::flag(const std::string& name, bool& into, const std::string& help) {
  return app_.add_flag(name, into, help);
}

void CommandLine::positional(const std::string& name, const std::string& typeName, const std::string& help) {
  positionals_.push_back(app_.add_option(name, slots_.emplace_back(), help)->type_name(typeName));
}

bool CommandLine::parse(const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them last first
  try {
    app_.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app_.help().c_str(), stdout);
    return false;
  } catch (const CLI::ArgumentMismatch& e) {
    // CLI11 says "--out: 1 required FILE.h5 missing"; pdamp says which flag needs a value.
    const std::string what = e.what();
    const std::size_t colon = what.find(':');
    if (what.rfind("--", 0) == 0 && colon != std::string::npos && what.find("missing") != std::string::npos)
      throw InputError(command_ + ": " + what.substr(0, colon) + " needs a value; allowed: " + allowed());
    throw InputError(command_ + ": " + what + "; allowed: " + allowed());
  } catch (const CLI::ParseError& e) {
    throw InputError(command_ + ": " + e.what() + " (" + command_ + " --help lists the options)");
  }
  for (std::size_t k = 0; k < positionals_.size(); ++k)
    if (positionals_[k]->count() > 0) files_.push_back(slots_[k]);
  for (const std::string& extra : app_.remaining()) {
    if (extra == "--") continue;
    if (!extra.empty() && extra[0] == '-')
      throw InputError(command_ + ": unknown option '" + extra + "'; allowed: " + allowed());
    files_.push_back(extra); // a positional argument beyond those expected, reported by count()
  }
  return true;
}

void CommandLine::count(std::size_t min, std::size_t max, const std::string& what,
                        const std::string& usage) const {
  if (files_.size() < min)
    throw InputError(command_ + ": " +
                     (files_.empty() ? "no " + what + " given" : "too few arguments, it needs the " + what) +
                     " (usage: " + usage + ")");
  if (files_.size() > max) {
    std::string given;
    for (const std::string& f : files_) given += (given.empty() ? "'" : ", '") + f + "'";
    if (max == 1) throw InputError(command_ + ": more than one " + what + " given (" + given + ")");
    throw InputError(command_ + ": too many arguments (" + given + "); usage: " + usage);
  }
}

std::string CommandLine::allowed() const {
  std::string list;
  for (const CLI::Option* o : app_.get_options()) {
    if (o->get_positional() || o->get_name() == "--help" || o->get_name() == "-h,--help") continue;
    std::string name = o->get_name(false, true);
    const std::string type = o->get_type_name();
    if (o->get_type_size() != 0 && !type.empty()) name += " " + type;
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

} // namespace pdamp
