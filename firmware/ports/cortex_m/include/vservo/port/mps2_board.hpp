// The board the controller images run on: QEMU's MPS2 (mps2-an500 for the Cortex-M7, mps2-an386 for
// the M4F, mps2-an385 for the M3: docs/target.md) and the line the SLCAN bus speaks on its UART0.
#pragma once

#include <cstdint>

namespace vservo::port {

// QEMU's MPS2 boards clock the core, SysTick and the APB peripherals at 25 MHz (hw/arm/mps2.c).
inline constexpr std::uint32_t kCoreHz = 25000000;
inline constexpr std::uint32_t kApbHz = 25000000;
// The CMSDK APB timers TIMER0 and TIMER1 (hw/arm/mps2.c; the AN385/AN386/AN500 memory maps).
inline constexpr std::uintptr_t kTimer0Base = 0x40000000u;
inline constexpr std::uintptr_t kTimer1Base = 0x40001000u;
// The SLCAN line's rate: the highest of the 16550 that slcand drives on the VM's side (docs/hil.md).
inline constexpr std::uint32_t kSlcanBaud = 115200;

}  // namespace vservo::port
