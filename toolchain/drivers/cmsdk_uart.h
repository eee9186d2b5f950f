// The Arm CMSDK APB UART (Cortex-M System Design Kit, ARM DDI0479C), as on
// the MPS2 boards QEMU emulates (mps2-an385, mps2-an386), behind
// hal::SerialPort. Interrupt-driven both ways through static rings: the
// receive handler moves each byte from the data register into the receive
// ring, the transmit handler feeds the next queued byte, so read() and
// write() never wait on the line. The board file wires the two handlers
// (the vector table's Uart0Rx_Handler, Uart0Tx_Handler) to one instance.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/serial_port.h"
#include "toolchain/drivers/byte_ring.h"

namespace safepath::board {

// MPS2 (QEMU hw/arm/mps2.c): UART0 and its interrupts; its receive and
// transmit lines are external interrupts 0 and 1. QEMU's first -serial
// is UART0.
constexpr std::uintptr_t kMps2Uart0Base = 0x40004000u;
constexpr std::uint32_t kMps2Uart0RxIrq = 0;
constexpr std::uint32_t kMps2Uart0TxIrq = 1;
constexpr std::uint32_t kMps2UartClockHz = 25000000;  // the APB clock

struct UartCounters {
  std::uint32_t bytes_received = 0;
  std::uint32_t bytes_sent = 0;
  std::uint32_t rx_dropped = 0;  // the receive ring was full: the main loop fell behind
  std::uint32_t tx_dropped = 0;  // bytes of writes refused whole: the transmit ring had no room
};

class CmsdkUart final : public hal::SerialPort {
 public:
  // 256 bytes receive: P2OS sends one SIP (under 100 bytes with the sonar
  // readings) per 100 ms tick; 128 transmit: a tick's commands are tens of
  // bytes.
  static constexpr std::size_t kRxRingBytes = 256;
  static constexpr std::size_t kTxRingBytes = 128;

  CmsdkUart(std::uintptr_t base, std::uint32_t rx_irq, std::uint32_t tx_irq)
      : base_(base), rx_irq_(rx_irq), tx_irq_(tx_irq) {}

  // Sets the baud rate, enables both directions and their interrupts.
  void begin(std::uint32_t clock_hz, std::uint32_t baud);

  [[nodiscard]] hal::SerialResult read(std::uint8_t* buffer, std::size_t capacity) override;
  [[nodiscard]] hal::SerialResult write(const std::uint8_t* data, std::size_t size) override;

  // Interrupt handlers' bodies.
  void on_rx_interrupt();
  void on_tx_interrupt();

  std::size_t tx_pending() const { return tx_ring_.size() + (tx_active_ ? 1u : 0u); }
  const UartCounters& counters() const { return counters_; }

 private:
  struct Registers {
    volatile std::uint32_t data;
    volatile std::uint32_t state;
    volatile std::uint32_t ctrl;
    volatile std::uint32_t intstatus;  // read: pending; write 1: clear
    volatile std::uint32_t bauddiv;
  };
  Registers& regs() const { return *reinterpret_cast<Registers*>(base_); }
  void start_transmit();

  std::uintptr_t base_;
  std::uint32_t rx_irq_;
  std::uint32_t tx_irq_;
  ByteRing<kRxRingBytes> rx_ring_;
  ByteRing<kTxRingBytes> tx_ring_;
  volatile bool tx_active_ = false;  // a byte is in the data register; the transmit interrupt will follow
  UartCounters counters_{};
};

}  // namespace safepath::board
