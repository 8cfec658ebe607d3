#include "segrheo/calibrate/lammps_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "segrheo/calibrate/calibration_run.hpp"
#include "segrheo/calibrate/calibration_tables.hpp"
#include "segrheo/calibrate/cycle_record_io.hpp"
#include "segrheo/dem/io/lammps_export.hpp"
#include "segrheo/dem/measure/depth_profiles.hpp"
#include "segrheo/dem/measure/diffusivity.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/io/staged_output.hpp"
#include "segrheo/io/text_file.hpp"

namespace segrheo {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

std::size_t column(const dem::LammpsDumpFrame& frame, std::string_view name,
                   const std::string& source) {
  const int c = frame.column(name);
  if (c < 0) fail(source, "no column '" + std::string(name) + "'");
  return static_cast<std::size_t>(c);
}

// A duration in steps (the export has checked that it is a whole number of them).
std::int64_t steps(double duration, double dt) {
  return static_cast<std::int64_t>(std::llround(duration / dt));
}

// The frames must be the ones the script writes: release + f every, f = 0 .. total / every.
void check_grid(std::span<const dem::LammpsDumpFrame> frames, std::int64_t every,
                std::int64_t total, const std::string& what, const std::string& source) {
  const auto expected = static_cast<std::size_t>(total / every + 1);
  if (frames.size() != expected) {
    fail(source, what + ": " + std::to_string(frames.size()) + " frames, the track has " +
                     std::to_string(expected) + " (an unfinished run?)");
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].timestep != frames.front().timestep + static_cast<std::int64_t>(f) * every) {
      fail(source, what + ": frame " + std::to_string(f) + " at timestep " +
                       std::to_string(frames[f].timestep) + " is off the sample grid");
    }
  }
}

