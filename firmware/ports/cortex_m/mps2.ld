/* Memory layout of QEMU's MPS2 boards (hw/arm/mps2.c): mps2-an385 (Cortex-M3), mps2-an386
 * (Cortex-M4F) and mps2-an500 (Cortex-M7) all map ZBT SSRAM1 (4 MiB, code) at 0x00000000 and
 * ZBT SSRAM2&3 (4 MiB, data) at 0x20000000. The core loads SP and PC from the first two words at
 * 0x0 (VTOR resets to 0).
 *
 * The regions are the board's; the size check (tools/size_budget.py) holds the controller image to
 * the much tighter budget of a real part (docs/target.md). The stack is a fixed reservation after
 * .bss (16 KiB unless the link defines vservo_stack_size); there is no heap region and no `end`
 * symbol for an _sbrk (heap_ban.cmake). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(vservo_reset_handler)

STACK_SIZE = DEFINED(vservo_stack_size) ? vservo_stack_size : 16K;

SECTIONS
{
  .vectors : ALIGN(4)
  {
    KEEP(*(.vectors))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables: empty with -fno-exceptions, kept so that a stray one is seen in the size. */
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(.preinit_array))
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  /* The installation page: a flash page of its own, the last 4 KiB of the region, so that an
   * installer programs it without rebuilding or reflashing the image.
   *   offset 0: the bus key (docs/protocol.md, "Authentication"), 16 bytes. An all-zero key is no
   *             key: the controller then stays in its configuration fault and never moves.
   *   offset 16: the control period in microseconds, 32 bits little-endian (docs/target.md). */
  .installation ORIGIN(FLASH) + LENGTH(FLASH) - 4K : ALIGN(4)
  {
    KEEP(*(.bus_key))
    . = 16;
    KEEP(*(.control_period))
  } > FLASH

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_limit = .;
    . += STACK_SIZE;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  /DISCARD/ : { *(.ARM.attributes.discard) }
}

ASSERT(__stack_top <= ORIGIN(RAM) + LENGTH(RAM), "RAM overflow: .data + .bss + stack exceed the RAM region")
