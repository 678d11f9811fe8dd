#pragma once
// The two error kinds pdamp reports to a user. `main` turns each into one clear line and a non-zero exit.
#include <stdexcept>
#include <string>

namespace pdamp {

// Bad input: names the file, the line (0 when unknown), the key, and what is allowed.
class InputError : public std::runtime_error {
public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)), file_(std::move(file)), line_(line),
        key_(std::move(key)) {}
  // For errors that belong to no file (command-line values, programmatic set-up).
  explicit InputError(const std::string& message) : std::runtime_error(message), line_(0) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    std::string where = file;
    if (line > 0) where += ":" + std::to_string(line);
    if (!key.empty()) where += (where.empty() ? "" : ": ") + std::string("key '") + key + "'";
    return where.empty() ? message : where + ": " + message;
  }
  std::string file_;
  int line_;
  std::string key_;
};

// A simulation that went wrong numerically: what diverged, where, and what to try.
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace pdamp