// The time-averaged profile of one track, (DP1), (DP2) and (L1) of the header.
// `tracked_types` (LAMMPS's types): the types whose shares of each bin's solid volume are the
// profile's large_fraction (one type) or species_fractions (several, large_fraction the last's),
// as DepthProfiles and cycle_profile track them. `margin_bins` above the highest
// grain top: a mixture window keeps one for the layer's dilation, as MixtureRun does.
dem::CycleProfile grain_profile(std::span<const dem::LammpsDumpFrame> frames,
                                const LammpsCycleContext& context, const std::string& source,
                                const std::vector<int>& tracked_types = {},
                                std::size_t margin_bins = 0) {
  const dem::LammpsDumpFrame& first = frames.front();
  if (first.boundary[0] != "pp" || first.boundary[2] != "pp") {
    fail(source, "x and z must be periodic (the chute's cell)");
  }
  const double area = (first.hi[0] - first.lo[0]) * (first.hi[2] - first.lo[2]);
  const double y_min = context.base_top, dy = context.protocol.profile_bin_width;
  const std::size_t c_radius = column(first, "radius", source);
  const std::size_t c_mass = column(first, "mass", source);
  const std::size_t c_vx = column(first, "vx", source);
  const std::size_t c_vy = column(first, "vy", source);
  const std::size_t c_wxy = column(first, "c_grain_stress[4]", source);
  const std::size_t c_wyy = column(first, "c_grain_stress[2]", source);
  const std::size_t c_type = column(first, "type", source);
  // The engine's bins: from the top of the base to the highest grain top at the release.
  double top = y_min;
  for (std::size_t i = 0; i < first.atoms(); ++i) {
    top = std::max(top, first.coordinate(i, 1) + first.value(i, c_radius));
  }
  const std::size_t bins =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((top - y_min) / dy))) +
      margin_bins;
  const double y_max = y_min + static_cast<double>(bins) * dy;

  std::vector<double> volume(bins), volume_vx(bins), mass(bins), mass_vx(bins), mass_vy(bins),
      mass_vxvy(bins), mass_vyvy(bins), virial_xy(bins), virial_yy(bins);
  std::vector<std::vector<double>> volume_tracked(tracked_types.size(),
                                                  std::vector<double>(bins, 0.0));
  for (const dem::LammpsDumpFrame& frame : frames) {
    if (frame.columns != first.columns) fail(source, "the frames' columns differ");
    for (std::size_t i = 0; i < frame.atoms(); ++i) {
      const double c = frame.coordinate(i, 1), r = frame.value(i, c_radius);
      const double vx = frame.value(i, c_vx), vy = frame.value(i, c_vy);
      const auto type = static_cast<int>(std::lround(frame.value(i, c_type)));
      const auto slot = std::find(tracked_types.begin(), tracked_types.end(), type);
      std::vector<double>* tracked =
          slot == tracked_types.end()
              ? nullptr
              : &volume_tracked[static_cast<std::size_t>(slot - tracked_types.begin())];
      if (c + r > y_min && c - r < y_max) {
        const auto b0 = static_cast<std::size_t>(std::max(0.0, (c - r - y_min) / dy));
        for (std::size_t b = b0; b < bins; ++b) {
          const double a = y_min + static_cast<double>(b) * dy;
          if (a >= c + r) break;
          const double cut = dem::DepthProfiles::sphere_slab_volume(c, r, a, a + dy);
          volume[b] += cut;
          if (tracked != nullptr) (*tracked)[b] += cut;
          volume_vx[b] += cut * vx;
        }
      }
      // By centre: the kinetic part and LAMMPS's per-grain virial. The base's grains have their
      // centres below its top, so they are outside the bins, as in the engine's kinetic part.
      if (c < y_min || c >= y_max) continue;
      const auto b = std::min(bins - 1, static_cast<std::size_t>((c - y_min) / dy));
      const double m = frame.value(i, c_mass);
      mass[b] += m;
      mass_vx[b] += m * vx;
      mass_vy[b] += m * vy;
      mass_vxvy[b] += m * vx * vy;
      mass_vyvy[b] += m * vy * vy;
      virial_xy[b] += frame.value(i, c_wxy);
      virial_yy[b] += frame.value(i, c_wyy);
    }
  }
  const double total_volume = static_cast<double>(frames.size()) * area * dy;  // S V_b
  dem::CycleProfile profile;
  for (std::size_t b = 0; b < bins; ++b) {
    double kxy = 0.0, kyy = 0.0;
    if (mass[b] > 0.0) {
      kxy = mass_vxvy[b] - mass_vx[b] * mass_vy[b] / mass[b];
      kyy = mass_vyvy[b] - mass_vy[b] * mass_vy[b] / mass[b];
    }
    profile.y.push_back((static_cast<double>(b) + 0.5) * dy);
    profile.phi.push_back(volume[b] / total_volume);
    profile.u.push_back(volume[b] > 0.0 ? volume_vx[b] / volume[b] : 0.0);
    profile.stress_xy.push_back((kxy - virial_xy[b]) / total_volume);  // (L1)
    profile.stress_yy.push_back((kyy - virial_yy[b]) / total_volume);
    if (!tracked_types.empty()) {
      profile.large_fraction.push_back(volume[b] > 0.0 ? volume_tracked.back()[b] / volume[b]
                                                       : 0.0);
    }
  }
  if (tracked_types.size() > 1) {
    profile.species_fractions.resize(tracked_types.size());
    for (std::size_t k = 0; k < tracked_types.size(); ++k)
      for (std::size_t b = 0; b < bins; ++b)
        profile.species_fractions[k].push_back(volume[b] > 0.0 ? volume_tracked[k][b] / volume[b]
                                                               : 0.0);
  }
  return profile;
}

// D of the small grains near the tether at the release, from the grain frames (see the header).
void grain_diffusion(std::span<const dem::LammpsDumpFrame> frames,
                     std::span<const std::int64_t> intruder_ids, const LammpsCycleContext& context,
                     dem::CycleRecord& record) {
  const auto& s = context.protocol;
  const std::int64_t every = steps(s.profile_interval, context.dt);
  const auto lags = static_cast<std::size_t>(steps(s.msd_time, context.dt) / every);
  const auto from = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(s.msd_fit_from / s.profile_interval)));
  if (lags < from + 1 || lags + 1 > frames.size()) return;  // fewer than two lags in the fit
  const dem::LammpsDumpFrame& first = frames.front();
  const double tether_y = context.base_top + s.tether_height;
  const int base_type = dem::kBaseType + 1;
  const int c_type = first.column("type");
  std::vector<std::int64_t> band;
  for (std::size_t i = 0; i < first.atoms(); ++i) {
    if (c_type >= 0 && std::lround(first.value(i, static_cast<std::size_t>(c_type))) == base_type) {
      continue;
    }
    if (std::find(intruder_ids.begin(), intruder_ids.end(), first.ids[i]) != intruder_ids.end()) {
      continue;
    }
    if (std::abs(first.coordinate(i, 1) - tether_y) < s.msd_band) band.push_back(first.ids[i]);
  }
  std::vector<std::int64_t> followed;
  const std::size_t stride =
      std::max<std::size_t>(1, band.size() / std::max<std::size_t>(1, s.msd_grains));
  for (std::size_t k = 0; k < band.size() && followed.size() < s.msd_grains; k += stride) {
    followed.push_back(band[k]);
  }
  if (followed.empty()) return;
  const auto recorder = dem::trajectories_from_lammps_dump(frames.first(lags + 1), followed,
                                                           context.dt, context.base_top);
  const auto msd = dem::mean_square_displacement(recorder, lags);
  record.msd_diffusion = dem::diffusion_coefficient(msd, from);
  record.msd_tracked = followed.size();
}

