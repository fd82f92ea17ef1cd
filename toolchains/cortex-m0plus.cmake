# Cortex-M0+ (ARMv6-M), no FPU: all floating point is software, and so are 32x32->64 multiplies
# and divisions (libgcc's __aeabi_lmul, __aeabi_idiv, __aeabi_ldivmod), which the fixed-point
# controller's Q11.20 arithmetic calls. QEMU 7.2 has no MPS2 board with an ARMv6-M core (its only
# one is the micro:bit's nRF51, 16 KiB of RAM, too little for the controller image), so the images
# run on mps2-an385's Cortex-M3: ARMv6-M's Thumb instructions are a subset of ARMv7-M's, executed
# alike, and the MPS2 memory map and peripherals are the port's (docs/target.md, "Cortex-M0+").
set(VSERVO_ARM_CPU_FLAGS "-mcpu=cortex-m0plus -mfloat-abi=soft")
set(VSERVO_QEMU_MACHINE mps2-an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
