#include "vservo/host/dbc_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "vservo/hal/candump_log.hpp"
#include "vservo/protocol/bus_load.hpp"
#include "vservo/protocol/message_catalogue.hpp"
#include "vservo/protocol/message_frames.hpp"
#include "vservo/protocol/sample_authentication.hpp"
#include "vservo/protocol/wire_enums.hpp"

namespace vservo {

namespace {

using namespace protocol;

// The shortest decimal that reads back as the same double.
std::string number(double value) {
  char text[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

// Signals that travel in one frame of a multi-frame message (the E2E ones are in every frame).
bool multiplexed_signal(const SignalSpec& s) {
  return s.role == SignalRole::value || s.role == SignalRole::freshness || s.role == SignalRole::mac;
}

std::string multiplex_indicator(const MessageSpec& m, const SignalSpec& s) {
  if (s.role == SignalRole::multiplexor) return " M";
  if (m.multiplexed() && multiplexed_signal(s)) return " m" + std::to_string(s.mux);
  return "";
}

std::string signal_line(const MessageSpec& m, const SignalSpec& s) {
  return std::string(" SG_ ") + s.name + multiplex_indicator(m, s) + " : " + std::to_string(s.start) + "|" +
         std::to_string(s.length) + "@1" + (s.is_signed ? "-" : "+") + " (" + number(s.factor) + "," +
         number(s.offset) + ") [" + number(s.minimum) + "|" + number(s.maximum) + "] \"" + s.unit + "\" " +
         to_string(m.receiver) + "\n";
}

using ValueTable = std::vector<std::pair<int, std::string>>;

// Every value of a wire enumeration with its name.
template <typename Enum>
ValueTable enumeration(int maximum) {
  ValueTable t;
  for (int k = 0; k <= maximum; ++k) t.emplace_back(k, to_string(static_cast<Enum>(k)));
  return t;
}

// Enumerations by signal name, from wire_enums.hpp.
ValueTable value_table(const std::string& signal) {
  ValueTable t;
  if (signal == "CommandCode") {
    t = enumeration<CommandCode>(kMaxCommandCode);
  } else if (signal == "SupervisorState") {
    t = enumeration<SupervisorState>(kMaxSupervisorState);
  } else if (signal == "ServoMode") {
    t = enumeration<ServoMode>(kMaxServoMode);
  } else if (signal == "FaultCode") {
    t = enumeration<FaultCode>(kMaxFaultCode);
  } else if (signal == "TrackingState") {
    t = enumeration<TrackingState>(kMaxTrackingState);
  } else if (signal == "MomentKind") {
    t = {{kMomentKindDense, "dense region"}, {kMomentKindDiscrete, "discrete points"}};
  } else if (signal == "ObjectSymmetry") {
    t = {{0, "non-symmetric"}, {1, "centro-symmetric"}};
  } else if (signal == "InteractionModel") {
    t = {{0, "desired"}, {1, "current"}, {2, "mean"}};
  }
  return t;
}

}  // namespace

std::string catalogue_dbc() {
  std::string out =
      "VERSION \"vservo 1\"\n\n"
      "NS_ :\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\n"
      "BS_:\n\n"
      "BU_: Tracker Controller Host\n";
  for (const MessageSpec& m : kMessages) {
    out += "\nBO_ " + std::to_string(m.id) + " " + m.name + ": " + std::to_string(m.length) + " " +
           to_string(m.sender) + "\n";
    for (int k = 0; k < m.signal_count; ++k) out += signal_line(m, m.signals[k]);
  }
  out += "\n";
  for (const MessageSpec& m : kMessages) {
    out += "CM_ BO_ " + std::to_string(m.id) + " \"" + m.comment + "\";\n";
    for (int k = 0; k < m.signal_count; ++k) {
      out += "CM_ SG_ " + std::to_string(m.id) + " " + m.signals[k].name + " \"" + m.signals[k].comment + "\";\n";
    }
  }
  out += "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n";
  out += "BA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n";
  for (const MessageSpec& m : kMessages) {
    if (m.period_ms > 0)
      out += "BA_ \"GenMsgCycleTime\" BO_ " + std::to_string(m.id) + " " + std::to_string(m.period_ms) + ";\n";
  }
  for (const MessageSpec& m : kMessages) {
    for (int k = 0; k < m.signal_count; ++k) {
      const ValueTable t = value_table(m.signals[k].name);
      if (t.empty()) continue;
      out += "VAL_ " + std::to_string(m.id) + " " + m.signals[k].name;
      for (const auto& [value, name] : t) out += " " + std::to_string(value) + " \"" + name + "\"";
      out += " ;\n";
    }
  }
  return out;
}

std::string bus_load_table() {
  std::string out = "| mode | 50 Hz | 100 Hz | 200 Hz |\n|---|---|---|---|\n";
  for (const auto& [mode, name] :
       {std::pair{ServoMode::moments, "moment servo"}, std::pair{ServoMode::pose, "2½D pose servo"}}) {
    out += std::string("| ") + name;
    for (double rate : {50.0, 100.0, 200.0}) {
      char cell[32];
      std::snprintf(cell, sizeof cell, " | %.1f %%", 100.0 * worst_case_bus_load(mode, rate));
      out += cell;
    }
    out += " |\n";
  }
  return out;
}

std::string catalogue_markdown() {
  std::string out;
  for (const MessageSpec& m : kMessages) {
    char head[256];
    std::snprintf(head, sizeof head, "### %s — 0x%03X\n\n%s → %s, %u bytes%s, %s. %s.\n\n", m.name,
                  static_cast<unsigned>(m.id), to_string(m.sender), to_string(m.receiver),
                  static_cast<unsigned>(m.length),
                  m.multiplexed() ? (", " + std::to_string(m.frame_count) + " frames per sample").c_str() : "",
                  m.period_ms > 0 ? ("every " + std::to_string(m.period_ms) + " ms").c_str() : "on event", m.comment);
    out += head;
    out +=
        "| signal | frame | bits | type | resolution | range | unit | meaning |\n|---|---|---|---|---|---|---|---|\n";
    for (int k = 0; k < m.signal_count; ++k) {
      const SignalSpec& s = m.signals[k];
      const std::string frame = multiplexed_signal(s) && m.multiplexed() ? std::to_string(s.mux) : "all";
      out += "| " + std::string(s.name) + " | " + frame + " | " + std::to_string(s.start) + "–" +
             std::to_string(s.start + s.length - 1) + " | " + (s.is_signed ? "s" : "u") + std::to_string(s.length) +
             " | " + number(s.factor) + " | " + number(s.minimum) + " … " + number(s.maximum) + " | " + s.unit + " | " +
             s.comment + " |\n";
    }
    out += "\n";
  }
  return out;
}

std::string example_log() {
  std::string out =
      "# One sample of every message, as candump -l writes it; before each frame, the\n"
      "# physical values it carries (checked against the DBC by tests/tools/dbc_check.py).\n";
  std::uint64_t time_us = 1000000;
  // Authenticated messages carry real authenticators, with a key and a session of this example
  // only (key 00 01 … 0f, session 0x12345678).
  AesKey example_key{};
  for (std::size_t k = 0; k < example_key.size(); ++k) example_key[k] = static_cast<std::uint8_t>(k);
  SecureChannel channel(example_key);
  channel.set_session(0x12345678U);
  for (const MessageSpec& m : kMessages) {
    SignalValues<double> values{};
    for (int k = 0; k < m.signal_count; ++k) {
      const SignalSpec& s = m.signals[k];
      if (s.role != SignalRole::value) continue;
      // A value off the grid points of simple fractions, inside the range, exercising the sign.
      const double t = 0.1 + 0.8 * static_cast<double>((k * 37) % 101) / 100.0;
      double v = s.minimum + t * (s.maximum - s.minimum);
      if (s.factor == 1.0) v = static_cast<double>(static_cast<long long>(v));
      values[static_cast<std::size_t>(k)] = v;
    }
    EncodedSample sample = encode_sample(m, values, static_cast<std::uint8_t>(m.id % 16));
    const std::uint32_t freshness = 1000U + m.id;
    if (m.authenticated()) authenticate(m, sample.frames.data(), channel, freshness);
    for (int f = 0; f < sample.frame_count; ++f) {
      std::string comment = std::string("# ") + m.name + " frame " + std::to_string(f) + ":";
      for (int k = 0; k < m.signal_count; ++k) {
        const SignalSpec& s = m.signals[k];
        if (carried_in(s, m, f)) {
          comment += std::string(" ") + s.name + "=" + number(values[static_cast<std::size_t>(k)]);
        } else if ((s.role == SignalRole::freshness || s.role == SignalRole::mac) && s.mux == f) {
          const auto raw = read_bits(sample.frames[static_cast<std::size_t>(f)].data, s.start, s.length);
          comment += std::string(" ") + s.name + "=" + std::to_string(raw);
        }
      }
      out += comment + "\n";
      hal::ReceivedFrame frame{sample.frames[static_cast<std::size_t>(f)], time_us};
      out += hal::format_candump_line(frame, "vcan0") + "\n";
      time_us += 100;
    }
  }
  return out;
}

}  // namespace vservo
