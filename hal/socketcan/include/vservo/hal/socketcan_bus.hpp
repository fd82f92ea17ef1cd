// Linux SocketCAN backend (kernel Documentation/networking/can.rst): a non-blocking CAN_RAW socket
// bound to one interface (can0, vcan0, slcan0), kernel acceptance filters (CAN_RAW_FILTER),
// receive timestamps (SO_TIMESTAMP), error frames (CAN_RAW_ERR_FILTER) turned into the bus state,
// and optionally CAN FD framing (CAN_RAW_FD_FRAMES): FD frames of up to 8 bytes are received as
// classic ones, and frames may be sent as FD frames with bit-rate switching (shorter on the wire
// at a higher data rate); the protocol itself never needs more than 8 bytes.
#pragma once

#include <cstdint>
#include <string>

#include "vservo/hal/can_bus.hpp"

namespace vservo::hal {

struct SocketCanOptions {
  bool fd_frames = false;    // accept CAN FD frames (payloads above 8 bytes are dropped and counted)
  bool send_fd = false;      // send CAN FD frames with bit-rate switch (needs fd_frames and an FD bus)
  bool receive_own = false;  // also receive the frames this socket sends (CAN_RAW_RECV_OWN_MSGS)
  bool error_frames = true;  // subscribe to controller error frames (bus state)
};

class SocketCanBus final : public CanBus {
 public:
  SocketCanBus() = default;
  ~SocketCanBus() override;
  // It owns the socket: a copy would close it twice.
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // Opens and binds the socket. False with error() describing why (no such interface, no CAN
  // support in the kernel, permissions).
  bool open(const std::string& interface, const SocketCanOptions& options = {});
  void close();
  bool is_open() const { return fd_ >= 0; }
  const std::string& error() const { return error_; }
  // The socket, for poll()/select() in a process's event loop.
  int native_handle() const { return fd_; }

 private:
  SendStatus do_send(const CanFrame& frame) override;
  bool do_receive(ReceivedFrame& out) override;
  bool do_set_filters(const CanFilter* filters, std::size_t count) override;
  BusState do_state() const override { return state_; }

  bool fail(const std::string& what);

  int fd_ = -1;
  SocketCanOptions options_{};
  BusState state_ = BusState::error_active;
  std::string error_;
};

// The bus state after an error frame (linux/can/error.h): bus-off and restart are error classes in
// the identifier, controller problems (error passive, back to error active) are in data[1].
BusState bus_state_after_error_frame(BusState current, std::uint32_t can_id, const std::uint8_t* data);

// Whether this machine can open a CAN_RAW socket on `interface` at all (tests skip, not pass,
// where it cannot: this project's CI kernels have no CAN, see docs/hil.md).
bool socketcan_available(const std::string& interface);

}  // namespace vservo::hal
