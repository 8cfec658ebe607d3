// `segrheo compare` and `segrheo fit` as library calls: the reference is loaded (a CSV file, or
// a DEM mixture run directory averaged once steady, study/steady_average.hpp), checked against
// the case's scene, the case solved (on the layer height of the case, or of the reference's
// surface) and compared bin by bin; the output directory is written whole or not at all.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "segrheo/model/case.hpp"
#include "segrheo/model/reference_profile.hpp"
#include "segrheo/study/comparison_files.hpp"
#include "segrheo/study/profile_comparison.hpp"
#include "segrheo/study/profile_fit.hpp"
#include "segrheo/study/steady_average.hpp"
#include "segrheo/study/uncertainty_band.hpp"

namespace segrheo {

struct LoadedReference {
  ReferenceProfile profile;
  std::vector<std::string> notes;
  std::vector<std::pair<std::string, std::string>> steadiness;  // for comparison.yaml
  bool shown_steady = true;                                     // a DEM run: the plateau test
};

// A DEM mixture run directory (calibrate/mixture_run_reader.hpp) or a CSV file
// (io/reference_reader.hpp). Throws ConfigError for bad files.
LoadedReference load_reference(const std::string& path, const SteadyAverageOptions& steady = {});

// One reference, or several independent runs of one scene combined into one
// (study/run_ensemble.hpp): each loaded as load_reference does, their steadiness entries kept per
// run (run1_steady_shown, ...). Throws ConfigError for bad files or runs of different scenes.
LoadedReference load_references(const std::vector<std::string>& paths,
                                const SteadyAverageOptions& steady = {});

// Errors (ConfigError, naming the reference) when the reference is a DEM run of another size
// ratio, f_T or incline than the case.
void check_same_scene(const Case& c, const ReferenceProfile& ref);

struct CompareOptions {
  ComparisonOptions range;
  bool height_from_reference = false;  // h = the reference's surface instead of flow.height
  BandOptions band;                    // empty `vary`: no band
};

struct CaseComparison {
  Case solved;  // the case as solved (its h may come from the reference)
  SolverResult result;
  Prediction prediction;
  ProfileComparison comparison;
  ComparisonContext context;
};

CaseComparison compare_case(const Case& c, const LoadedReference& ref,
                            const CompareOptions& options);

// A prediction read from a run directory (its profile.csv) instead of solved.
CaseComparison compare_run_directory(const std::string& run_directory, const LoadedReference& ref,
                                     const CompareOptions& options);

// Writes comparison.yaml, comparison.csv, prediction.csv, separation.csv (transient), plot.gp
// and the PNGs (when gnuplot is there and `plot`) into `directory`, all or nothing. Returns
// notices (e.g. no gnuplot).
std::vector<std::string> write_comparison(const std::string& directory, const CaseComparison& c,
                                          const ReferenceProfile& ref, bool plot);

// fit.yaml, fitted_case.yaml (runnable), and the overlays of the fitted prediction.
std::vector<std::string> write_fit(const std::string& directory, const ProfileFit& fit,
                                   const CaseComparison& fitted, const ReferenceProfile& ref,
                                   bool plot);

}  // namespace segrheo
