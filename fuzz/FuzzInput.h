#pragma once
// Shared by the libFuzzer targets: the readers under test take file paths, so each input is written to a
// scratch file of this process first. Only pdamp's InputError counts as a clean refusal; any other exception
// escapes and libFuzzer reports it as a crash, like a sanitizer finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace pdamp::fuzz {

// One input as a file of this process, removed again when the input is done.
class ScratchFile {
public:
  ScratchFile(const std::uint8_t* data, std::size_t size, const std::string& extension)
      : path_("/tmp/pdamp-fuzz-" + std::to_string(::getpid()) + extension) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~ScratchFile() { ::unlink(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

} // namespace pdamp::fuzz
