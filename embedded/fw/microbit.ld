/* BBC micro:bit (nRF51822) under qemu: 256 KB flash, 16 KB RAM. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K
}
/* The core's static bound on ARMv6-M is 1140 B and a run measures about 1400 B with the
 * player: 2560 leaves the context (5832 B with the lighting state) and the scene arena
 * (EMB_SMALL_RAM) their room. */
STACK_SIZE = 2560;
INCLUDE cortex-m.ld