std::string dump_path(const std::string& run_directory, const std::string& stem, int cycle) {
  return (fs::path(run_directory) / (stem + '.' + std::to_string(cycle) + ".dump")).string();
}

// Grains of the first frame not of the base's type.
std::size_t mobile_grains(std::span<const dem::LammpsDumpFrame> frames) {
  if (frames.empty()) return 0;
  const dem::LammpsDumpFrame& f = frames.front();
  const int c_type = f.column("type");
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.atoms(); ++i) {
    if (c_type < 0 ||
        std::lround(f.value(i, static_cast<std::size_t>(c_type))) != dem::kBaseType + 1) {
      ++n;
    }
  }
  return n;
}

// read_lammps_cycles; `mobile`, when given, gets the number of mobile grains (not of the base's
// type) of the first frame.
std::vector<dem::CycleRecord> read_cycles(const DemCase& c, const std::string& run_directory,
                                          std::size_t* mobile) {
  if (c.kind == DemScene::rheology) {
    throw ConfigError({{c.source, "", 0,
                        "analyse-lammps reads runs of the intruder protocol or of a mixture "
                        "(export-lammps exports only those); this case is a rheology sweep"}});
  }
  const LammpsCycleContext context = lammps_cycle_context(c);
  const dem::LammpsExportSettings names;  // the file names the export gave the script
  std::vector<dem::CycleRecord> records;
  if (c.kind == DemScene::mixture) {
    for (int k = 0; k < c.cycles; ++k) {
      const std::string grains = dump_path(run_directory, names.grain_dump, k);
      if (!fs::exists(grains)) {
        throw std::runtime_error(grains + ": missing (the case has " + std::to_string(c.cycles) +
                                 " windows; has lmp finished in " + run_directory + "?)");
      }
      const auto frames = dem::read_lammps_dump(grains);
      if (k == 0 && mobile != nullptr) *mobile = mobile_grains(frames);
      records.push_back(lammps_window_record(k, frames, context, c.mixture, grains));
    }
    return records;
  }
  for (int k = 0; k < c.cycles; ++k) {
    const std::string intruders = dump_path(run_directory, names.intruder_dump, k);
    const std::string grains = dump_path(run_directory, names.grain_dump, k);
    for (const std::string& path : {intruders, grains}) {
      if (!fs::exists(path)) {
        throw std::runtime_error(path + ": missing (the case has " + std::to_string(c.cycles) +
                                 " cycles; has lmp finished in " + run_directory + "?)");
      }
    }
    const auto intruder_frames = dem::read_lammps_dump(intruders);
    const auto grain_frames = dem::read_lammps_dump(grains);
    if (k == 0 && mobile != nullptr) *mobile = mobile_grains(grain_frames);
    records.push_back(
        lammps_cycle_record(k, intruder_frames, grain_frames, context, intruders + ", " + grains));
  }
  return records;
}

}  // namespace

LammpsCycleContext lammps_cycle_context(const DemCase& c) {
  LammpsCycleContext context;
  context.dt = c.scene.simulation.dt;
  // The base's top as make_chute_scene puts it (calibration_run.cpp takes it the same way).
  context.base_top = c.scene.base.thickness + 0.5 * c.scene.base.diameter;
  context.intruder_diameter = c.scene.intruder_ratio;
  context.protocol = c.protocol;
  return context;
}

