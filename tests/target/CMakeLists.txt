# tests/target/: tests that run on the Cortex-M target under QEMU (label `target`).
#
# 1. The core's numerics unit tests — the host's tests/unit sources, compiled unchanged for the
#    target through a Catch2 subset (shim/catch2/catch.hpp) and run in qemu-system-arm with
#    semihosting: same assertions, same tolerances, on the target's compiler, libm and FPU.
# 2. The heap ban: probes that allocate must fail to link, naming the banned entry point.
# 3. The controller image: budgets of stack and size, and its replies to a recorded stream.
# 4. Instructions per controller step (step_bench, label bench too).
find_program(VSERVO_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
# The tests' own objects through the compiler cache (CMakeLists.txt): every target defined from here
# on, none of the images' or libraries' objects whose call graphs the stack check reads.
if(VSERVO_TARGET_TEST_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${VSERVO_TARGET_TEST_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VSERVO_TARGET_TEST_LAUNCHER})
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# One command line for every image: no display, semihosting on (console and exit status), the
# board of the toolchain file; the unit tests leave UART0 unconnected.
set(vservo_qemu_console -nographic -monitor none -semihosting-config enable=on,target=native)
set(VSERVO_QEMU_COMMAND ${VSERVO_QEMU_SYSTEM_ARM} -M ${VSERVO_QEMU_MACHINE} ${vservo_qemu_console})

# vservo_add_target_check(NAME [HEAP_BYTES n]): the tests' support (the Catch2 subset's runner and
# the test heap, test_heap.cpp's 1 MiB unless HEAP_BYTES says otherwise).
function(vservo_add_target_check name)
  cmake_parse_arguments(arg "" "HEAP_BYTES" "" ${ARGN})
  add_library(${name} OBJECT support/check.cpp support/test_heap.cpp)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/shim
    ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/sim/include)
  target_link_libraries(${name} PUBLIC vservo::core vservo::cortex_m)
  # newlib hides M_PI and friends under strict ISO C++ unless asked; glibc's g++ always asks.
  target_compile_definitions(${name} PUBLIC _GNU_SOURCE)
  if(arg_HEAP_BYTES)
    target_compile_definitions(${name} PRIVATE VSERVO_TEST_HEAP_BYTES=${arg_HEAP_BYTES})
  endif()
  vservo_warnings(${name})
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
endfunction()
vservo_add_target_check(vservo_target_check)

# vservo_add_target_test(NAME source [LIBS lib...] [QEMU_OPTIONS opt...] [QEMU command...]
#   [CHECK lib] [LINKER_SCRIPT file] [STACK bytes]): the host test source built as NAME.elf, run
# under QEMU (the board of the toolchain file unless QEMU gives another command line); its exit
# status (semihosting SYS_EXIT_EXTENDED) is the test's. The support library, the memory map and
# the stack are the MPS2 board's (vservo_target_check, mps2.ld, 64 KiB) unless given.
function(vservo_add_target_test name source)
  cmake_parse_arguments(arg "" "CHECK;LINKER_SCRIPT;STACK" "LIBS;QEMU_OPTIONS;QEMU" ${ARGN})
  if(NOT arg_CHECK)
    set(arg_CHECK vservo_target_check)
  endif()
  if(NOT arg_LINKER_SCRIPT)
    set(arg_LINKER_SCRIPT ${VSERVO_CORTEX_M_LINKER_SCRIPT})
  endif()
  # The deepest numerics test frames hold a few 14×6 double matrices per level: 64 KiB of stack.
  if(NOT arg_STACK)
    set(arg_STACK 0x10000)
  endif()
  if(NOT arg_QEMU)
    set(arg_QEMU ${VSERVO_QEMU_COMMAND})
  endif()
  vservo_add_image(${name} SOURCES ${source} LIBS ${arg_CHECK} ${arg_LIBS} LINKER_SCRIPT ${arg_LINKER_SCRIPT})
  # Test-case bodies are the host's: they may promote float to double (host warnings apply).
  vservo_warnings(${name})
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
  target_link_options(${name} PRIVATE "LINKER:--defsym=vservo_stack_size=${arg_STACK}")
  add_test(NAME target:${name} COMMAND ${arg_QEMU} ${arg_QEMU_OPTIONS} -serial null -kernel $<TARGET_FILE:${name}>)
  set_tests_properties(target:${name} PROPERTIES LABELS target TIMEOUT 300)
