// The real-valued inputs of a case by their dotted names in the case file ("segregation.k",
// "diffusion.b", "flow.height", "mixture.large_fraction", ...), read and set for fits and
// sweeps. A closure parameter can be set only if the closure's section has it (after the
// loader has filled defaults and calibration files in). Three or more species add each pair's
// parameters, "segregation.pairs[i].neutral_mass", ".k", ".segregation_speed", ... (those the
// pair holds; i in the order of segregation.pairs, from 0).
#pragma once

#include <string>
#include <vector>

#include "segrheo/model/case.hpp"

namespace segrheo {

// Throws std::invalid_argument naming the key and the keys there are.
double case_parameter(const Case& c, const std::string& key);
void set_case_parameter(Case& c, const std::string& key, double value);

// Throws std::invalid_argument with every error of validate_case (model/case_validation): the
// check a fit or sweep makes before each solve of a changed case.
void check_case_parameters(const Case& c);

// Every real key of the case (flow, mixture and its closures' parameters), for messages.
std::vector<std::string> case_parameter_keys(const Case& c);

}  // namespace segrheo
