// The acceptance filters are CanBus's (can_bus.hpp), so every backend filters alike: the same cases
// run over each backend that can run here — the loopback bus, SLCAN over a scripted serial port,
// the lockstep bus of the Linux port and the replay of a log. Each rig feeds the backend the
// frames of one script (as a peer node, an SLCAN host, the socket or the recording would) and
// `arrive(n)` makes the next n of them arrive.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scripted_serial_port.hpp"
#include "vservo/hal/loopback_bus.hpp"
#include "vservo/hal/replay_bus.hpp"
#include "vservo/hal/simulated_clock.hpp"
#include "vservo/hal/slcan_bus.hpp"
#include "vservo/hal/slcan_codec.hpp"
#include "vservo/ports/linux/lockstep_bus.hpp"
#include "vservo/ports/linux/recording_bus.hpp"

using namespace vservo;
using hal::CanBus;
using hal::CanFilter;
using hal::ReceivedFrame;
using Ids = std::vector<std::uint16_t>;

namespace {

protocol::CanFrame frame_with_id(std::uint16_t id) {
  protocol::CanFrame f;
  f.id = id;
  f.length = 1;
  f.data[0] = static_cast<std::uint8_t>(id & 0xFFU);
  return f;
}

// Receives until the bus has nothing more.
Ids receive_all(CanBus& bus) {
  Ids ids;
  ReceivedFrame r;
  while (bus.receive(r)) ids.push_back(r.frame.id);
  return ids;
}

// Another node on an in-memory bus sends the frames.
struct LoopbackRig {
  explicit LoopbackRig(Ids script) : script_(std::move(script)) {}
  CanBus& bus() { return node_; }
  std::size_t queued() const { return node_.pending(); }
  void arrive(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) peer_.send(frame_with_id(script_.at(next_++)));
  }

 private:
  Ids script_;
  std::size_t next_ = 0;
  hal::SimulatedClock clock_;
  hal::LoopbackBus wire_{clock_};
  hal::LoopbackNode node_{wire_};
  hal::LoopbackNode peer_{wire_};
};

// A host (slcand) types the frames as `t` lines on an open channel.
struct SlcanRig {
  explicit SlcanRig(Ids script) : script_(std::move(script)) {
    port_.type("O\r");
    ReceivedFrame none;
    bus_.receive(none);  // opens the channel
  }
  CanBus& bus() { return bus_; }
  void arrive(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      char line[hal::kSlcanMaxLineLength + 1];
      const std::size_t length = hal::encode_slcan_frame(frame_with_id(script_.at(next_++)), line);
      port_.type(std::string(line, length));
    }
  }

 private:
  Ids script_;
  std::size_t next_ = 0;
  hal::SimulatedClock clock_;
  test::ScriptedPort port_;
  hal::SlcanBus bus_{port_, clock_};
};

// The frames come as the socket would give them (a replay pushes them the same way).
struct LockstepRig {
  explicit LockstepRig(Ids script) : script_(std::move(script)) {}
  CanBus& bus() { return bus_; }
  std::size_t queued() const { return bus_.queued(); }
  void arrive(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) bus_.push_frame(ReceivedFrame{frame_with_id(script_.at(next_++)), 0});
  }

 private:
  Ids script_;
  std::size_t next_ = 0;
  linux_port::RecordingBus socket_;
  linux_port::LockstepBus bus_{socket_, -1};
};

// A recording of the script, one frame a millisecond; a frame arrives when its time comes.
struct ReplayRig {
  explicit ReplayRig(const Ids& script) : bus_(recording(script), clock_, kStartUs) {}
  CanBus& bus() { return bus_; }
  void arrive(std::size_t n) {
    next_ += n;
    if (n > 0) clock_.set(kStartUs + 1000U * (next_ - 1));
  }

 private:
  static constexpr std::uint64_t kStartUs = 1000;
  static std::vector<ReceivedFrame> recording(const Ids& script) {
    std::vector<ReceivedFrame> frames;
    for (std::size_t k = 0; k < script.size(); ++k) frames.push_back({frame_with_id(script[k]), 5000000U + 1000U * k});
    return frames;
  }
  std::size_t next_ = 0;
  hal::SimulatedClock clock_{0};
  hal::ReplayBus bus_;
};

}  // namespace

TEMPLATE_TEST_CASE("can_filter_none_accepts_every_identifier", "", LoopbackRig, SlcanRig, LockstepRig, ReplayRig) {
  TestType rig({0x000, 0x100, 0x7FF});
  rig.arrive(3);
  CHECK(receive_all(rig.bus()) == Ids{0x000, 0x100, 0x7FF});
  CHECK(rig.bus().counters().received == 3);
}

