// Physical value ⇄ raw integer of one signal. Encoding refuses NaN, infinities and values outside
// the signal's physical range rather than clipping them: a sender must know it cannot say what it
// measured. Decoding refuses raw codes outside the range too (a receiver validates every input).
// With S = SignalCode (signal_code.hpp) the codes pass through unchanged, range-checked the same way.
#pragma once

#include <cmath>
#include <cstdint>

#include "vservo/protocol/signal_code.hpp"
#include "vservo/protocol/signal_spec.hpp"

namespace vservo::protocol {

enum class SignalStatus : std::uint8_t { ok, not_finite, out_of_range };

struct RawSignal {
  SignalStatus status = SignalStatus::ok;
  std::uint64_t raw = 0;  // the low `length` bits are the field
};

template <typename S>
struct PhysicalSignal {
  SignalStatus status = SignalStatus::ok;
  S value{};
};

constexpr std::uint64_t field_mask(unsigned length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1U;
}

// Two's-complement sign extension of a `length`-bit field.
constexpr std::int64_t sign_extend(std::uint64_t raw, unsigned length) {
  const std::uint64_t sign = std::uint64_t{1} << (length - 1U);
  const std::uint64_t field = raw & field_mask(length);
  return (field & sign) != 0 ? static_cast<std::int64_t>(field | ~field_mask(length))
                             : static_cast<std::int64_t>(field);
}

// Whether a code is within the signal's physical range, with half a step of slack (the encoder
// rounds to the nearest code, so a value at the range limit may come back half a step outside it).
constexpr bool code_in_range(const SignalSpec& spec, std::int64_t code) {
  const double value = static_cast<double>(code) * spec.factor + spec.offset;
  const double slack = 0.5 * spec.factor;
  return value >= spec.minimum - slack && value <= spec.maximum + slack;
}

inline RawSignal encode_signal(const SignalSpec& spec, SignalCode code) {
  RawSignal out;
  if (!code_in_range(spec, code.code)) {
    out.status = SignalStatus::out_of_range;
    return out;
  }
  out.raw = static_cast<std::uint64_t>(code.code) & field_mask(spec.length);
  return out;
}

template <typename S>
RawSignal encode_signal(const SignalSpec& spec, S physical) {
  using std::isfinite;
  RawSignal out;
  if (!isfinite(physical)) {
    out.status = SignalStatus::not_finite;
    return out;
  }
  // The range check is done in double so that float callers get exactly the same boundary.
  const auto value = static_cast<double>(physical);
  if (value < spec.minimum || value > spec.maximum) {
    out.status = SignalStatus::out_of_range;
    return out;
  }
  const auto code = static_cast<std::int64_t>(std::llround((value - spec.offset) / spec.factor));
  out.raw = static_cast<std::uint64_t>(code) & field_mask(spec.length);
  return out;
}

template <typename S>
PhysicalSignal<S> decode_signal(const SignalSpec& spec, std::uint64_t raw) {
  PhysicalSignal<S> out;
  const std::int64_t code =
      spec.is_signed ? sign_extend(raw, spec.length) : static_cast<std::int64_t>(raw & field_mask(spec.length));
  if (!code_in_range(spec, code)) {
    out.status = SignalStatus::out_of_range;
    return out;
  }
  if constexpr (kIsSignalCode<S>) {
    out.value = SignalCode{code};
  } else {
    out.value = static_cast<S>(static_cast<double>(code) * spec.factor + spec.offset);
  }
  return out;
}

}  // namespace vservo::protocol