endfunction()

set(unit ${PROJECT_SOURCE_DIR}/tests/unit)
vservo_add_target_test(moment_set_target ${unit}/moment_set_test.cpp)
vservo_add_target_test(polygon_moments_target ${unit}/polygon_moments_test.cpp)
vservo_add_target_test(point_moments_target ${unit}/point_moments_test.cpp)
vservo_add_target_test(moment_interaction_target ${unit}/moment_interaction_test.cpp)
vservo_add_target_test(feature_interaction_target ${unit}/feature_interaction_test.cpp)
vservo_add_target_test(invariant_target ${unit}/invariant_test.cpp)
vservo_add_target_test(orientation_target ${unit}/orientation_test.cpp)
vservo_add_target_test(jacobi_svd_target ${unit}/jacobi_svd_test.cpp)
vservo_add_target_test(control_law_target ${unit}/control_law_test.cpp)
vservo_add_target_test(float_pipeline_target ${unit}/float_pipeline_test.cpp)
vservo_add_target_test(se3_target ${unit}/se3_test.cpp)
vservo_add_target_test(pose_servo_target ${unit}/pose_servo_test.cpp)
vservo_add_target_test(error_rate_estimator_target ${unit}/error_rate_estimator_test.cpp)
vservo_add_target_test(supervisor_target ${unit}/supervisor_test.cpp)
# The CAN protocol: the same bytes on the target (fixed point, CRC, E2E counters).
vservo_add_target_test(crc8_target ${unit}/crc8_test.cpp)
vservo_add_target_test(frame_codec_target ${unit}/frame_codec_test.cpp)
vservo_add_target_test(sample_assembler_target ${unit}/sample_assembler_test.cpp)
vservo_add_target_test(moment_codec_target ${unit}/moment_codec_test.cpp)
vservo_add_target_test(pose_codec_target ${unit}/pose_codec_test.cpp)

