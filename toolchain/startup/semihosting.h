// Arm semihosting calls (bkpt 0xAB): console output and the exit status
// for images run under a debugger or QEMU (-semihosting-config enable=on).
#pragma once

#include <cstddef>
#include <cstdint>

namespace safepath::board {

// Writes a NUL-terminated string to the host console.
void semihost_write(const char* text);
// The command line the host started the image with (SYS_GET_CMDLINE; QEMU:
// the image's path, then -append's text), NUL-terminated in `buffer`.
// False when the host gives none or it does not fit.
bool semihost_command_line(char* buffer, std::size_t capacity);
// Ends the run with `code` as the host's exit status (SYS_EXIT_EXTENDED,
// falling back to SYS_EXIT, which can only say 0 or 1). Does not return.
[[noreturn]] void semihost_exit(int code);

}  // namespace safepath::board
