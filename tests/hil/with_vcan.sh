#!/usr/bin/env bash
# Runs a command with a working, up SocketCAN vcan0: natively where the kernel has vcan, else in a
# QEMU VM running Debian's stock kernel (see docs/hil.md). Exits with COMMAND's exit status.
set -euo pipefail

readonly no_environment=125 # no CAN environment could be made (bad usage, missing kernel, ...)
readonly timed_out=124      # as coreutils timeout
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
readonly here
# The modules the VM's /init insmods (tests/hil/vm/init), dependencies first.
# slcan: an SLCAN adapter on the 4th serial port (--serial-socket) becomes a CAN interface (slcand).
readonly vm_modules=(can can-raw can-dev slcan vcan virtio_ring virtio virtio_pci_modern_dev virtio_pci_legacy_dev
  virtio_pci netfs fscache 9pnet 9pnet_virtio 9p)
# The caller's variables the job script passes into the VM (others with --env NAME).
readonly passed_variables=(PATH HOME USER LOGNAME LANG LANGUAGE LC_ALL LC_CTYPE LC_NUMERIC TZ TERM
  PYTHONPATH PYTHONDONTWRITEBYTECODE LD_LIBRARY_PATH ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS)

usage() {
  cat <<'EOF'
usage: with_vcan.sh [--vm|--native|--auto] [--timeout SECONDS] [--env NAME]... [--serial-socket PATH]
                   --out DIR -- COMMAND [ARGS...]
       with_vcan.sh --check [--vm|--native|--auto]

Runs COMMAND with a working, up SocketCAN interface vcan0 and exits with its exit status.
  --auto       (default) natively if vcan0 exists or can be made (modprobe vcan: needs root),
               else in the VM
  --native     natively only
  --vm         in a QEMU VM (TCG) with Debian's stock kernel from scripts/setup.sh
  --timeout S  kill COMMAND (or the VM) after S seconds and exit 124 (default 600, 0: never)
  --env NAME   also pass the variable NAME into the VM (PATH, HOME, LANG, LC_*, TZ, PYTHONPATH,
               LD_LIBRARY_PATH, *SAN_OPTIONS and VSERVO_* always are)
  --serial-socket PATH
               (VM only) connect the guest's 4th serial port, /dev/ttyS3, to the Unix socket PATH
               (a listening QEMU chardev: the Cortex-M image's UART), for slcand to attach
  --out DIR    output directory, created if needed; in the VM the one directory COMMAND can write
               to besides the host's /tmp (the rest of the host root is read-only there), mounted
               at the same path
  --check      say which environment would be used, or why none can be made; change nothing
Exit status: COMMAND's; 124 on timeout; 125 when no CAN environment can be made.
Environment: VSERVO_VM_KERNEL_DIR (an unpacked kernel package, default the newest under
/var/cache/vservo/vm-kernel), VSERVO_VM_CACHE_DIR (where initramfs images are kept),
VSERVO_VM_SMP (vCPUs, default 2), VSERVO_VM_MEMORY (default 1536M).
EOF
}

say() { echo "with_vcan: $*" >&2; }
die() {
  say "$*"
  exit "${no_environment}"
}

# --- native ---------------------------------------------------------------------------------------

native_vcan_up() { ip link show dev vcan0 2>/dev/null | grep -q '[<,]UP[,>]'; }

# Why vcan0 cannot be had natively, or nothing when it can (without changing anything).
native_obstacle() {
  if ip link show dev vcan0 >/dev/null 2>&1; then
    native_vcan_up || [ "$(id -u)" -eq 0 ] || echo "vcan0 exists but is down, and bringing it up needs root"
  elif [ "$(id -u)" -ne 0 ]; then
    echo "no vcan0, and making one (modprobe vcan; ip link add dev vcan0 type vcan) needs root"
  elif ! modprobe -n vcan 2>/dev/null; then
    echo "no vcan0, and this kernel ($(uname -r)) has no vcan module"
  fi
}

native_make_vcan() {
  if ! ip link show dev vcan0 >/dev/null 2>&1; then
    modprobe vcan 2>/dev/null && ip link add dev vcan0 type vcan 2>/dev/null || return 1
  fi
  native_vcan_up || ip link set up dev vcan0 2>/dev/null
}

run_native() {
  say "running natively on vcan0 ($(uname -r))"
  local status=0
  if [ "${timeout_s}" -gt 0 ]; then
    timeout -k 10 "${timeout_s}" "${command[@]}" || status=$?
  else
    "${command[@]}" || status=$?
  fi
  if [ "${timeout_s}" -gt 0 ] && [ "${status}" -eq "${timed_out}" ]; then
    say "timed out after ${timeout_s} s: killed ${command[0]}"
  fi
  exit "${status}"
}

# --- VM: kernel and initramfs -----------------------------------------------------------------------

kernel_dir() {
  if [ -n "${VSERVO_VM_KERNEL_DIR:-}" ]; then
    echo "${VSERVO_VM_KERNEL_DIR}"
    return
  fi
  local stamp
  stamp=$(ls -d /var/cache/vservo/vm-kernel/*/.complete 2>/dev/null | sort -V | tail -n 1)
  [ -n "${stamp}" ] && dirname "${stamp}"
}

# Sets kdir, kver, vmlinuz, or prints why not and returns 1.
find_kernel() {
  kdir=$(kernel_dir) || true
  if [ -z "${kdir}" ]; then
    echo "no VM kernel in /var/cache/vservo/vm-kernel: run scripts/setup.sh (as root) to fetch Debian's"
    return 1
  fi
  vmlinuz=$(ls "${kdir}"/boot/vmlinuz-* 2>/dev/null | head -n 1)
  if [ -z "${vmlinuz}" ]; then
    echo "no boot/vmlinuz-* in the VM kernel directory ${kdir} (VSERVO_VM_KERNEL_DIR or scripts/setup.sh)"
    return 1
  fi
  kver=${vmlinuz##*/vmlinuz-}
  if [ ! -d "${kdir}/lib/modules/${kver}/kernel" ]; then
    echo "no lib/modules/${kver}/kernel in the VM kernel directory ${kdir}"
    return 1
  fi
}

vm_obstacle() {
  command -v qemu-system-x86_64 >/dev/null || {
    echo "qemu-system-x86_64 not found: run scripts/setup.sh (Debian package qemu-system-x86)"
    return
  }
  # The initramfs has no libc: Debian's dynamically linked busybox package would not start there.
  if [ ! -x /bin/busybox ] || ldd /bin/busybox >/dev/null 2>&1; then
    echo "no statically linked /bin/busybox: run scripts/setup.sh (Debian package busybox-static)"
    return
  fi
  command -v cpio >/dev/null || {
    echo "cpio not found: run scripts/setup.sh (Debian package cpio)"
    return
  }
  find_kernel || true
}

module_file() { find "${kdir}/lib/modules/${kver}/kernel" \( -name "$1.ko" -o -name "$1.ko.xz" \) -print -quit; }
module_builtin() { grep -q "/${1//[-_]/[-_]}\.ko\$" "${kdir}/lib/modules/${kver}/modules.builtin" 2>/dev/null; }

# Each module's dependencies must be loaded before it (or be built in): checked with modinfo.
check_module_order() {
  command -v modinfo >/dev/null || {
    say "modinfo not found (package kmod): module dependencies not checked"
    return 0
  }
  local loaded=" " m f dep
  for m in "${vm_modules[@]}"; do
    f=$(module_file "${m}")
    if [ -n "${f}" ]; then
      for dep in $(modinfo -F depends "${f}" | tr ',' ' '); do
        case "${loaded}" in *" ${dep//-/_} "*) continue ;; esac
        module_builtin "${dep}" || die "VM module ${m} needs ${dep}, which is neither built in nor loaded before it"
      done
    fi
    loaded="${loaded}${m//-/_} "
  done
}

