// The integer code of a signal, as a receiver or sender holds it when its scalar cannot carry the
// physical value: a fixed-point controller's Q format holds neither a 16-bit counter (65535) nor a
// session half, and converting a code through double would need floating point at run time. With
// `SignalCode` as the value type, the frame codec moves codes unchanged (still range-checked), and
// the caller converts each signal itself (wire_value.hpp). `WireScalar<S>` is what a receiver of
// scalar S keeps: S itself for floating point (the physical values, as before), codes for an exact
// (fixed-point) scalar.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

namespace vservo::protocol {

struct SignalCode {
  std::int64_t code = 0;  // sign-extended for a signed signal
};

template <typename S>
using WireScalar = std::conditional_t<std::numeric_limits<S>::is_exact, SignalCode, S>;

template <typename V>
inline constexpr bool kIsSignalCode = std::is_same_v<V, SignalCode>;

}  // namespace vservo::protocol
