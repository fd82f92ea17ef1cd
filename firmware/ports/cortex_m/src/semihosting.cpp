#include "vservo/port/semihosting.hpp"

namespace vservo::port {
namespace {

// Operation numbers, ARM IHI 0130 §6.
enum Operation : std::uint32_t {
  kSysWritec = 0x03,
  kSysWrite0 = 0x04,
  kSysExitExtended = 0x20,
  kSysElapsed = 0x30,
  kSysTickFreq = 0x31,
};
// ADP_Stopped_ApplicationExit: the "normal exit" reason; the subcode is the exit status.
constexpr std::uint32_t kApplicationExit = 0x20026;

std::int32_t call(std::uint32_t operation, const void* parameter) {
  register std::uint32_t r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = parameter;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<std::int32_t>(r0);
}

}  // namespace

void semihost_write(const char* text) { call(kSysWrite0, text); }

void semihost_put(char c) { call(kSysWritec, &c); }

std::uint64_t semihost_elapsed_ns() {
  std::uint32_t ticks[2] = {0, 0};  // the 64-bit count, low word first
  if (call(kSysElapsed, ticks) != 0) return 0;
  const std::int32_t frequency = call(kSysTickFreq, nullptr);
  if (frequency <= 0) return 0;
  const std::uint64_t count = (static_cast<std::uint64_t>(ticks[1]) << 32u) | ticks[0];
  const auto hz = static_cast<std::uint64_t>(frequency);
  return count / hz * 1000000000u + count % hz * 1000000000u / hz;
}

void semihost_exit(int status) {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(status)};
  call(kSysExitExtended, block);
  for (;;) __asm__ volatile("wfi");  // unreachable under QEMU; on a probe without a debugger, halt
}

}  // namespace vservo::port
