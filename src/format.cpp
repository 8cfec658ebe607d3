#include "segrheo/format.hpp"

#include <cstdio>

namespace segrheo {

std::string fmt_g(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

}  // namespace segrheo