# Prints the path of an initramfs for this kernel and /init, building it when its inputs changed.
initramfs() {
  local cache=${VSERVO_VM_CACHE_DIR:-}
  if [ -z "${cache}" ]; then
    cache=${XDG_CACHE_HOME:-${HOME}/.cache}/vservo/initramfs
    if [ -w /var/cache/vservo ]; then cache=/var/cache/vservo/initramfs; fi
  fi
  local files=("${here}/vm/init" /bin/busybox) m f
  for m in "${vm_modules[@]}"; do
    f=$(module_file "${m}")
    if [ -n "${f}" ]; then
      files+=("${f}")
    else
      module_builtin "${m}" || die "VM module ${m} is neither in ${kdir} nor built into ${kver}"
    fi
  done
  local key
  key=$( (echo "${kver}" && sha256sum "${files[@]}" | cut -d' ' -f1) | sha256sum | cut -c1-16)
  local image="${cache}/initramfs-${kver}-${key}.cpio.gz"
  if [ ! -f "${image}" ]; then
    check_module_order
    say "building the VM initramfs ${image}"
    mkdir -p "${cache}"
    local tree
    tree=$(mktemp -d)
    mkdir -p "${tree}/bin" "${tree}/modules"
    cp /bin/busybox "${tree}/bin/busybox"
    install -m 755 "${here}/vm/init" "${tree}/init"
    for f in "${files[@]:2}"; do
      m=$(basename "${f}")
      case "${f}" in
        *.xz) xz -dc "${f}" >"${tree}/modules/${m%.xz}" ;;
        *) cp "${f}" "${tree}/modules/${m}" ;;
      esac
    done
    (cd "${tree}" && find . | cpio -o -H newc --quiet | gzip -1) >"${image}.$$"
    mv "${image}.$$" "${image}"
    rm -rf "${tree}"
    # Images of older inputs for this kernel are of no further use.
    find "${cache}" -maxdepth 1 -name "initramfs-${kver}-*.cpio.gz" ! -name "${image##*/}" -delete
  fi
  echo "${image}"
}

