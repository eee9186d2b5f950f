// Faults on purpose (an undefined instruction), so the hard_fault_reported
// test can check that the HardFault handler reports and exits with 99
// instead of letting a crashed image hang until its time-out.
extern "C" int app_main() { __builtin_trap(); }
