// The heap of the target test images (never of the controller image, which links with the heap
// banned: heap_ban.cmake). The host test sources build their test geometry in std::vector; the
// code under test is the same heap-free core either way. newlib-nano's malloc grows its arena
// through _sbrk, served here from a fixed array; exhaustion is reported and fatal.
#include <cerrno>
#include <cstddef>
#include <cstdint>

#include "vservo/port/fault.hpp"

namespace {
// 1 MiB of the MPS2 board's 4 MiB SSRAM2&3; a build for a board with less RAM defines its own.
#if defined(VSERVO_TEST_HEAP_BYTES)
constexpr std::size_t kHeapBytes = VSERVO_TEST_HEAP_BYTES;
#else
constexpr std::size_t kHeapBytes = 1u << 20;
#endif
alignas(8) unsigned char g_heap[kHeapBytes];
std::size_t g_heap_used = 0;
}  // namespace

extern "C" void* _sbrk(std::ptrdiff_t increment) {
  if (increment < 0 || static_cast<std::size_t>(increment) > kHeapBytes - g_heap_used) {
    vservo::port::fatal("test heap exhausted (test_heap.cpp kHeapBytes)");
  }
  void* start = g_heap + g_heap_used;
  g_heap_used += static_cast<std::size_t>(increment);
  return start;
}

// libstdc++ is built with exceptions; with -fno-exceptions the containers still call its
// __throw_* helpers on misuse, whose throwing versions would drag the unwinder into the image.
namespace std {
[[noreturn]] void __throw_bad_alloc() { vservo::port::fatal("std::bad_alloc"); }
[[noreturn]] void __throw_bad_array_new_length() { vservo::port::fatal("std::bad_array_new_length"); }
[[noreturn]] void __throw_length_error(const char*) { vservo::port::fatal("std::length_error"); }
[[noreturn]] void __throw_out_of_range_fmt(const char*, ...) { vservo::port::fatal("std::out_of_range"); }
}  // namespace std
