// libsystemc.so defines main() and calls sc_main() from it, so every program
// that links SystemC must define sc_main, even one (like bumpsim) whose own
// main() runs the simulations. This definition is pulled in only by programs
// that do not define sc_main themselves, and is never called.
#include <systemc>

int sc_main(int /*argc*/, char* /*argv*/[]) { return 1; }
