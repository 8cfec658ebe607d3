// Number formatting for messages and files: shortest round-trip-ish %g forms.
#pragma once

#include <string>

namespace segrheo {

// %.*g with the given significant digits (default 6): "0.5", "1e-12", "11.57".
std::string fmt_g(double value, int digits = 6);

}  // namespace segrheo
