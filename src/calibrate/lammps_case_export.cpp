#include "segrheo/calibrate/lammps_case_export.hpp"

#include <numbers>

#include "segrheo/dem/io/lammps_export.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/io/staged_output.hpp"

namespace segrheo {

LammpsCaseExport export_lammps_case(const DemCase& c, const std::string& directory) {
  if (c.kind == DemScene::rheology) {
    throw ConfigError({{c.source, "", 0,
                        "export-lammps writes the intruder protocol or a mixture run; this case "
                        "is a rheology sweep, which the exporter does not reproduce"}});
  }
  const auto scene = dem::make_chute_scene(c.scene);
  dem::LammpsRun run;
  run.simulation = scene.simulation.settings();
  run.intruders = scene.intruders;
  run.base_top = scene.base_top;
  run.protocol = c.protocol;
  dem::LammpsExportSettings settings;
  settings.cycles = c.cycles;
  if (c.kind == DemScene::mixture) {
    settings.mixture_windows = c.cycles;
    settings.start_time = c.mixture.start_time;
    settings.window_time = c.mixture.window_time;
    settings.profile_interval = c.mixture.profile_interval;
  }
  if (c.output.snapshot_interval > 0.0) {
    settings.snapshot_dump = "snapshots.lammpstrj";
    settings.snapshot_interval = c.output.snapshot_interval;
  }
  StagedOutput out(directory);
  dem::export_lammps(out.staged("in.segrheo").string(), scene.simulation.particles(),
                     scene.simulation.box(), run, settings);
  out.commit();
  return {(out.directory() / "in.segrheo").string(), scene.simulation.particles().size()};
}

}  // namespace segrheo
