#include "bm/tlm/sim_context.hpp"

#include <systemc>

namespace bm::tlm {

void fresh_simulation_context() {
  delete sc_core::sc_curr_simcontext;
  sc_core::sc_curr_simcontext = new sc_core::sc_simcontext;
  sc_core::sc_default_global_context = sc_core::sc_curr_simcontext;
}

}  // namespace bm::tlm