# --- VM: the run ------------------------------------------------------------------------------------

# The job script: the caller's variables, working directory and command line, quoted for bash.
write_job() {
  local job="$1" name
  {
    echo '#!/bin/bash'
    echo '# Written by tests/hil/with_vcan.sh: runs COMMAND inside the VM, chrooted into the host root.'
    for name in "${passed_variables[@]}" "${extra_variables[@]}" $(compgen -e VSERVO_ || true); do
      [ -n "${!name+set}" ] && printf 'export %s=%q\n' "${name}" "${!name}"
    done
    printf 'cd -- %q || { echo "vm: working directory %q is not visible in the VM" >&2; exit 125; }\n' \
      "${PWD}" "${PWD}"
    printf 'exec'
    printf ' %q' "${command[@]}"
    echo
  } >"${job}"
}

run_vm() {
  local obstacle
  obstacle=$(vm_obstacle)
  [ -z "${obstacle}" ] || die "${obstacle}"
  find_kernel >/dev/null
  local image
  image=$(initramfs)
  local vm_dir="${out_dir}/vm"
  mkdir -p "${vm_dir}"
  rm -f "${vm_dir}/status" "${vm_dir}/status.partial" "${vm_dir}/started"
  printf '%s\n' "${out_dir}" >"${vm_dir}/out_dir"
  write_job "${vm_dir}/job.sh"
  local smp=${VSERVO_VM_SMP:-2}
  # QEMU writes COMMAND's streams into FIFOs relayed by cat: opening /dev/fd/1 itself would give
  # it a file offset of its own, and the caller's later writes to a redirected file would
  # overwrite what it wrote.
  relay_dir=$(mktemp -d)
  trap 'rm -rf "${relay_dir}"' EXIT
  mkfifo "${relay_dir}/stdout" "${relay_dir}/stderr"
  cat "${relay_dir}/stdout" &
  local relay_out=$!
  cat "${relay_dir}/stderr" >&2 &
  local relay_err=$!
  # Held open here too, so that the relays see their end only when QEMU and this script are done.
  exec 7>"${relay_dir}/stdout" 8>"${relay_dir}/stderr"
  say "booting Linux ${kver} in QEMU (TCG, ${smp} vCPUs); console in ${vm_dir}/console.log"
  # ttyS0: the kernel console (warnings and errors only); ttyS1, ttyS2: COMMAND's stdout and
  # stderr (tests/hil/vm/init). -accel tcg only: nested KVM hangs in SeaBIOS on these machines;
  # thread=multi runs one host thread per vCPU (MTTCG).
  # VSERVO_VM_QEMU: another QEMU binary or a wrapper (the runner's test of its retry uses one).
  local qemu=("${VSERVO_VM_QEMU:-qemu-system-x86_64}" -accel tcg,thread=multi -smp "${smp}" -m "${VSERVO_VM_MEMORY:-1536M}"
    -nodefaults -no-user-config -display none -no-reboot -nic none
    -kernel "${vmlinuz}" -initrd "${image}" -append "console=ttyS0 panic=-1 quiet loglevel=4"
    -chardev "file,id=console,path=${vm_dir}/console.log" -serial chardev:console
    -chardev "file,id=stdout,path=${relay_dir}/stdout" -serial chardev:stdout
    -chardev "file,id=stderr,path=${relay_dir}/stderr" -serial chardev:stderr
    -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap
    -virtfs "local,path=${out_dir//,/,,},mount_tag=out,security_model=none,multidevs=remap"
    -virtfs local,path=/tmp,mount_tag=hosttmp,security_model=none,multidevs=remap)
  # ttyS3: a serial line to another QEMU's UART (an SLCAN adapter, docs/hil.md); the other side
  # listens, so this one connects and fails at once when nothing is there.
  if [ -n "${serial_socket}" ]; then
    qemu+=(-chardev "socket,id=serial3,path=${serial_socket//,/,,}" -serial chardev:serial3)
  fi
  # The guest's clocks are real time: a vCPU thread that the host deschedules makes the free-running
  # cases miss their deadlines. As root the VM runs at a higher priority than the build jobs and
  # test processes around it, so those cases hold on a loaded machine too.
  if [ "$(id -u)" -eq 0 ]; then qemu=(nice -n -15 "${qemu[@]}"); fi
  if [ "${timeout_s}" -gt 0 ]; then qemu=(timeout -k 10 "${timeout_s}" "${qemu[@]}"); fi
  local status=0
  "${qemu[@]}" </dev/null 7>&- 8>&- &
  qemu_pid=$!
  # Stopped from outside (CTest's timeout, ^C): stop the VM too, and let the relays drain.
  trap 'kill -TERM "${qemu_pid}" 2>/dev/null; wait "${qemu_pid}"; exec 7>&- 8>&-; wait; exit 143' INT TERM HUP
  wait "${qemu_pid}" || status=$?
  exec 7>&- 8>&-
  wait "${relay_out}" "${relay_err}" || true
  trap - INT TERM HUP
  if [ "${timeout_s}" -gt 0 ] && [ "${status}" -eq "${timed_out}" ]; then
    say "timed out after ${timeout_s} s: killed the VM (console in ${vm_dir}/console.log)"
    exit "${timed_out}"
  fi
  if [ ! -f "${vm_dir}/status" ] && [ ! -f "${vm_dir}/started" ] && [ "${status}" -gt 128 ] && [ "${boot_attempt}" -eq 1 ]; then
    # QEMU itself died of a signal before the job started (seen once: exit 139 booting, under
    # ASan builds and another VM on the machine): an infrastructure failure, not the job's.
    # Retried once, and said so; a job that started is never run twice.
    say "INFRASTRUCTURE FAILURE: QEMU died (exit status ${status}) before the job started; booting once more"
    cp "${vm_dir}/console.log" "${vm_dir}/console.first-boot.log" 2>/dev/null || true
    boot_attempt=2
    rm -rf "${relay_dir}"
    run_vm
  fi
  if [ ! -f "${vm_dir}/status" ]; then
    say "the VM stopped (qemu exit status ${status}) without reporting COMMAND's exit status; its console:"
    sed 's/\x1b\[[0-9;?]*[a-zA-Z]//g' "${vm_dir}/console.log" | tail -n 20 >&2
    exit "${no_environment}"
  fi
  exit "$(cat "${vm_dir}/status")"
}

