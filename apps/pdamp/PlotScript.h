#pragma once
// Runs one of pdamp's plotting scripts (tools/pdamp_plots/) with Debian's Python, where apt installs
// matplotlib, h5py and numpy (another python3 on PATH may lack them; PDAMP_PYTHON names another
// interpreter). Shared by `pdamp snapshot` and `pdamp plot`.
#include <string>
#include <vector>

namespace pdamp {

// Runs tools/pdamp_plots/<script> with `args` and returns pdamp's exit code: 0 on success, 2 when the script
// refused the input (it named the problem on stderr), 1 when a Python package is missing. `command` names
// the subcommand in messages ("pdamp plot"). Throws std::runtime_error when Python or the script cannot be
// found or run.
int runPlotScript(const std::string& command, const std::string& script,
                  const std::vector<std::string>& args);

} // namespace pdamp
