// A SerialPort test double: what a test types is what the device reads, byte by byte; what the
// device writes is collected for the test to take; writes can be told to fail.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>

#include "vservo/hal/serial_port.hpp"

namespace vservo::test {

struct ScriptedPort final : hal::SerialPort {
  std::deque<std::uint8_t> rx;
  std::string tx;
  bool fail_writes = false;
  void type(const std::string& text) { rx.insert(rx.end(), text.begin(), text.end()); }
  std::string take() { return std::exchange(tx, std::string()); }

 private:
  bool do_read(std::uint8_t& byte) override {
    if (rx.empty()) return false;
    byte = rx.front();
    rx.pop_front();
    return true;
  }
  bool do_write(const std::uint8_t* bytes, std::size_t count) override {
    if (fail_writes) return false;
    tx.append(reinterpret_cast<const char*>(bytes), count);
    return true;
  }
};

}  // namespace vservo::test
