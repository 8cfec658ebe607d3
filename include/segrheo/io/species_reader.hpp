// mixture.species: [{name, diameter, density}] with mixture.fractions, the species form of a
// mixture (docs/case-format.md), shared by continuum and DEM cases. Read into the binary fields in
// units of the smaller species (of equal diameters, the first listed), which is S: r = d_L/d_S,
// R = rho_L/rho_S, f_T = the fraction of L (the largest, of equal ones the last listed), with the
// names; with three or more species also Mixture::species, in the order listed, diameters and
// densities in units of S's. Diameters and densities may be in any units; only their ratios enter.
#pragma once

#include <array>

#include "segrheo/io/yaml_reader.hpp"
#include "segrheo/model/case.hpp"

namespace segrheo {

// Three or more species write f_<name> beside the largest's f_L, and columns derived from a
// share end so (comparison.csv's f_<name>_ref, prediction.csv's f_L_low, ...): a species among
// three or more is not named L, L_..., nor with one of these endings, so that a table's header
// tells the species from the columns derived from them (io/reference_reader).
inline constexpr std::array<const char*, 6> kDerivedShareSuffixes = {"_se",  "_low",  "_high",
                                                                     "_ref", "_pred", "_diff"};

// `sec` is the mixture section; every problem is an issue of `rd` naming its key and line.
void read_species(YamlSectionReader& rd, const YAML::Node& sec, Mixture& m);

}  // namespace segrheo
