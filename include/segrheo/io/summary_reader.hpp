// Reads a run's summary.yaml back (io/result_writer.hpp writes it): each "key: value  # [unit]
// meaning" line as a SummaryItem; lines whose value is not a number (written_by) are skipped.
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/profile.hpp"

namespace segrheo {

// Throws std::runtime_error naming the file when it cannot be read or a line is malformed.
std::vector<SummaryItem> read_summary_yaml(const std::string& path);

}  // namespace segrheo
