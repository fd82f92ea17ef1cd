// libFuzzer target of the SLCAN codec and bus (hal/slcan): the fuzzed bytes are what a host writes
// to the adapter, parsed line by line (SlcanLineAssembler, parse_slcan_line) and fed through an
// SlcanBus on a serial port that replays them. Asserted (abort otherwise):
//  - a data-frame line is a classic standard frame, and its encoding (encode_slcan_frame, at most
//    kSlcanMaxLineLength + 1 characters) parses back to the same frame;
//  - the bus delivers exactly the data-frame lines that arrive while the channel is open and pass
//    its filters, in order, and answers every other line with CR, BEL or its version or status;
//  - every byte the bus writes is a line it may write: "z\r", "\r", "\a", V…, F… or a `t` line.
// Built with clang by scripts/fuzz.sh (the CTest test slcan_fuzz runs it for 30 s).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "check.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/hal/slcan_codec.hpp"

namespace {

using namespace vservo;

using vservo::fuzz::check;

// A serial line whose receive side is the fuzzed input and whose transmit side is recorded.
class ReplayPort final : public hal::SerialPort {
 public:
  ReplayPort(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  const std::string& written() const { return written_; }
  void clear_written() { written_.clear(); }

 private:
  bool do_read(std::uint8_t& byte) override {
    if (next_ == size_) return false;
    byte = data_[next_++];
    return true;
  }
  bool do_write(const std::uint8_t* bytes, std::size_t count) override {
    written_.append(bytes, bytes + count);
    return true;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t next_ = 0;
  std::string written_;
};

bool classic(const protocol::CanFrame& frame) {
  return frame.id <= protocol::kMaxStandardId && frame.length <= protocol::kMaxClassicLength;
}

void check_encoding(const protocol::CanFrame& frame) {
  char line[hal::kSlcanMaxLineLength + 1];
  const std::size_t n = hal::encode_slcan_frame(frame, line);
  check(n <= sizeof line && line[n - 1] == hal::kSlcanEnd);
  const hal::SlcanLine again = hal::parse_slcan_line(line, n - 1);
  check(again.kind == hal::SlcanLineKind::data_frame && again.frame == frame);
}

// What the bus should do with each line, by the protocol's rules (slcan_bus.hpp).
struct Expected {
  std::vector<protocol::CanFrame> frames;
};

Expected expected_of(const std::uint8_t* data, std::size_t size, const hal::CanFilter& filter) {
  Expected out;
  hal::SlcanLineAssembler assembler;
  bool open = false;
  for (std::size_t k = 0; k < size; ++k) {
    if (!assembler.push(static_cast<char>(data[k]))) continue;
    const hal::SlcanLine line = assembler.line();
    switch (line.kind) {
      case hal::SlcanLineKind::data_frame:
        check(classic(line.frame));
        check_encoding(line.frame);
        if (open && filter.accepts(line.frame.id)) out.frames.push_back(line.frame);
        break;
      case hal::SlcanLineKind::open: open = true; break;
      case hal::SlcanLineKind::close: open = false; break;
      case hal::SlcanLineKind::bitrate: check(line.bitrate_code <= 8); break;
      default: break;
    }
  }
  return out;
}

// Splits what the bus wrote into its replies; each must be one the adapter may send.
void check_replies(const std::string& written) {
  std::size_t k = 0;
  while (k < written.size()) {
    const char c = written[k];
    if (c == '\a' || c == '\r') {
      ++k;
      continue;
    }
    const std::size_t end = written.find('\r', k);
    check(end != std::string::npos);
    const std::string reply = written.substr(k, end + 1 - k);
    check(reply == "z\r" || reply == hal::SlcanBus::kVersionReply || reply == hal::SlcanBus::kStatusReply);
    k = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte chooses an acceptance filter (half the inputs: none), so that filtering is
  // exercised; the rest is the serial stream.
  const hal::CanFilter filter =
      (data[0] & 1U) != 0 ? hal::CanFilter{static_cast<std::uint16_t>(data[0] << 3U), 0x700} : hal::CanFilter{0, 0};
  const Expected expected = expected_of(data + 1, size - 1, filter);

  ReplayPort port(data + 1, size - 1);
  hal::SimulatedClock clock(1000);
  hal::SlcanBus bus(port, clock);
  check(bus.set_filters(&filter, 1));
  std::vector<protocol::CanFrame> received;
  hal::ReceivedFrame frame;
  while (bus.receive(frame)) {
    check(classic(frame.frame) && frame.timestamp_us == 1000);
    received.push_back(frame.frame);
  }
  check(received.size() == expected.frames.size());
  for (std::size_t k = 0; k < received.size(); ++k) check(received[k] == expected.frames[k]);
  check_replies(port.written());

  // What the bus sends goes out as a `t` line that parses back, while the channel is open.
  if (bus.is_open() && !received.empty()) {
    port.clear_written();
    check(bus.send(received.front()) == hal::SendStatus::ok);
    const hal::SlcanLine sent = hal::parse_slcan_line(port.written().data(), port.written().size() - 1);
    check(sent.kind == hal::SlcanLineKind::data_frame && sent.frame == received.front());
  }
  return 0;
}
