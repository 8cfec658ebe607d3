// Cycle records on disk: each finished cycle of a calibration run is written as one text file
// (cycles/cycle_NNNN.txt in the run's directory) so that a run killed between cycles resumes
// with nothing lost, and so that the trajectories stay with the result. Numbers are written with
// 17 significant digits, so a record read back equals the one written.
//
// Format (whitespace separated, one item per line):
//   segrheo-cycle 3                     (1: without the f_L column; 2: without the msd_large line)
//   cycle C start_time T hold_duration H kinetic_energy K msd_diffusion D msd_tracked N
//   msd_large D N msd_height Y
//   trajectories M frames F
//   t t_0 ... t_{F-1}
//   intruder k mass m diameter d y y_0 ... y_{F-1}       (M lines)
//   profile B
//   y phi u stress_xy stress_yy f_L                     (B lines; f_L = -1: not measured)
//   end
#pragma once

#include <string>

#include "segrheo/dem/protocol/intruder_protocol.hpp"

namespace segrheo {

std::string cycle_record_text(const dem::CycleRecord& record);
// Throws std::runtime_error naming `source` for a file that is not a complete record.
dem::CycleRecord parse_cycle_record(const std::string& text, const std::string& source);

}  // namespace segrheo
