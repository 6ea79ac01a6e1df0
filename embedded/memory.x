/* QEMU mps2-an386 (ARM MPS2 with the AN386 FPGA image, Cortex-M4): ZBT SSRAM1 at 0x0 holds
   the code (QEMU loads the ELF there and the core boots from its vector table at 0x0), ZBT
   SSRAM2&3 at 0x20000000 the data and the stack. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