dem::CycleRecord lammps_cycle_record(int cycle, std::span<const dem::LammpsDumpFrame> intruders,
                                     std::span<const dem::LammpsDumpFrame> grains,
                                     const LammpsCycleContext& context, const std::string& source) {
  const auto& s = context.protocol;
  if (!(context.dt > 0.0)) fail(source, "dt must be > 0");
  if (intruders.empty()) fail(source, "no intruder frames");
  if (s.masses.empty()) fail(source, "the protocol has no masses");
  const std::int64_t total = steps(s.track_time, context.dt);
  check_grid(intruders, steps(s.sample_interval, context.dt), total, "intruders", source);
  const std::vector<std::int64_t> ids = intruders.front().ids;  // ascending: the protocol's order
  const dem::TrajectoryRecorder tracks =
      dem::trajectories_from_lammps_dump(intruders, ids, context.dt, context.base_top);

  dem::CycleRecord record;
  record.cycle = cycle;
  record.start_time = static_cast<double>(intruders.front().timestep) * context.dt;
  record.hold_duration = cycle == 0 ? s.start_hold_time : s.hold_time;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    dem::IntruderTrajectory t;
    t.cycle = cycle;
    t.intruder = k;
    t.mass = s.masses[(k + static_cast<std::size_t>(cycle)) % s.masses.size()];
    t.diameter = context.intruder_diameter;
    for (std::size_t f = 0; f < tracks.frames(); ++f) {
      t.t.push_back(static_cast<double>(f) * s.sample_interval);  // the engine's grid, to the bit
      t.y.push_back(tracks.y(f, k));                              // already from base_top
    }
    record.trajectories.push_back(std::move(t));
  }
  if (grains.empty()) return record;
  check_grid(grains, steps(s.profile_interval, context.dt), total, "grains", source);
  if (grains.front().timestep != intruders.front().timestep) {
    fail(source, "the grain and intruder dumps start at different timesteps");
  }
  record.profile = grain_profile(grains, context, source);
  grain_diffusion(grains, ids, context, record);
  return record;
}

dem::CycleRecord lammps_window_record(int window, std::span<const dem::LammpsDumpFrame> grains,
                                      const LammpsCycleContext& context,
                                      const dem::MixtureRunSettings& mixture,
                                      const std::string& source) {
  if (!(context.dt > 0.0)) fail(source, "dt must be > 0");
  if (grains.empty()) fail(source, "no grain frames");
  const std::int64_t total = steps(mixture.window_time, context.dt);
  check_grid(grains, steps(mixture.profile_interval, context.dt), total, "grains", source);
  LammpsCycleContext bins = context;
  bins.protocol.profile_bin_width = mixture.profile_bin_width;
  dem::CycleRecord record;
  record.cycle = window;
  record.start_time = static_cast<double>(grains.front().timestep) * context.dt;
  record.hold_duration = mixture.window_time;
  // LAMMPS type = segrheo type + 1: the large grains, or every species of three or more.
  std::vector<int> tracked{dem::kLargeType + 1};
  if (mixture.species > 2) {
    tracked.clear();
    for (std::size_t k = 0; k < mixture.species; ++k) tracked.push_back(dem::species_type(k) + 1);
  }
  record.profile = grain_profile(grains, bins, source, tracked, 1);
  return record;
}

std::vector<dem::CycleRecord> read_lammps_cycles(const DemCase& c,
                                                 const std::string& run_directory) {
  return read_cycles(c, run_directory, nullptr);
}

namespace {

// The mixture's windows of a LAMMPS run that may be in progress or analysed before in parts: a
// window's grain dump in the run directory is analysed and its record written into the staged
// output; a window without a dump keeps the record an earlier analysis left there (a long run
// is analysed chunk by chunk and its dumps removed, scripts/lammps_reference_run.sh). The
// windows read are the first ones in order, up to the first that has neither.
std::vector<dem::CycleRecord> mixture_windows(const DemCase& c, const std::string& run_directory,
                                              const StagedOutput& out, std::size_t* mobile,
                                              int* analysed) {
  const LammpsCycleContext context = lammps_cycle_context(c);
  const dem::LammpsExportSettings names;
  std::vector<dem::CycleRecord> records;
  *analysed = 0;
  for (int k = 0; k < c.cycles; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "cycles/cycle_%04d.txt", k);
    const std::string grains = dump_path(run_directory, names.grain_dump, k);
    const fs::path earlier = out.staged(name);
    if (fs::exists(grains)) {
      const auto frames = dem::read_lammps_dump(grains);
      if (*mobile == 0) *mobile = mobile_grains(frames);
      records.push_back(lammps_window_record(k, frames, context, c.mixture, grains));
      out.write(name, cycle_record_text(records.back()));
      ++*analysed;
    } else if (fs::exists(earlier)) {
      records.push_back(parse_cycle_record(read_text_file(earlier.string()), earlier.string()));
    } else {
      break;
    }
  }
  return records;
}

}  // namespace

