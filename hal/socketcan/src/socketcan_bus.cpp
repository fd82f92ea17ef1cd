#include "vservo/hal/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>

namespace vservo::hal {

namespace {

std::uint64_t clock_us(clockid_t id) {
  timespec t{};
  clock_gettime(id, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000U + static_cast<std::uint64_t>(t.tv_nsec) / 1000U;
}

// SO_TIMESTAMP stamps with CLOCK_REALTIME; the HAL's contract (and the controller's clock,
// PosixClock) is CLOCK_MONOTONIC. The frame's age is the same on both clocks, so the stamp moves
// by their present offset (a realtime step between the two reads shifts it by that step: rare,
// and the controller clamps stamps from the future to the drain time).
std::uint64_t monotonic_from_realtime_us(std::uint64_t realtime_us) {
  const std::uint64_t real_now = clock_us(CLOCK_REALTIME);
  const std::uint64_t mono_now = clock_us(CLOCK_MONOTONIC);
  const std::uint64_t age = real_now > realtime_us ? real_now - realtime_us : 0U;
  return mono_now > age ? mono_now - age : 0U;
}

}  // namespace

SocketCanBus::~SocketCanBus() { close(); }

void SocketCanBus::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SocketCanBus::fail(const std::string& what) {
  error_ = what + ": " + std::strerror(errno);
  close();
  return false;
}

bool SocketCanBus::open(const std::string& interface, const SocketCanOptions& options) {
  close();
  options_ = options;
  state_ = BusState::error_active;
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    error_ = "invalid CAN interface name '" + interface + "'";
    return false;
  }
  if (options.send_fd && !options.fd_frames) {
    error_ = "send_fd needs fd_frames";
    return false;
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) return fail("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) return fail("no CAN interface '" + interface + "'");

  const int on = 1;
  if (setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) != 0) return fail("SO_TIMESTAMP");
  if (options.fd_frames && setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
    return fail("CAN_RAW_FD_FRAMES");
  }
  if (options.receive_own && setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof on) != 0) {
    return fail("CAN_RAW_RECV_OWN_MSGS");
  }
  if (options.error_frames) {
    const can_err_mask_t mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED;
    if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof mask) != 0) return fail("CAN_RAW_ERR_FILTER");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  // The socket API takes every address family as sockaddr*: the cast is its calling convention.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast)
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return fail("bind to '" + interface + "'");
  }
  error_.clear();
  return true;
}

SendStatus SocketCanBus::do_send(const CanFrame& frame) {
  if (fd_ < 0) return SendStatus::io_error;
  ssize_t written = 0;
  std::size_t size = 0;
  if (options_.send_fd) {
    canfd_frame out{};
    out.can_id = frame.id;
    out.len = frame.length;
    out.flags = CANFD_BRS;
    std::memcpy(out.data, frame.data.data(), frame.length);
    size = sizeof out;
    written = ::write(fd_, &out, size);
  } else {
    can_frame out{};
    out.can_id = frame.id;
    // Linux declares len in a union with its deprecated alias can_dlc; there is no other way to set it.
    out.len = frame.length;  // NOLINT(cppcoreguidelines-pro-type-union-access)
    std::memcpy(out.data, frame.data.data(), frame.length);
    size = sizeof out;
    written = ::write(fd_, &out, size);
  }
  if (written == static_cast<ssize_t>(size)) return SendStatus::ok;
  if (written < 0 && (errno == EAGAIN || errno == ENOBUFS)) return SendStatus::queue_full;
  if (written < 0 && errno == ENETDOWN) return SendStatus::bus_off;
  return SendStatus::io_error;
}

bool SocketCanBus::do_receive(ReceivedFrame& out) {
  if (fd_ < 0) return false;
  for (;;) {
    canfd_frame frame{};
    iovec io{&frame, sizeof frame};
    std::array<char, CMSG_SPACE(sizeof(timeval))> control{};
    msghdr message{};
    message.msg_iov = &io;
    message.msg_iovlen = 1;
    message.msg_control = control.data();
    message.msg_controllen = control.size();
    const ssize_t got = recvmsg(fd_, &message, 0);
    if (got < 0) return false;  // EAGAIN: nothing pending (other errors look the same to the loop)

    if ((frame.can_id & CAN_ERR_FLAG) != 0) {
      ++mutable_counters().error_frames;
      state_ = bus_state_after_error_frame(state_, frame.can_id, frame.data);
      continue;
    }
    const bool classic = got == static_cast<ssize_t>(CAN_MTU);
    const bool fd = got == static_cast<ssize_t>(CANFD_MTU);
    // Extended identifiers, remote frames and FD payloads above 8 bytes are nothing vservo sends.
    if ((!classic && !fd) || (frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0 || frame.len > 8) {
      ++mutable_counters().dropped;
      continue;
    }
    out.frame.id = static_cast<std::uint16_t>(frame.can_id & CAN_SFF_MASK);
    out.frame.length = frame.len;
    out.frame.data = {};
    std::memcpy(out.frame.data.data(), frame.data, frame.len);
    out.timestamp_us = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        out.timestamp_us = monotonic_from_realtime_us(static_cast<std::uint64_t>(tv.tv_sec) * 1000000U +
                                                      static_cast<std::uint64_t>(tv.tv_usec));
      }
    }
    return true;
  }
}

BusState bus_state_after_error_frame(BusState current, std::uint32_t can_id, const std::uint8_t* data) {
  if ((can_id & CAN_ERR_BUSOFF) != 0) return BusState::bus_off;
  if ((can_id & CAN_ERR_RESTARTED) != 0) return BusState::error_active;
  if ((can_id & CAN_ERR_CRTL) != 0) {
    // The kernel's flags are int macros: tested as unsigned, the byte is not promoted to int.
    constexpr unsigned kPassive = unsigned{CAN_ERR_CRTL_RX_PASSIVE} | unsigned{CAN_ERR_CRTL_TX_PASSIVE};
    constexpr auto kActive = unsigned{CAN_ERR_CRTL_ACTIVE};
    const unsigned crtl = data[1];
    if ((crtl & kPassive) != 0U) return BusState::error_passive;
    if ((crtl & kActive) != 0U) return BusState::error_active;
  }
  return current;
}

bool SocketCanBus::do_set_filters(const CanFilter* filters, std::size_t count) {
  if (fd_ < 0) return false;
  std::array<can_filter, kMaxCanFilters> kernel{};
  for (std::size_t k = 0; k < count; ++k) {
    kernel[k].can_id = filters[k].id;
    // Match standard frames only: the EFF bit in the mask makes extended frames never match.
    kernel[k].can_mask = filters[k].mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  if (count == 0) {  // accept everything again
    kernel[0].can_id = 0;
    kernel[0].can_mask = 0;
    count = 1;
  }
  return setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kernel.data(),
                    static_cast<socklen_t>(count * sizeof(can_filter))) == 0;
}

bool socketcan_available(const std::string& interface) {
  SocketCanBus bus;
  return bus.open(interface);
}

}  // namespace vservo::hal
