// Replaces the global allocation functions of a test executable (include in exactly one file of
// it) so that a test can count every operator new between two points. The whole family — plain,
// array, aligned, nothrow — is replaced together, so that allocations and deallocations always
// pair up (AddressSanitizer checks that they do).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

namespace vservo::test {
inline int g_allocations = 0;
inline bool g_count_allocations = false;

inline void* counted_allocation(std::size_t size, std::size_t alignment) {
  if (g_count_allocations) ++g_allocations;
  const std::size_t rounded = (size == 0 ? 1 : size + alignment - 1) / alignment * alignment;
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(rounded) : std::aligned_alloc(alignment, rounded);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace vservo::test

void* operator new(std::size_t size) { return vservo::test::counted_allocation(size, 1); }
void* operator new[](std::size_t size) { return vservo::test::counted_allocation(size, 1); }
void* operator new(std::size_t size, std::align_val_t a) {
  return vservo::test::counted_allocation(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return vservo::test::counted_allocation(size, static_cast<std::size_t>(a));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return vservo::test::counted_allocation(size, 1);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return vservo::test::counted_allocation(size, 1);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
