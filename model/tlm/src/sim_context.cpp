#include "bm/tlm/sim_context.hpp"

#include <systemc>

namespace bm::tlm {

namespace {
// The context this code created last. The one SystemC creates during static
// initialization is never deleted: SystemC's own global objects belong to
// it, and freeing it leaves them dangling (AddressSanitizer finds the use).
sc_core::sc_simcontext* owned_context = nullptr;
}  // namespace

void fresh_simulation_context() {
  sc_core::sc_simcontext* previous = owned_context;
  owned_context = new sc_core::sc_simcontext;
  sc_core::sc_curr_simcontext = owned_context;
  sc_core::sc_default_global_context = owned_context;
  delete previous;
}

}  // namespace bm::tlm
