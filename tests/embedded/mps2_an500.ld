/* tests/embedded/mps2_an500.ld: the memory map of the Arm MPS2 board with the AN500 (Cortex-M7)
 * image as QEMU models it (qemu-system-arm -M mps2-an500): ZBT SSRAM1, 4 MB at 0x00000000, for
 * the vector table and the code; ZBT SSRAM2/3, 4 MB at 0x20000000, for data, heap and stack.
 * Used by cmake/ci_qemu.sh for tests/embedded/qemu_step.cpp with newlib's rdimon.specs
 * (semihosting). QEMU's ELF loader places every section at its load address, so .data is loaded
 * straight into RAM (no copy from flash at start-up: this image is for the emulator only). */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(liedyn_reset_handler)
SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > CODE
  .text :
  {
    *(.text*)
    KEEP(*(.init))
    KEEP(*(.fini))
    *(.rodata*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    __fini_array_start = .;
    KEEP(*(.fini_array))
    __fini_array_end = .;
  } > CODE
  .ARM.exidx : { *(.ARM.exidx*) } > CODE
  .data : { *(.data*) } > RAM
  .bss (NOLOAD) :
  {
    __bss_start__ = .;
    *(.bss*)
    *(COMMON)
    __bss_end__ = .;
  } > RAM
  . = ALIGN(8);
  end = .;
  _end = .;
  __end__ = .;
  __stack = ORIGIN(RAM) + LENGTH(RAM);
}
