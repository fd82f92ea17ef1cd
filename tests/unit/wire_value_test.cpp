// Signals read and written as a scalar through their integer codes (protocol/wire_value.hpp): for
// the fixed-point scalar a factor 2^e is a rounded shift and a factor 1/n a rounded division, both
// within ½ ulp of code · factor (closed form); sending rounds to the nearest code; the integer
// signals keep every 16-bit value, beyond what Q11.20 holds; floating point keeps the values.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "vservo/app/controller_scalar.hpp"
#include "vservo/protocol/wire_value.hpp"

using namespace vservo;
using namespace vservo::protocol;
using Q = app::FixedScalar;

namespace {

double ulp() { return std::ldexp(1.0, -Q::kFractionBits); }

}  // namespace

TEST_CASE("a_binary_factor_code_becomes_the_nearest_fixed_point_value_and_back") {
  SignalValues<SignalCode> v{};
  for (std::int64_t code : {std::int64_t{0}, std::int64_t{1}, std::int64_t{-1}, std::int64_t{123457},
                            std::int64_t{-8388607}, std::int64_t{8388607}}) {
    v[kPoseTx] = SignalCode{code};  // 2⁻²⁰ m
    const Q x = signal_value<Q, kObjectPose, kPoseTx>(v);
    CHECK(std::fabs(x.to_double() - static_cast<double>(code) * 0x1p-20) <= ulp() / 2);
    set_signal_value<Q, kObjectPose, kPoseTx>(v, x);
    CHECK(v[kPoseTx].code == code);
    v[kPoseTux] = SignalCode{code};  // 2⁻²¹ rad: half an ulp of Q11.20 per code, rounded
    const Q a = signal_value<Q, kObjectPose, kPoseTux>(v);
    CHECK(std::fabs(a.to_double() - static_cast<double>(code) * 0x1p-21) <= ulp() / 2);
  }
}

TEST_CASE("a_decimal_factor_code_becomes_the_nearest_fixed_point_value_and_back") {
  SignalValues<SignalCode> v{};
  for (std::int64_t code : {std::int64_t{0}, std::int64_t{1}, std::int64_t{7}, std::int64_t{5000}, std::int64_t{65535}}) {
    v[kGainZero] = SignalCode{code};  // 1e-3 /s
    const Q g = signal_value<Q, kSetGain, kGainZero>(v);
    CHECK(std::fabs(g.to_double() - static_cast<double>(code) * 1e-3) <= ulp() / 2);
    v[kMaxLinearSpeed] = SignalCode{code};  // 1e-4 m/s
    const Q speed = signal_value<Q, kSetLimits, kMaxLinearSpeed>(v);
    CHECK(std::fabs(speed.to_double() - static_cast<double>(code) * 1e-4) <= ulp() / 2);
  }
  SignalValues<SignalCode> out{};
  for (double vx : {0.0, 0.12345, -0.29999, 3.2767, -3.2767}) {
    set_signal_value<Q, kCameraVelocity, kVx>(out, Q(vx));
    CHECK(out[kVx].code == std::llround(Q(vx).to_double() / 1e-4));
  }
}

TEST_CASE("integer_signals_keep_every_16_bit_value_in_fixed_point_and_floating_point") {
  SignalValues<SignalCode> codes{};
  set_signal_integer<Q, kControllerHeartbeat, kHeartbeatSteps>(codes, 65535);
  CHECK(signal_integer<Q, kControllerHeartbeat, kHeartbeatSteps>(codes) == 65535);
  CHECK(codes[kHeartbeatSteps].code == 65535);
  SignalValues<double> values{};
  set_signal_integer<double, kControllerHeartbeat, kHeartbeatSteps>(values, 65535);
  CHECK(values[kHeartbeatSteps] == 65535.0);
  CHECK(signal_integer<double, kControllerHeartbeat, kHeartbeatSteps>(values) == 65535);
  set_signal_value<double, kCameraVelocity, kVx>(values, 0.125);
  CHECK(signal_value<double, kCameraVelocity, kVx>(values) == 0.125);
}

TEST_CASE("a_frame_of_codes_encodes_and_decodes_the_same_bytes_as_physical_values") {
  const MessageSpec& m = message(kControllerHeartbeat);
  SignalValues<double> physical{};
  physical[kHeartbeatState] = 1;
  physical[kHeartbeatSteps] = 40000;
  physical[kHeartbeatErrorNorm] = 0.0123;
  SignalValues<SignalCode> codes{};
  codes[kHeartbeatState] = SignalCode{1};
  codes[kHeartbeatSteps] = SignalCode{40000};
  codes[kHeartbeatErrorNorm] = SignalCode{123};
  CanFrame a, b;
  REQUIRE(encode_frame(m, 0, physical, 3, a) == FrameStatus::ok);
  REQUIRE(encode_frame(m, 0, codes, 3, b) == FrameStatus::ok);
  CHECK(a.data == b.data);
  SignalValues<SignalCode> back{};
  REQUIRE(decode_frame(m, a, back).status == FrameStatus::ok);
  CHECK(back[kHeartbeatSteps].code == 40000);
  CHECK(back[kHeartbeatErrorNorm].code == 123);
  codes[kHeartbeatState] = SignalCode{99};  // beyond the enumeration: refused, as a value would be
  CHECK(encode_frame(m, 0, codes, 3, b) == FrameStatus::out_of_range);
}
