// safepath-firmware.elf: the whole robot firmware for a 100 x 100 map,
// placed statically, with a minimal main. On a board the tick would run
// from a 0.1 s timer; here main runs a few ticks against the UART stub
// (no robot answers, so the client keeps trying to connect) and exits, so
// the image can also be started under QEMU.
#include "core/app/firmware_config.h"
#include "toolchain/firmware/uart_stub.h"
#include "toolchain/startup/semihosting.h"

namespace {

safepath::firmware::UartStub g_uart;

// The map size, for the size report's bytes per cell.
void write_map_cells() {
  char text[32] = "firmware_map_cells: ";
  std::size_t n = 20;
  char digits[12];
  std::size_t count = 0;
  for (unsigned long v = static_cast<unsigned long>(safepath::firmware::kMapCells) * safepath::firmware::kMapCells;
       v != 0 && count < sizeof digits; v /= 10) {
    digits[count++] = static_cast<char>('0' + v % 10);
  }
  while (count > 0 && n + 2 < sizeof text) text[n++] = digits[--count];
  text[n++] = '\n';
  text[n] = '\0';
  safepath::board::semihost_write(text);
}
safepath::firmware::FirmwareRobot g_robot(g_uart, safepath::hal::p2os::kP2dx);
safepath::firmware::FirmwareLoop g_firmware(g_robot);

}  // namespace

extern "C" int app_main() {
  write_map_cells();
  const safepath::NavigatorConfig config = safepath::firmware::firmware_navigator_config();
  if (g_firmware.configure(config) != safepath::ParamCheck::ok) {
    safepath::board::semihost_write("safepath-firmware: invalid configuration\n");
    return 1;
  }
  g_firmware.start(0, safepath::firmware::firmware_origin(config));
  g_firmware.set_goal(safepath::Cell{88, 78});
  for (std::uint64_t tick = 1; tick <= 20; ++tick) {
    (void)g_firmware.tick(tick * safepath::app::kTickPeriodUs);
  }
  const bool waiting = g_robot.link_state() != safepath::hal::p2os::LinkState::connected;
  safepath::board::semihost_write(waiting ? "safepath-firmware: 20 ticks, no robot on the UART (as expected)\n"
                                          : "safepath-firmware: unexpected link\n");
  return waiting && g_uart.bytes_queued() > 0 ? 0 : 1;
}