# --- main ---------------------------------------------------------------------------------------------

mode=auto
check=0
timeout_s=600
out_dir=
boot_attempt=1
extra_variables=()
serial_socket=
while [ $# -gt 0 ]; do
  case "$1" in
    --vm | --native | --auto) mode=${1#--} ;;
    --check) check=1 ;;
    --timeout)
      [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || die "--timeout needs a whole number of seconds"
      timeout_s=$2
      shift
      ;;
    --env)
      [ $# -ge 2 ] && [[ "$2" =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || die "--env needs a variable name"
      extra_variables+=("$2")
      shift
      ;;
    --serial-socket)
      [ $# -ge 2 ] && [ -S "$2" ] || die "--serial-socket needs the path of a listening Unix socket"
      serial_socket=$2
      shift
      ;;
    --out)
      [ $# -ge 2 ] || die "--out needs a directory"
      out_dir=$2
      shift
      ;;
    -h | --help)
      usage
      exit 0
      ;;
    --)
      shift
      break
      ;;
    *) die "unknown argument '$1' (--help for usage)" ;;
  esac
  shift
done

if [ "${check}" -eq 1 ]; then
  native=$(native_obstacle)
  vm=$(vm_obstacle)
  case "${mode}" in
    native) [ -z "${native}" ] && echo "native: vcan0" && exit 0 ;;
    vm) [ -z "${vm}" ] && find_kernel && echo "vm: Linux ${kver} from ${kdir}" && exit 0 ;;
    auto)
      [ -z "${native}" ] && echo "native: vcan0" && exit 0
      [ -z "${vm}" ] && find_kernel && echo "vm: Linux ${kver} from ${kdir}" && exit 0
      ;;
  esac
  echo "no CAN environment: ${native:+native: ${native}; }${vm:+vm: ${vm}}"
  exit "${no_environment}"
fi

[ $# -gt 0 ] || die "no COMMAND after -- (--help for usage)"
command=("$@")
[ -n "${out_dir}" ] || die "--out DIR is required"
case "${out_dir}${PWD}" in
  *$'\n'*) die "the output directory and the working directory may not contain newlines" ;;
esac
mkdir -p -- "${out_dir}" || die "cannot create the output directory ${out_dir}"
out_dir=$(cd -- "${out_dir}" && pwd -P)

if [ -n "${serial_socket}" ] && [ "${mode}" != vm ]; then
  die "--serial-socket needs --vm (the serial port is the VM's)"
fi
case "${mode}" in
  native)
    native_make_vcan || die "cannot use vcan0 natively: $(native_obstacle || true)"
    run_native
    ;;
  vm) run_vm ;;
  auto)
    if native_make_vcan; then run_native; fi
    say "no native vcan0 ($(native_obstacle)); using the VM"
    run_vm
    ;;
esac
