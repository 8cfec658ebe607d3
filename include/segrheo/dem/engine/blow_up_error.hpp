// BlowUpError: the run stopped because the state can no longer be trusted: two grains overlap
// by more than the allowed fraction of their mean diameter r_i + r_j (the time step is too long
// for the stiffness and the impact speeds), or a position or velocity is not finite. The message
// names the step and the grain ids; so do the accessors, for code that wants to react.
#pragma once

#include <cstdint>
#include <string>

#include "segrheo/errors.hpp"

namespace segrheo::dem {

class BlowUpError : public SolverError {
 public:
  BlowUpError(std::int64_t step, int particle, int partner, const std::string& what);

  [[nodiscard]] std::int64_t step() const { return step_; }
  [[nodiscard]] int particle() const { return particle_; }
  [[nodiscard]] int partner() const { return partner_; }  // -1 when one grain is at fault

 private:
  std::int64_t step_;
  int particle_, partner_;
};

}  // namespace segrheo::dem
