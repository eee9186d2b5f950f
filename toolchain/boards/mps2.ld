/* ARM MPS2 (QEMU mps2-an385 / mps2-an386): 4 MiB code memory at 0, 4 MiB RAM. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE sections.ld
