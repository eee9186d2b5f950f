#include "toolchain/startup/semihosting.h"
extern "C" int app_main() {
  safepath::board::semihost_write("placeholder\n");
  return 0;
}
