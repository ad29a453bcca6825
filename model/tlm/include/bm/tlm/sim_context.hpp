#pragma once
// SystemC elaborates once per simulation context, so a process that runs
// many simulations one after another (design-space sweeps, a simulation and
// then its trace replay) gives each its own.
namespace bm::tlm {

// Replaces the current SystemC simulation context with a new, empty one.
// Nothing of the previous context (modules, signals, trace files) may be
// used afterwards.
void fresh_simulation_context();

}  // namespace bm::tlm
