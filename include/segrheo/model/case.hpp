// A validated case: the scene and the choices of a case file, as plain data (no YAML here).
// Units are the paper's: length d_S, mass m_S, force m_S g (so g = 1, time sqrt(d_S/g)).
#pragma once

#include <memory>
#include <string>

#include "segrheo/closures/diffusivity.hpp"
#include "segrheo/closures/parameters.hpp"
#include "segrheo/closures/rheology.hpp"
#include "segrheo/closures/segregation_flux.hpp"

namespace segrheo {

struct Mixture {
  double size_ratio = 1.0;      // r = d_L / d_S
  double large_fraction = 0.5;  // f_T, depth-averaged large volume fraction
};

struct Flow {
  double inclination_deg = 25.0;  // theta
  double height = 25.0;           // h, in d_S
  double base_slip = 0.0;         // u(0), in sqrt(g d_S)
  [[nodiscard]] double inclination_rad() const;
};

struct ClosureChoice {
  std::string model;  // registry name
  ParameterSet parameters;
};

struct SolverSettings {
  std::string method = "closed_form";
  int points = 201;  // output points on [0, h]
};

struct OutputSettings {
  std::string directory = "out";
  bool plot = true;
};

struct Case {
  std::string source;  // case file path (for messages)
  Mixture mixture;
  Flow flow;
  ClosureChoice segregation;
  ClosureChoice diffusion;
  ClosureChoice rheology;
  SolverSettings solver;
  OutputSettings output;

  [[nodiscard]] CaseContext context() const;
};

// The closure objects a case names, built through the registry.
struct Closures {
  std::unique_ptr<SegregationFlux> segregation;
  std::unique_ptr<Diffusivity> diffusion;
  std::unique_ptr<Rheology> rheology;
};

// Throws std::invalid_argument for a model name the registry does not know.
Closures build_closures(const Case& c);

}  // namespace segrheo