# The heap ban, shown to bite: each probe allocates one way and is linked as the image is
# (HEAP_FREE). The test builds it and passes only when the linker names the banned entry point as
# an undefined reference; a probe that linked would print no such line and fail the test. They
# build inside the build tree, so they take a lock: no two at once.
function(vservo_add_heap_probe name source banned_symbol)
  vservo_add_image(${name} SOURCES heap_probe/${source} HEAP_FREE)
  set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME target:heap_ban:${name}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  set_tests_properties(target:heap_ban:${name} PROPERTIES LABELS target RESOURCE_LOCK build_tree TIMEOUT 300
    PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_${banned_symbol}'")
endfunction()
vservo_add_heap_probe(heap_probe_new new_probe.cpp _Znwj)
vservo_add_heap_probe(heap_probe_vector vector_probe.cpp _Znwj)
vservo_add_heap_probe(heap_probe_malloc malloc_probe.cpp malloc)
vservo_add_heap_probe(heap_probe_nothrow_aligned nothrow_aligned_probe.cpp _ZnwjSt11align_val_tRKSt9nothrow_t)

# Stack and size of the controller image against the budgets of docs/target.md (parsed here, so
# that the document and the check cannot disagree).
set(budgets_doc ${PROJECT_SOURCE_DIR}/docs/target.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${budgets_doc})
file(STRINGS ${budgets_doc} budget_rows REGEX "^\\| `[a-z_]+_bytes` \\| [0-9]+ \\|")
foreach(row IN LISTS budget_rows)
  string(REGEX MATCH "^\\| `([a-z_]+_bytes)` \\| ([0-9]+) \\|" _ "${row}")
  set(budget_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
foreach(b stack_bytes flash_bytes ram_bytes)
  if(NOT DEFINED budget_${b})
    message(FATAL_ERROR "${budgets_doc}: no budget row for `${b}`")
  endif()
endforeach()

set(port_tools ${PROJECT_SOURCE_DIR}/firmware/ports/cortex_m/tools)
set(controller_objects
  ${CMAKE_BINARY_DIR}/firmware/ports/cortex_m/CMakeFiles/vservo_controller.dir
  ${CMAKE_BINARY_DIR}/firmware/ports/cortex_m/CMakeFiles/vservo_cortex_m.dir
  ${CMAKE_BINARY_DIR}/firmware/app ${CMAKE_BINARY_DIR}/firmware/core)
# Besides the budgeted total, the worst stack of the control step's parts (reported, not budgeted).
# The image's scalar (firmware/ports/cortex_m/include/vservo/port/image_scalar.hpp): fixed point on
# a core without an FPU.
if(VSERVO_ARM_CPU_FLAGS MATCHES "-mfloat-abi=soft")
  set(image_controller "vservo::app::Controller<vservo::fixed::Fixed<20> >")
else()
  set(image_controller "vservo::app::Controller<float>")
endif()
add_test(NAME target:stack_budget COMMAND ${Python3_EXECUTABLE} ${port_tools}/stack_budget.py
  --elf $<TARGET_FILE:vservo_controller> --objdump ${CMAKE_OBJDUMP} --budget ${budget_stack_bytes}
  "--function=${image_controller}::servo" "--function=${image_controller}::route"
  "--function=${image_controller}::publish" ${controller_objects})
# The check can fail: the same analysis against a budget below the measured worst case must.
add_test(NAME target:stack_budget_exceeded COMMAND ${Python3_EXECUTABLE} ${port_tools}/stack_budget.py
  --elf $<TARGET_FILE:vservo_controller> --objdump ${CMAKE_OBJDUMP} --budget 1024 ${controller_objects})
add_test(NAME target:size_budget COMMAND ${Python3_EXECUTABLE} ${port_tools}/size_budget.py
  --elf $<TARGET_FILE:vservo_controller> --size ${CMAKE_SIZE} --flash ${budget_flash_bytes} --ram ${budget_ram_bytes})
# The lockstep test image (docs/hil.md, "The Cortex-M image in the loop") within the same budgets:
# its 3 KiB frame queue and its trigger loop are what it adds.
add_test(NAME target:lockstep_stack_budget COMMAND ${Python3_EXECUTABLE} ${port_tools}/stack_budget.py
  --elf $<TARGET_FILE:vservo_controller_lockstep> --objdump ${CMAKE_OBJDUMP} --budget ${budget_stack_bytes}
  ${CMAKE_BINARY_DIR}/firmware/ports/cortex_m/CMakeFiles/vservo_controller_lockstep.dir
  ${CMAKE_BINARY_DIR}/firmware/ports/cortex_m/CMakeFiles/vservo_cortex_m.dir
  ${CMAKE_BINARY_DIR}/firmware/app ${CMAKE_BINARY_DIR}/firmware/core)
add_test(NAME target:lockstep_size_budget COMMAND ${Python3_EXECUTABLE} ${port_tools}/size_budget.py
  --elf $<TARGET_FILE:vservo_controller_lockstep> --size ${CMAKE_SIZE} --flash ${budget_flash_bytes} --ram ${budget_ram_bytes})
set_tests_properties(target:stack_budget target:stack_budget_exceeded target:size_budget target:lockstep_stack_budget
  target:lockstep_size_budget PROPERTIES LABELS target TIMEOUT 120)
set_tests_properties(target:stack_budget_exceeded PROPERTIES
  PASS_REGULAR_EXPRESSION "FAILED: [0-9]+ bytes exceed the budget of 1024")
# The catalogue's comments stay on the host (catalogue_prose.hpp): the image has its names, none of them.
add_test(NAME target:catalogue_prose_compiled_out COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/catalogue_prose_check.py --elf $<TARGET_FILE:vservo_controller> --objcopy ${CMAKE_OBJCOPY})
set_tests_properties(target:catalogue_prose_compiled_out PROPERTIES LABELS target TIMEOUT 60)

# The image fed the recorded stream over UART0 (SLCAN) commands what the host build commanded.
# A fixed-point image against the host's fixed-point controller on the same stream.
if(image_controller MATCHES "Fixed")
  set(replay_reference --fixed ${PROJECT_SOURCE_DIR}/tests/data/replay/moment_servo_float.log
    ${PROJECT_SOURCE_DIR}/tests/data/replay/moment_servo_fixed_velocities.txt)
else()
  set(replay_reference ${PROJECT_SOURCE_DIR}/tests/data/replay/moment_servo_float.log
    ${PROJECT_SOURCE_DIR}/tests/data/replay/moment_servo_float_velocities.txt)
endif()
add_test(NAME target:slcan_replay COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slcan_replay.py
  ${replay_reference}
  ${VSERVO_QEMU_COMMAND} -kernel $<TARGET_FILE:vservo_controller>)
set_tests_properties(target:slcan_replay PROPERTIES LABELS target TIMEOUT 300)

# The lockstep image as the controller of §2.2.1's closed loop over a real Linux CAN stack: its
# UART0 the HIL VM's slcan0 (slcand), vs-arm and vs-sim --can on it there, the host build's
# binaries from VSERVO_HOST_BIN_DIR (tests/hil/target_loop_test.py, docs/hil.md); its velocities
# checked against the host's controller in the image's scalar. Label hil_target only, left out of
# the presets' runs (it needs the host build and the VM): scripts/test.sh runs it by label, 1–4
# minutes under TCG depending on the machine's load.
# Registered when with_vcan.sh finds the VM (its kernel and qemu-system-x86_64).
set(VSERVO_HOST_BIN_DIR ${PROJECT_SOURCE_DIR}/build/bin CACHE PATH
  "The host build's executables (vs-sim, vs-arm, lockstep_replay) for the target's closed loop")
execute_process(COMMAND ${PROJECT_SOURCE_DIR}/tests/hil/with_vcan.sh --check --vm
  RESULT_VARIABLE vservo_vm_check OUTPUT_QUIET ERROR_QUIET)
if(vservo_vm_check EQUAL 0)
  if(image_controller MATCHES "Fixed")
    set(loop_scalar fixed)
  else()
    set(loop_scalar float)
  endif()
  add_test(NAME target:slcan_closed_loop COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/hil/target_loop_test.py
    --scalar ${loop_scalar} ${VSERVO_HOST_BIN_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slcan_closed_loop 900
    ${VSERVO_QEMU_COMMAND} -kernel $<TARGET_FILE:vservo_controller_lockstep>)
  set_tests_properties(target:slcan_closed_loop PROPERTIES LABELS hil_target RUN_SERIAL ON TIMEOUT 1000)
  # The free-running image in the same loop, its installation page programmed with a period the
  # line carries (docs/hil.md, "Free-running over slcand"): 250 ms, vs-arm's joints every 100 ms.
  add_test(NAME target:slcan_free_running COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/hil/target_loop_test.py
    --scalar ${loop_scalar} --free 250 100 ${VSERVO_HOST_BIN_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/slcan_free_running 900 ${VSERVO_QEMU_COMMAND} -kernel $<TARGET_FILE:vservo_controller>)
  set_tests_properties(target:slcan_free_running PROPERTIES LABELS hil_target RUN_SERIAL ON TIMEOUT 1000)
endif()

# Instructions per controller step (docs/benchmarks.md): QEMU counting instructions (-icount
# shift=0: one per virtual nanosecond), SysTick reading the virtual clock. Labelled bench too.
vservo_add_target_test(step_bench ${CMAKE_CURRENT_SOURCE_DIR}/step_bench.cpp LIBS vservo::app vservo::link
  QEMU_OPTIONS -icount shift=0)
set_tests_properties(target:step_bench PROPERTIES LABELS "target;bench")
# The fixed-point moment servo's step beside float's (fixed_step_bench.cpp), labelled bench too.
vservo_add_target_test(fixed_step_bench ${CMAKE_CURRENT_SOURCE_DIR}/fixed_step_bench.cpp QEMU_OPTIONS -icount shift=0)
set_tests_properties(target:fixed_step_bench PROPERTIES LABELS "target;bench")
# The port's SysTick clock read across its millisecond reloads, counting instructions (-icount
# shift=0) so that each run reads the same instants.
vservo_add_target_test(systick_clock_target ${CMAKE_CURRENT_SOURCE_DIR}/systick_clock_test.cpp QEMU_OPTIONS -icount shift=0)
# The images' clock, an APB timer left free-running, against the host's (no -icount: the emulated
# timers then run on the host's time).
vservo_add_target_test(cmsdk_timer_clock_target ${CMAKE_CURRENT_SOURCE_DIR}/cmsdk_timer_clock_test.cpp)
# The feature path from the wire's normalised moments, in double and fixed point, on the target.
vservo_add_target_test(normalised_features_target ${unit}/normalised_features_test.cpp)
# The invariants' exact values on a 32-bit core: WideInteger's partial products without a 64-bit
# multiply's high word.
vservo_add_target_test(exact_invariant_target ${unit}/exact_invariant_test.cpp)
vservo_add_target_test(exact_invariant_row_target ${unit}/exact_invariant_row_test.cpp)
# The fixed-point kernels as each core's compiler builds them (-Os and flattened on the M3, the M0+'s
# library multiplies): the Eigen expressions' results, bit for bit.
vservo_add_target_test(fixed_point_kernels_target ${unit}/fixed_point_kernels_test.cpp)

# ARMv6-M on a Cortex-M0 model: QEMU's only one is the micro:bit (nRF51822: 256 KiB of flash at 0,
# 16 KiB of RAM at 0x20000000, SysTick on the 16 MHz HCLK). The images run above execute on
# mps2-an385's Cortex-M3; these few run where the core is an M0 (v6-M's faults on unaligned
# access and v7-M-only instructions included), on the MPS2 linker script with the micro:bit's
# memory and a small heap and stack. The controller image needs 24.5 KiB of RAM: not here.
if(VSERVO_ARM_CPU_FLAGS MATCHES "-mcpu=cortex-m0")
  file(READ ${VSERVO_CORTEX_M_LINKER_SCRIPT} microbit_ld)
  string(REPLACE "FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M" "FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K"
    microbit_ld "${microbit_ld}")
  string(REPLACE "RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M" "RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K"
    microbit_ld "${microbit_ld}")
  if(NOT microbit_ld MATCHES "LENGTH = 256K" OR NOT microbit_ld MATCHES "LENGTH = 16K")
    message(FATAL_ERROR "${VSERVO_CORTEX_M_LINKER_SCRIPT}: memory regions not found for the micro:bit's script")
  endif()
  set(microbit_ld_file ${CMAKE_CURRENT_BINARY_DIR}/microbit.ld)
  file(CONFIGURE OUTPUT ${microbit_ld_file} CONTENT
    "/* Generated from mps2.ld (tests/target/CMakeLists.txt): the micro:bit's nRF51822 memory. */\n${microbit_ld}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VSERVO_CORTEX_M_LINKER_SCRIPT})

  set(VSERVO_MICROBIT_HEAP_BYTES 2048 CACHE STRING "Test heap of the micro:bit's target tests")
  vservo_add_target_check(vservo_target_check_microbit HEAP_BYTES ${VSERVO_MICROBIT_HEAP_BYTES})

  # vservo_add_microbit_test(NAME source STACK bytes [LIBS lib...] [QEMU_OPTIONS opt...]): a target
  # test on -M microbit, its memory and a stack of STACK bytes.
  function(vservo_add_microbit_test name source)
    vservo_add_target_test(${name} ${source} CHECK vservo_target_check_microbit LINKER_SCRIPT ${microbit_ld_file}
      QEMU ${VSERVO_QEMU_SYSTEM_ARM} -M microbit ${vservo_qemu_console} ${ARGN})
  endfunction()
  vservo_add_microbit_test(crc8_microbit ${unit}/crc8_test.cpp STACK 8192)
  vservo_add_microbit_test(frame_codec_microbit ${unit}/frame_codec_test.cpp STACK 8192)
  vservo_add_microbit_test(fixed_step_bench_microbit ${CMAKE_CURRENT_SOURCE_DIR}/fixed_step_bench.cpp STACK 12288
    QEMU_OPTIONS -icount shift=0)
  target_compile_definitions(fixed_step_bench_microbit PRIVATE VSERVO_BENCH_CORE_HZ=16000000)
  set_tests_properties(target:fixed_step_bench_microbit PROPERTIES LABELS "target;bench")
endif()

# The per-function profile of the fixed-point step (profile/): images built on request only
# (`--target fixed_step_profile fixed_step_profile_baseline`), read by profile_functions.py;
# docs/benchmarks.md has the command and the breakdown.
foreach(variant IN ITEMS current desired closed_loop)
  foreach(steps IN ITEMS 20 0)
    set(name fixed_step_profile_${variant}_${steps})
    vservo_add_image(${name} SOURCES profile/fixed_step_profile.cpp LIBS vservo_target_check)
    vservo_warnings(${name})
    target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
    target_compile_definitions(${name} PRIVATE VSERVO_PROFILE_STEPS=${steps}
      $<$<STREQUAL:${variant},desired>:VSERVO_PROFILE_DESIRED>
      $<$<STREQUAL:${variant},closed_loop>:VSERVO_PROFILE_CLOSED_LOOP>)
    target_link_options(${name} PRIVATE "LINKER:--defsym=vservo_stack_size=0x10000")
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endforeach()
endforeach()