TEMPLATE_TEST_CASE("can_filter_exact_identifier_accepts_only_it", "", LoopbackRig, SlcanRig, LockstepRig, ReplayRig) {
  TestType rig({0x0FF, 0x100, 0x101, 0x300, 0x100});
  const CanFilter only_0x100{0x100, 0x7FF};
  REQUIRE(rig.bus().set_filters(&only_0x100, 1));
  CHECK(rig.bus().accepts(0x100));
  CHECK_FALSE(rig.bus().accepts(0x101));
  rig.arrive(5);
  CHECK(receive_all(rig.bus()) == Ids{0x100, 0x100});
  CHECK(rig.bus().counters().received == 2);
}

TEMPLATE_TEST_CASE("can_filter_mask_selects_a_range_and_filters_add_up", "", LoopbackRig, SlcanRig, LockstepRig,
                   ReplayRig) {
  TestType rig({0x0FF, 0x100, 0x10F, 0x110, 0x200, 0x201, 0x20F});
  const CanFilter filters[] = {{0x100, 0x7F0}, {0x201, 0x7FF}};  // 0x100 … 0x10F, and 0x201
  REQUIRE(rig.bus().set_filters(filters, 2));
  rig.arrive(7);
  CHECK(receive_all(rig.bus()) == Ids{0x100, 0x10F, 0x201});
}

TEMPLATE_TEST_CASE("can_filter_mask_zero_accepts_everything", "", LoopbackRig, SlcanRig, LockstepRig, ReplayRig) {
  TestType rig({0x001, 0x555});
  const CanFilter any{0x123, 0x000};
  REQUIRE(rig.bus().set_filters(&any, 1));
  rig.arrive(2);
  CHECK(receive_all(rig.bus()) == Ids{0x001, 0x555});
}

TEMPLATE_TEST_CASE("can_filter_refused_sets_leave_the_filters_unchanged", "", LoopbackRig, SlcanRig, LockstepRig,
                   ReplayRig) {
  TestType rig({0x100, 0x101});
  const CanFilter only_0x100{0x100, 0x7FF};
  REQUIRE(rig.bus().set_filters(&only_0x100, 1));
  const CanFilter too_many[hal::kMaxCanFilters + 1]{};  // each would accept only identifier 0
  CHECK_FALSE(rig.bus().set_filters(too_many, hal::kMaxCanFilters + 1));
  CHECK_FALSE(rig.bus().set_filters(nullptr, 1));
  rig.arrive(2);
  CHECK(receive_all(rig.bus()) == Ids{0x100});
}

TEMPLATE_TEST_CASE("can_filter_cleared_accepts_everything_again", "", LoopbackRig, SlcanRig, LockstepRig, ReplayRig) {
  TestType rig({0x100, 0x101, 0x100, 0x101});
  const CanFilter only_0x100{0x100, 0x7FF};
  REQUIRE(rig.bus().set_filters(&only_0x100, 1));
  rig.arrive(2);
  CHECK(receive_all(rig.bus()) == Ids{0x100});
  REQUIRE(rig.bus().set_filters(nullptr, 0));
  rig.arrive(2);
  CHECK(receive_all(rig.bus()) == Ids{0x100, 0x101});
}

TEMPLATE_TEST_CASE("can_filter_applies_to_frames_that_arrived_before_it", "", LoopbackRig, SlcanRig, LockstepRig,
                   ReplayRig) {
  // Taken by the backend before the filters were set: receive() still returns only what they accept.
  TestType rig({0x100, 0x101, 0x102, 0x100});
  rig.arrive(4);
  const CanFilter only_0x100{0x100, 0x7FF};
  REQUIRE(rig.bus().set_filters(&only_0x100, 1));
  CHECK(receive_all(rig.bus()) == Ids{0x100, 0x100});
  CHECK(rig.bus().counters().received == 2);
}

TEMPLATE_TEST_CASE("can_filter_refused_frames_take_no_queue_space", "", LoopbackRig, LockstepRig) {
  TestType rig({0x300, 0x100, 0x301});
  const CanFilter only_0x100{0x100, 0x7FF};
  REQUIRE(rig.bus().set_filters(&only_0x100, 1));
  rig.arrive(3);
  CHECK(rig.queued() == 1);
  CHECK(rig.bus().counters().dropped == 0);
  CHECK(receive_all(rig.bus()) == Ids{0x100});
}
