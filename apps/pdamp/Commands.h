#pragma once
// The subcommands of the `pdamp` program; each returns the process exit code.
#include <string>
#include <vector>

namespace pdamp {

int runCommand(const std::vector<std::string>& args);
int snapshotCommand(const std::vector<std::string>& args);
int plotCommand(const std::vector<std::string>& args);
int collideCommand(const std::vector<std::string>& args);
int corCommand(const std::vector<std::string>& args);
int showCommand(const std::vector<std::string>& args);
int designCommand(const std::vector<std::string>& args);
int meshCommand(const std::vector<std::string>& args);
int metricsCommand(const std::vector<std::string>& args);
int liggghtsCommand(const std::vector<std::string>& args);

} // namespace pdamp
