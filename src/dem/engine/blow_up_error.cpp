#include "segrheo/dem/engine/blow_up_error.hpp"

namespace segrheo::dem {

BlowUpError::BlowUpError(std::int64_t step, int particle, int partner, const std::string& what)
    : SolverError("DEM blow-up at step " + std::to_string(step) + ": " + what),
      step_(step),
      particle_(particle),
      partner_(partner) {}

}  // namespace segrheo::dem
