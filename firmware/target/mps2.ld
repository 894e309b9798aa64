/*
 * mps2.ld -- memory map of the MPS2 FPGA images used under qemu:
 * mps2-an386 (Cortex-M4) and mps2-an500 (Cortex-M7) both have 4 MiB of
 * SSRAM1 at 0x00000000 (code, "flash") and 4 MiB of SSRAM2/3 at 0x20000000
 * (data).  .data is loaded in FLASH and copied to RAM by Reset_Handler.
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 0x40000; /* 256 KiB: test cases keep work structs on the stack */

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        KEEP(*(.init))
        KEEP(*(.fini))
        . = ALIGN(4);
    } > FLASH

    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > FLASH

    .data : ALIGN(4)
    {
        __data_start__ = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end__ = .;
    } > RAM AT > FLASH
    __data_load__ = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        __bss_start__ = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end__ = .;
    } > RAM

    /* Heap (newlib, test harness only) from the end of .bss up to the
     * stack; the stack occupies the top STACK_SIZE bytes of RAM.  Symbols
     * only, no sections, so that `size` reports the real .data/.bss. */
    __heap_start__ = ALIGN(__bss_end__, 8);
    end = __heap_start__;
    __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit__ = __stack_top__ - STACK_SIZE;
    __heap_end__ = __stack_limit__;
    ASSERT(__heap_start__ <= __heap_end__, "mps2.ld: .data + .bss overlap the stack")
}
