// Where a file named in a settings file (a scenario, a tracker's settings) is: as given when it is
// absolute or exists from the working directory, else next to the settings file — so that a
// settings file and the files it names can move together.
#pragma once

#include <string>

namespace vservo {

// `file` empty stays empty (nothing named).
std::string file_next_to(const std::string& file, const std::string& settings_file);

}  // namespace vservo
