// The fuzzed bytes as a file, for the loaders that read only files: written to a name of this
// process in the working directory (scripts/fuzz.sh runs each target in a scratch directory of its
// own, so a loader that follows a relative path from the file stays there), overwritten by each
// execution and removed at exit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace vservo::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& extension) : path_("fuzz-input-" + std::to_string(::getpid()) + extension) {}
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() { (void)std::remove(path_.c_str()); }  // gone already: nothing to do

  const std::string& path() const { return path_; }

  // Writes the input; aborts when it cannot (a full disk would otherwise look like a loader bug).
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* file = std::fopen(path_.c_str(), "wb");  // NOLINT(cppcoreguidelines-owning-memory): closed here
    if (file == nullptr) std::abort();
    const bool written = size == 0 || std::fwrite(data, 1, size, file) == size;
    if (std::fclose(file) != 0 || !written) std::abort();  // NOLINT(cppcoreguidelines-owning-memory)
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace vservo::fuzz
