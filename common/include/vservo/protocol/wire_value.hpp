// Signal K of catalogue message M read from, or written to, a receiver's or sender's signal values
// (SignalValues<WireScalar<S>>, signal_code.hpp) as the scalar S or as an integer.
//
// Floating-point S keeps the physical values: reading is the value itself, as before. An exact
// (fixed-point) S keeps the codes, and converts each signal with integer arithmetic alone, its
// factor known when the catalogue is compiled: a factor 2^e is a rounded shift of the code, a
// factor 1/n (n an integer: 1e-4, 1e-3, …) a rounded division, and the inverse for sending. The
// integer signals (counters, enumerations, session halves: factor 1, no offset) are read and
// written as integers, whatever S can hold.
#pragma once

#include <cstdint>

#include "vservo/fixed/fixed_point.hpp"
#include "vservo/protocol/frame_codec.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/signal_code.hpp"

namespace vservo::protocol {

namespace detail {

constexpr const SignalSpec& spec_of(MessageIndex m, int k) { return message(m).signals[k]; }

// e with factor = 2^e exactly, or kNoBinaryExponent.
inline constexpr int kNoBinaryExponent = 1000;
constexpr int exact_binary_exponent(double factor) {
  int e = 0;
  while (factor < 1.0 && e > -64) {
    factor *= 2.0;
    --e;
  }
  while (factor > 1.0 && e < 64) {
    factor /= 2.0;
    ++e;
  }
  return factor == 1.0 ? e : kNoBinaryExponent;
}

// n with factor = 1/n exactly (as double rounds both), or 0.
constexpr std::int64_t exact_inverse(double factor) {
  if (!(factor > 0.0) || factor >= 1.0) return 0;
  const auto n = static_cast<std::int64_t>(1.0 / factor);  // truncated: n or n + 1
  if (1.0 / static_cast<double>(n) == factor) return n;
  return 1.0 / static_cast<double>(n + 1) == factor ? n + 1 : 0;
}

// round(a / b), b > 0, ties away from zero.
constexpr std::int64_t rounded_quotient(std::int64_t a, std::int64_t b) {
  return a >= 0 ? (a + b / 2) / b : -((-a + b / 2) / b);
}

// raw · 2^s for either sign of s, rounded.
constexpr std::int64_t shifted(std::int64_t raw, int s) {
  return s >= 0 ? fixed::detail::scale_up(raw, s) : fixed::detail::round_shift(raw, -s);
}

template <typename S, MessageIndex M, int K>
S from_code(std::int64_t code) {
  constexpr SignalSpec spec = spec_of(M, K);
  static_assert(spec.offset == 0.0, "codes with an offset are not converted in fixed point");
  constexpr int e = exact_binary_exponent(spec.factor);
  constexpr std::int64_t n = exact_inverse(spec.factor);
  static_assert(e != kNoBinaryExponent || n != 0, "the factor is 2^e or 1/n");
  if constexpr (e != kNoBinaryExponent) {
    return S::from_raw(shifted(code, e + S::kFractionBits));
  } else {
    return S::from_raw(rounded_quotient(fixed::detail::scale_up(code, S::kFractionBits), n));
  }
}

template <typename S, MessageIndex M, int K>
std::int64_t to_code(S value) {
  constexpr SignalSpec spec = spec_of(M, K);
  static_assert(spec.offset == 0.0, "codes with an offset are not converted in fixed point");
  constexpr int e = exact_binary_exponent(spec.factor);
  constexpr std::int64_t n = exact_inverse(spec.factor);
  static_assert(e != kNoBinaryExponent || n != 0, "the factor is 2^e or 1/n");
  if constexpr (e != kNoBinaryExponent) {
    return shifted(value.raw(), -(e + S::kFractionBits));
  } else {
    return fixed::detail::round_shift(std::int64_t{value.raw()} * n, S::kFractionBits);
  }
}

template <MessageIndex M, int K>
constexpr void require_integer_signal() {
  constexpr SignalSpec spec = spec_of(M, K);
  static_assert(spec.factor == 1.0 && spec.offset == 0.0, "an integer signal: factor 1, no offset");
}

}  // namespace detail

// Signal K of message M as S.
template <typename S, MessageIndex M, int K>
S signal_value(const SignalValues<WireScalar<S>>& v) {
  if constexpr (kIsSignalCode<WireScalar<S>>) {
    return detail::from_code<S, M, K>(v[K].code);
  } else {
    return v[K];
  }
}

// Integer signal K of message M (factor 1: the code is the value).
template <typename S, MessageIndex M, int K>
std::int64_t signal_integer(const SignalValues<WireScalar<S>>& v) {
  detail::require_integer_signal<M, K>();
  if constexpr (kIsSignalCode<WireScalar<S>>) {
    return v[K].code;
  } else {
    return static_cast<std::int64_t>(v[K]);
  }
}

template <typename S, MessageIndex M, int K>
void set_signal_value(SignalValues<WireScalar<S>>& v, S value) {
  if constexpr (kIsSignalCode<WireScalar<S>>) {
    v[K] = SignalCode{detail::to_code<S, M, K>(value)};
  } else {
    v[K] = value;
  }
}

template <typename S, MessageIndex M, int K>
void set_signal_integer(SignalValues<WireScalar<S>>& v, std::int64_t value) {
  detail::require_integer_signal<M, K>();
  if constexpr (kIsSignalCode<WireScalar<S>>) {
    v[K] = SignalCode{value};
  } else {
    v[K] = static_cast<S>(value);
  }
}

}  // namespace vservo::protocol
