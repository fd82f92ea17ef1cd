#!/usr/bin/env bash
# Installs every Debian 12 package vservo needs to build, run and test.
# Idempotent and non-interactive; run as root (or through sudo) on a fresh machine.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git
  # the compiler cache (CMakeLists.txt: compilers run through it when it is installed)
  ccache
  # libraries: Eigen (fixed-size, everywhere), OpenCV (host and sim only), Catch2 v2 (tests)
  libeigen3-dev libopencv-dev catch2
  # the bus's AES-128-CMAC: Mbed TLS's AES (the host links libmbedcrypto; the cross builds compile
  # the same library's source, fetched below) and dpkg-source to unpack that source
  libmbedtls-dev dpkg-dev
  # the command-line tool tests are Python scripts (standard library only), and the HIL captures'
  # analysis checks the bus's MACs with Python's own AES-CMAC (tests/hil/sample_authentication.py)
  python3 python3-cryptography
  # the fuzzers (scripts/fuzz.sh): clang with its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
  # cross builds (toolchains/): bare-metal Cortex-M with newlib and its libstdc++, QEMU's MPS2
  # machines to run the images, the aarch64 Linux cross compiler for the linux port and QEMU's
  # user-mode emulator to run its vs-controller (scripts/test.sh)
  gcc-arm-none-eabi binutils-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  qemu-system-arm g++-aarch64-linux-gnu qemu-user-static
  # static analysis (scripts/static-analysis.sh, docs/static-analysis.md)
  clang-tidy cppcheck
  # the HIL tests (tests/hil, docs/hil.md): a VM with a real SocketCAN vcan0 where this kernel has no
  # CAN — QEMU for x86-64, a busybox initramfs (cpio packs it, kmod's modinfo checks module
  # dependencies, xz unpacks compressed modules) — and can-utils
  qemu-system-x86 busybox-static cpio kmod xz-utils can-utils
)

if [ "$(id -u)" -ne 0 ]; then
  exec sudo --preserve-env=DEBIAN_FRONTEND "$0" "$@"
fi

export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The caches that outlive a checkout, so that a clean clone (the CI's) reuses the previous run's work:
# ccache's objects (CMakeLists.txt) and the static analysis's clean results
# (scripts/static-analysis.sh). Both are optional: a build without them does all the work.
mkdir -p /var/cache/vservo/ccache /var/cache/vservo/lint

# Mbed TLS's source, for the cross builds (common/CMakeLists.txt): Debian's source package of the
# version the host links, from a deb-src entry of the same archive, unpacked into a cache. The
# Cortex-M and aarch64 images compile its aes.c, so every build runs the same AES.
mbedtls_cache=/var/cache/vservo/mbedtls
mbedtls_version=$(dpkg-query -W -f='${source:Upstream-Version}' libmbedtls-dev)
if [ -f "${mbedtls_cache}/mbedtls-${mbedtls_version}/library/aes.c" ]; then
  echo "setup: Mbed TLS ${mbedtls_version} source already in ${mbedtls_cache}"
else
  echo "setup: fetching Debian's mbedtls ${mbedtls_version} source into ${mbedtls_cache}"
  src_list=/etc/apt/sources.list.d/vservo-deb-src.sources
  if ! apt-get source --print-uris -q mbedtls >/dev/null 2>&1; then
    cat >"${src_list}" <<'SOURCES'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
    apt-get update -q
  fi
  mkdir -p "${mbedtls_cache}"
  rm -rf "${mbedtls_cache}/partial"
  mkdir "${mbedtls_cache}/partial"
  chown _apt "${mbedtls_cache}/partial" 2>/dev/null || true
  (cd "${mbedtls_cache}/partial" && apt-get source -q "mbedtls=$(dpkg-query -W -f='${source:Version}' libmbedtls-dev)")
  rm -rf "${mbedtls_cache}/mbedtls-${mbedtls_version}"
  mv "${mbedtls_cache}/partial/mbedtls-${mbedtls_version}" "${mbedtls_cache}/"
  rm -rf "${mbedtls_cache}/partial"
fi

# The HIL VM's kernel (tests/hil/with_vcan.sh): Debian's stock kernel, the version linux-image-amd64
# depends on, downloaded and unpacked with dpkg -x into a cache. Nothing is installed: the host's
# /boot and module tree stay as they are.
vm_kernel_cache=/var/cache/vservo/vm-kernel
kernel_package() {
  apt-cache depends linux-image-amd64 2>/dev/null | awk '$1 == "Depends:" && $2 ~ /^linux-image-/ {print $2; exit}'
}
kernel_pkg=$(kernel_package)
if [ -z "${kernel_pkg}" ]; then
  apt-get update -q
  kernel_pkg=$(kernel_package)
fi
[ -n "${kernel_pkg}" ] || { echo "setup: apt knows no linux-image-amd64: cannot fetch the HIL VM kernel" >&2; exit 1; }
kernel_dir="${vm_kernel_cache}/${kernel_pkg#linux-image-}"
if [ -f "${kernel_dir}/.complete" ]; then
  echo "setup: HIL VM kernel ${kernel_pkg} already in ${kernel_dir}"
else
  echo "setup: fetching the HIL VM kernel ${kernel_pkg} into ${kernel_dir}"
  work=$(mktemp -d)
  trap 'rm -rf "${work}"' EXIT
  # apt downloads as its sandbox user, who needs to own the directory.
  chown _apt "${work}" 2>/dev/null || true
  (cd "${work}" && apt-get download -q "${kernel_pkg}")
  mkdir -p "${vm_kernel_cache}"
  rm -rf "${kernel_dir}.partial"
  dpkg -x "${work}/${kernel_pkg}"_*.deb "${kernel_dir}.partial"
  dpkg-deb -f "${work}/${kernel_pkg}"_*.deb Package Version > "${kernel_dir}.partial/.complete"
  rm -rf "${kernel_dir}"
  mv "${kernel_dir}.partial" "${kernel_dir}"
fi
