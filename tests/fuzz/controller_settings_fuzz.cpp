// libFuzzer target of vs-controller's configuration reader (firmware/ports/linux
// controller_settings_file, on hal/posix's YAML-subset reader): the fuzzed bytes parsed in memory
// by parse_yaml and, as a file, read by read_controller_settings. Asserted (abort otherwise): the
// parser throws only hal::YamlError, the reader only hal::YamlError, hal::ArmParameterError (an
// arm parameter file it names) or hal::KeyFileError (a key file it names), each with a message;
// settings that load give a configuration that is valid once it has a key (from the file, or as
// vs-controller's --key gives one) and whose home is inside its joint limits. Any other exception escapes and libFuzzer
// reports it. Built with clang by scripts/fuzz.sh (the CTest test controller_settings_fuzz).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "check.hpp"
#include "input_file.hpp"
#include "vservo/hal/arm_parameters.hpp"
#include "vservo/hal/key_file.hpp"
#include "vservo/hal/yaml_document.hpp"
#include "vservo/ports/linux/controller_settings.hpp"
#include "vservo/protocol/e2e_protection.hpp"

namespace {

using namespace vservo;

using vservo::fuzz::check;

void check_settings(const linux_port::ControllerSettings& s) {
  app::ControllerConfig<double> c = s.config;
  if (!c.has_key()) c.key[0] = 1;  // --key's
  check(c.valid());
  check(c.period_us >= 1000U && c.period_us <= 1000000U);
  check(c.max_counter_delta >= 1 && c.max_counter_delta < protocol::kCounterModulus);
  for (int i = 0; i < hal::kJointCount; ++i) {
    check(static_cast<float>(s.home(i)) >= c.joint_lower(i) && static_cast<float>(s.home(i)) <= c.joint_upper(i));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(data, data + size);
  try {
    (void)hal::parse_yaml(text, "input");
  } catch (const hal::YamlError& e) {
    check(e.what()[0] != '\0' && !e.problem().empty());
  }
  static fuzz::InputFile file(".yaml");
  try {
    check_settings(linux_port::read_controller_settings(file.write(data, size)));
  } catch (const hal::YamlError& e) {
    check(!e.problem().empty());
  } catch (const hal::ArmParameterError& e) {
    check(e.what()[0] != '\0');
  } catch (const hal::KeyFileError& e) {
    check(e.what()[0] != '\0');
  }
  return 0;
}
