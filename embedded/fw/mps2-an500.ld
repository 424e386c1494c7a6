/* mps2-an500 under qemu (its 16 MB RAM is at 0x60000000, where the an385/an386 of
 * mps2.ld have theirs at 0x21000000): 4 MB ZBT SSRAM1 at 0 holds the image, 4 MB
 * SSRAM2&3 at 0x20000000 the data and the stack, the 16 MB RAM at 0x60000000 what is
 * placed in section .psram (the conformance firmware's arena: the 800x480 corpus scenes
 * need 8 MB).  .psram is not loaded or cleared: qemu starts its RAM zeroed. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
    PSRAM (rw)  : ORIGIN = 0x60000000, LENGTH = 16M
}
STACK_SIZE = 16K;
INCLUDE cortex-m.ld
SECTIONS
{
    .psram (NOLOAD) : { *(.psram .psram.*) } > PSRAM
}
