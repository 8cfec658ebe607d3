#include "segrheo/model/profile.hpp"

#include <stdexcept>

namespace segrheo {

const std::vector<ProfileColumn>& profile_columns() {
  static const std::vector<ProfileColumn> columns{
      {"y", "d_S", "height above the base"},
      {"f_L", "1", "volume fraction of large grains"},
      {"u", "sqrt(g d_S)", "downslope velocity"},
      {"gammadot", "sqrt(g/d_S)", "shear rate du/dy"},
      {"P", "m_S g/d_S^2", "pressure"},
      {"tau", "m_S g/d_S^2", "shear stress tau_yx"},
      {"eta", "m_S g^(1/2) d_S^(-3/2)", "viscosity tau/gammadot"},
      {"phi", "1", "packing fraction"},
      {"I", "1", "inertial number"},
      {"D", "d_S^(3/2) g^(1/2)", "diffusivity"},
      {"v_L", "sqrt(g d_S)", "segregation velocity of the large grains (upwards)"},
  };
  return columns;
}

void Profile::resize(std::size_t n) {
  for (auto* c : {&y, &f_L, &u, &gammadot, &P, &tau, &eta, &phi, &I, &D, &v_L}) c->resize(n);
}

const std::vector<double>& Profile::column(std::size_t index) const {
  const std::vector<const std::vector<double>*> all{&y,   &f_L, &u, &gammadot, &P,  &tau,
                                                    &eta, &phi, &I, &D,        &v_L};
  return *all.at(index);
}

double SolverResult::summary_value(const std::string& key) const {
  for (const auto& s : summary)
    if (s.key == key) return s.value;
  throw std::out_of_range("no summary item '" + key + "'");
}

}  // namespace segrheo
