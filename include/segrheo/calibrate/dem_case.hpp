// DemCase: a DEM calibration scene as a case file describes it (docs/case-format.md, "DEM
// calibration cases"): the chute, the contact law, the intruders and the protocol (docs/theory.md,
// "DEM scene and protocol"), what to measure and where to write it.
#pragma once

#include <string>
#include <vector>

#include "segrheo/dem/protocol/intruder_protocol.hpp"
#include "segrheo/dem/protocol/mixture_run.hpp"
#include "segrheo/dem/protocol/rheology_sweep.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"

namespace segrheo {

struct DemOutputSettings {
  std::string directory;           // relative to the working directory, like continuum cases
  double snapshot_interval = 0.0;  // time units between LAMMPS dump snapshots; 0: none
};

// What the scene measures: m_N and c with intruders (the paper's protocol), mu(I) and phi(I)
// from a monodisperse layer at several inclines,
// or the segregation of a bidisperse mixture (the DEM reference for f_L(y) and u(y)).
enum class DemScene { intruders, rheology, mixture };

struct DemCase {
  DemScene kind = DemScene::intruders;
  std::string description;
  std::string source;             // path of the case file as given
  dem::ChuteSceneSettings scene;  // intruder_heights: `count` intruders at the tether height
  dem::IntruderProtocolSettings protocol;  // kind == intruders
  dem::RheologySweepSettings rheology;     // kind == rheology
  dem::MixtureRunSettings mixture;         // kind == mixture (r, f_T and theta are in scene)
  // The mixture's species names (mixture.species), smallest first; empty for the binary keys.
  std::vector<std::string> species_names;
  int cycles = 1;  // intruder cycles, or the number of inclines
  DemOutputSettings output;
};

}  // namespace segrheo
