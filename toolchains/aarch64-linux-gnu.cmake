# A Linux single-board controller (64-bit Arm, e.g. a Raspberry Pi 4/5 or an i.MX8) running the
# linux port: Debian's g++-aarch64-linux-gnu. Firmware-side code, the Linux HAL backends, the
# simulated arm and the linux port's vs-controller are built (VSERVO_BUILD_HOST defaults to OFF in a
# cross build: no OpenCV for the target); scripts/test.sh runs vs-controller with qemu-aarch64-static.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Eigen is header-only: the build machine's package serves every architecture.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
