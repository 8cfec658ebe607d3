#include "segrheo/io/species_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "segrheo/format.hpp"

namespace segrheo {

void read_species(YamlSectionReader& rd, const YAML::Node& sec, Mixture& m) {
  const YAML::Node list = sec["species"];
  const int line = line_of(list);
  if (!list.IsSequence() || list.size() == 0) {
    rd.issue("mixture.species", line,
             "must be a list of species, e.g. [{name: glass, diameter: 1}, {name: steel, "
             "diameter: 1, density: 3.1}]");
    return;
  }
  const std::size_t issues_before = rd.issues().size();
  struct Entry {
    std::string name;
    double diameter = 1.0, density = 1.0;
  };
  std::vector<Entry> species;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node item = list[k];
    const std::string prefix = "mixture.species[" + std::to_string(k) + "]";
    if (!item.IsMap()) {
      rd.issue(prefix, line_of(item),
               "must be a mapping with name, diameter and (optionally, default 1) density");
      continue;
    }
    const auto name = rd.text(item, prefix, "name", true, line_of(item));
    const auto d = rd.real(item, prefix, "diameter", true, line_of(item));
    const auto rho = rd.real(item, prefix, "density", false, line_of(item));
    rd.unknown_keys(item, prefix, {"name", "diameter", "density"});
    Entry e;
    if (name) {
      // The name heads output columns and messages: letters, digits and underscores.
      const bool word = !name->empty() && std::all_of(name->begin(), name->end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
      });
      if (!word)
        rd.issue(prefix + ".name", line_of(item["name"]),
                 "'" + *name + "' must be a word of letters, digits and underscores");
      for (const Entry& other : species)
        if (other.name == *name)
          rd.issue(prefix + ".name", line_of(item["name"]), "'" + *name + "' is named twice");
      e.name = *name;
    }
    if (d && !(*d > 0.0))
      rd.issue(prefix + ".diameter", line_of(item["diameter"]),
               "diameter = " + fmt_g(*d) + " must be > 0");
    if (rho && !(*rho > 0.0))
      rd.issue(prefix + ".density", line_of(item["density"]),
               "density = " + fmt_g(*rho) + " must be > 0");
    if (d) e.diameter = *d;
    if (rho) e.density = *rho;
    species.push_back(e);
  }
  const auto fractions = rd.reals(sec, "mixture", "fractions", true, line_of(sec));
  if (fractions) {
    const int fraction_line = line_of(sec["fractions"]);
    double sum = 0.0;
    for (const double v : *fractions) sum += v;
    if (fractions->size() != list.size()) {
      rd.issue("mixture.fractions", fraction_line,
               std::to_string(fractions->size()) + " fractions for " + std::to_string(list.size()) +
                   " species: give one per species");
    } else if (!std::all_of(fractions->begin(), fractions->end(),
                            [](double v) { return v > 0.0 && v < 1.0; })) {
      rd.issue("mixture.fractions", fraction_line,
               "each fraction (a depth-averaged volume fraction) must lie strictly between 0 "
               "and 1");
    } else if (std::abs(sum - 1.0) > 1e-9) {
      rd.issue("mixture.fractions", fraction_line,
               "the fractions sum to " + fmt_g(sum) + "; they must sum to 1");
    }
  }
  // Three or more species write f_<name> beside the largest species' f_L (profile.csv,
  // comparison.csv): a species named L would give two columns of one name.
  if (list.size() > 2)
    for (std::size_t k = 0; k < species.size(); ++k) {
      const std::string& name = species[k].name;
      const auto key = "mixture.species[" + std::to_string(k) + "].name";
      if (name == "L" || name.starts_with("L_"))
        rd.issue(key, line_of(list[k]["name"]),
                 "'" + name +
                     "': L names the largest species' column f_L (and f_L_se, ...) in the "
                     "outputs of three or more species: choose another name");
      for (const char* suffix : kDerivedShareSuffixes)
        if (name.ends_with(suffix))
          rd.issue(key, line_of(list[k]["name"]),
                   "'" + name + "' ends as a column derived from a species' share does (f_<name>" +
                       suffix + "): choose another name");
    }
  if (list.size() < 2 || list.size() > kMaxSpecies)
    rd.issue("mixture.species", line,
             std::to_string(list.size()) + " species: a mixture has 2 to " +
                 std::to_string(kMaxSpecies) + " species");
  if (rd.issues().size() != issues_before || !fractions || species.size() != list.size() ||
      species.size() < 2 || species.size() > kMaxSpecies)
    return;
  // S: the smallest (of equal diameters the first listed); L: the largest (the last listed of
  // equal ones, so that two equal species are S then L).
  std::size_t small = 0, large = 0;
  for (std::size_t k = 1; k < species.size(); ++k) {
    if (species[k].diameter < species[small].diameter) small = k;
    if (species[k].diameter >= species[large].diameter) large = k;
  }
  if (large == small) large = small == 0 ? 1 : 0;
  m.size_ratio = species[large].diameter / species[small].diameter;
  m.density_ratio = species[large].density / species[small].density;
  m.large_fraction = (*fractions)[large];
  m.names = {species[small].name, species[large].name};
  if (species.size() == 2) return;  // binary: the fields above say it all
  m.species.clear();
  for (std::size_t k = 0; k < species.size(); ++k)
    m.species.push_back({species[k].name, species[k].diameter / species[small].diameter,
                         species[k].density / species[small].density, (*fractions)[k]});
}

}  // namespace segrheo
