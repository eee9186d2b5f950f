#include "toolchain/drivers/cmsdk_uart.h"

#include "toolchain/startup/interrupts.h"

namespace safepath::board {
namespace {

constexpr std::uint32_t kStateTxFull = 1u << 0;
constexpr std::uint32_t kStateRxFull = 1u << 1;
constexpr std::uint32_t kCtrlTxEnable = 1u << 0;
constexpr std::uint32_t kCtrlRxEnable = 1u << 1;
constexpr std::uint32_t kCtrlTxInterrupt = 1u << 2;
constexpr std::uint32_t kCtrlRxInterrupt = 1u << 3;
constexpr std::uint32_t kIntTx = 1u << 0;
constexpr std::uint32_t kIntRx = 1u << 1;
constexpr std::uint32_t kMinBaudDivisor = 16;  // the TRM's minimum; QEMU ignores the UART below it

}  // namespace

void CmsdkUart::begin(std::uint32_t clock_hz, std::uint32_t baud) {
  std::uint32_t divisor = baud > 0 ? clock_hz / baud : kMinBaudDivisor;
  if (divisor < kMinBaudDivisor) divisor = kMinBaudDivisor;
  regs().ctrl = 0;
  regs().bauddiv = divisor;
  regs().intstatus = kIntTx | kIntRx;
  regs().ctrl = kCtrlTxEnable | kCtrlRxEnable | kCtrlTxInterrupt | kCtrlRxInterrupt;
  enable_irq(rx_irq_);
  enable_irq(tx_irq_);
}

void CmsdkUart::on_rx_interrupt() {
  // Clear the pending bit before reading the data register: reading it
  // lets the next byte in, which sets the bit again, and a clear after the
  // read would lose that byte's interrupt (the line would then stall with
  // a byte in the register). Bounded: at most a ring's worth per entry.
  for (std::size_t k = 0; k < kRxRingBytes; ++k) {
    regs().intstatus = kIntRx;
    if ((regs().state & kStateRxFull) == 0) return;
    const auto byte = static_cast<std::uint8_t>(regs().data);
    if (rx_ring_.push(byte)) {
      ++counters_.bytes_received;
    } else {
      ++counters_.rx_dropped;
    }
  }
}

void CmsdkUart::on_tx_interrupt() {
  regs().intstatus = kIntTx;
  std::uint8_t byte = 0;
  if (tx_ring_.pop(byte)) {
    regs().data = byte;
    ++counters_.bytes_sent;
  } else {
    tx_active_ = false;
  }
}

void CmsdkUart::start_transmit() {
  // The transmit interrupt keeps the line busy once a byte is in the data
  // register; only an idle line needs the first byte from here.
  const bool were_masked = mask_interrupts();
  std::uint8_t byte = 0;
  if (!tx_active_ && (regs().state & kStateTxFull) == 0 && tx_ring_.pop(byte)) {
    tx_active_ = true;
    regs().data = byte;
    ++counters_.bytes_sent;
  }
  restore_interrupts(were_masked);
}

hal::SerialResult CmsdkUart::read(std::uint8_t* buffer, std::size_t capacity) {
  std::size_t n = 0;
  while (n < capacity && rx_ring_.pop(buffer[n])) ++n;
  return {hal::SerialStatus::ok, n};
}

hal::SerialResult CmsdkUart::write(const std::uint8_t* data, std::size_t size) {
  // All or nothing: a packet cut short would reach the robot as garbage,
  // a packet dropped whole is one the P2OS client sends again (commands
  // every tick, the keep-alive within its period).
  if (size > kTxRingBytes - tx_ring_.size()) {
    counters_.tx_dropped += static_cast<std::uint32_t>(size);
    return {hal::SerialStatus::ok, 0};
  }
  for (std::size_t n = 0; n < size; ++n) (void)tx_ring_.push(data[n]);
  start_transmit();
  return {hal::SerialStatus::ok, size};
}

}  // namespace safepath::board
