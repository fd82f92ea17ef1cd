#include "vservo/host/file_next_to.hpp"

#include <filesystem>

namespace vservo {

std::string file_next_to(const std::string& file, const std::string& settings_file) {
  if (file.empty()) return file;
  const std::filesystem::path p(file);
  if (p.is_absolute() || std::filesystem::exists(p)) return file;
  return (std::filesystem::path(settings_file).parent_path() / p).string();
}

}  // namespace vservo
