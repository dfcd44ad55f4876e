/* embedded/mps2-an386.ld - QEMU `-M mps2-an386` (Cortex-M4F, AN386 image).
 *
 * QEMU's map for this board (identical to AN385) (hw/arm/mps2.c, QEMU 7.2):
 *   0x00000000-0x003fffff  ZBT SSRAM1 (4 MB), mirrored at 0x00400000
 *   0x01000000-0x01003fff  block RAM (16 KB), mirrored 3 times
 *   0x20000000-0x203fffff  ZBT SSRAM2&3 (4 MB), mirrored at 0x20400000
 *   0x21000000-0x21ffffff  PSRAM (16 MB, the "machine RAM")
 * The real board boots from SSRAM1 (loaded by the MCC like flash); QEMU's
 * -kernel loads the ELF there and takes SP and PC from the vector table at
 * 0 (the low 16 KB remap to block RAM is not modelled, zbt_boot_ctrl = 0).
 */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M   /* ZBT SSRAM1   */
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M   /* ZBT SSRAM2&3 */
}
INCLUDE mps2-common.ld