double lammps_wall_seconds(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  double seconds = 0.0;
  while (std::getline(in, line)) {
    int h = 0, m = 0, s = 0;
    if (std::sscanf(line.c_str(), "Total wall time: %d:%d:%d", &h, &m, &s) == 3) {
      seconds = 3600.0 * h + 60.0 * m + s;
    }
  }
  return seconds;
}

LammpsAnalysisReport analyse_lammps_run(const DemCase& c, const std::string& run_directory,
                                        const std::string& output_directory) {
  LammpsAnalysisReport report;
  // The wall time of every lmp invocation of the run (log.lammps, and log.resume* of a run
  // resumed in parts).
  for (const auto& entry : fs::directory_iterator(run_directory)) {
    const std::string name = entry.path().filename().string();
    if (name == "log.lammps" || name.rfind("log.resume", 0) == 0)
      report.lammps_wall_seconds += lammps_wall_seconds(entry.path().string());
  }
  if (c.kind == DemScene::mixture) {
    // The files of `segrheo calibrate` on the same case, so that `segrheo compare` reads it as a
    // run directory (calibrate/mixture_run_reader.hpp). While windows are missing the output
    // stays in its staging directory OUT.incomplete, as an unfinished run's does, and the next
    // analysis goes on from there.
    StagedOutput out(output_directory, Staging::keep);
    fs::create_directories(out.staged("cycles"));
    int analysed = 0;
    const auto records = mixture_windows(c, run_directory, out, &report.grains, &analysed);
    if (records.empty()) {
      throw std::runtime_error(dump_path(run_directory, dem::LammpsExportSettings{}.grain_dump, 0) +
                               ": missing, and no earlier analysis in " + out.staging().string() +
                               " (has lmp run in " + run_directory + "?)");
    }
    report.analysed = analysed;
    report.complete = static_cast<int>(records.size()) == c.cycles;
    if (report.grains == 0) {
      // No dump this time: the count the earlier analysis wrote into its summary.
      const fs::path earlier = out.staged("summary.yaml");
      const std::string text = fs::exists(earlier) ? read_text_file(earlier.string()) : "";
      const auto at = text.find(", grains: ");
      if (at != std::string::npos)
        report.grains = std::stoul(text.substr(at + std::string(", grains: ").size()));
    }
    out.write("case.yaml", read_text_file(c.source));
    out.write("mixture_profiles.csv", mixture_profiles_csv(records, c.species_names));
    out.write("profile.csv", mixture_last_profile_csv(records.back(), c.species_names));
    out.write("summary.yaml",
              mixture_summary_yaml(c, records, report.lammps_wall_seconds, report.grains,
                                   "segrheo dem analyse-lammps " + c.source + ' ' + run_directory));
    if (report.complete) out.commit();
    report.output_directory = (report.complete ? out.directory() : out.staging()).string();
    report.windows = records;
    return report;
  }
  const auto records = read_cycles(c, run_directory, &report.grains);
  report.calibration = dem::analyse_calibration(
      records, c.protocol.incline_degrees * std::numbers::pi / 180.0, c.protocol.tether_height);
  StagedOutput out(output_directory);
  fs::create_directories(out.staged("cycles"));
  for (const auto& r : records) {  // as `segrheo calibrate` keeps them (cycle_record_io.hpp)
    char name[32];
    std::snprintf(name, sizeof name, "cycles/cycle_%04d.txt", r.cycle);
    out.write(name, cycle_record_text(r));
  }
  out.write("points.csv", points_csv(report.calibration));
  out.write("trajectories.csv", trajectories_csv(records));
  out.write("profile.csv", profile_csv(report.calibration.profile));
  out.write("calibration.yaml",
            calibration_yaml(c, report.calibration, report.lammps_wall_seconds, report.grains,
                             "segrheo dem analyse-lammps " + c.source + ' ' + run_directory));
  out.commit();
  report.output_directory = out.directory().string();
  return report;
}

}  // namespace segrheo
