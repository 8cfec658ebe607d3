#include "segrheo/calibrate/calibration_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "segrheo/calibrate/calibration_tables.hpp"
#include "segrheo/calibrate/cycle_record_io.hpp"
#include "segrheo/dem/io/checkpoint.hpp"
#include "segrheo/dem/io/lammps_dump.hpp"
#include "segrheo/dem/protocol/rheology_fit.hpp"
#include "segrheo/dem/protocol/rheology_sweep.hpp"
#include "segrheo/dem/scene/chute_scene.hpp"
#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/staged_output.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/version.hpp"

namespace segrheo {
namespace {

namespace fs = std::filesystem;

// The wall time of a run's earlier processes, kept in its staging directory after every cycle,
// so that a resumed run reports the whole run's wall time, not only its last process's.
constexpr const char* kWallFile = "wall_time_s.txt";

double earlier_wall_seconds(const StagedOutput& out) {
  std::ifstream in(out.staged(kWallFile));
  double seconds = 0.0;
  if (!(in >> seconds) || !std::isfinite(seconds) || seconds < 0.0) return 0.0;
  return seconds;  // absent (a run of an older segrheo): its earlier processes are not counted
}

std::string numbered(const std::string& stem, int n, const std::string& ext) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s_%04d%s", stem.c_str(), n, ext.c_str());
  return buffer;
}

// The largest N with checkpoint_N.bin and cycles/cycle_0..N-1.txt all present, or -1.
int resumable_cycles(const fs::path& staging) {
  int best = -1;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(staging, ec)) {
    const std::string name = entry.path().filename().string();
    int n = -1;
    if (std::sscanf(name.c_str(), "checkpoint_%d.bin", &n) != 1 || n < 0) continue;
    if (name != numbered("checkpoint", n, ".bin")) continue;
    bool complete = true;
    for (int k = 0; k < n && complete; ++k) {
      complete = fs::exists(staging / "cycles" / numbered("cycle", k, ".txt"));
    }
    if (complete) best = std::max(best, n);
  }
  return best;
}

std::string interval(double lo, double hi, bool bounded) {
  if (!bounded) return "[-.inf, .inf]  # unbounded: the data do not locate it";
  std::ostringstream out;  // (not "[" + std::string: g++ 12 warns falsely, -Wrestrict)
  out << '[' << yaml_number(lo) << ", " << yaml_number(hi) << ']';
  return out.str();
}

}  // namespace

std::string calibration_yaml(const DemCase& c, const dem::Calibration& cal, double wall_seconds,
                             std::size_t grains, const std::string& run_by) {
  const auto& f = cal.fit;
  const auto& s = c.scene;
  const auto& p = c.protocol;
  std::ostringstream o;
  o << "# segrheo calibration: the intruder protocol of Tripathi, Kumar, Nema & Khakhar,\n"
       "# PRE 103, L031301 (2021), run by `"
    << (run_by.empty() ? "segrheo calibrate " + c.source : run_by)
    << "`.\n"
       "# Units: d_S, m_S, m_S g (time sqrt(d_S/g)). Intervals are 95%.\n"
       "# A continuum case uses it with `calibration: <this file>` in its segregation and\n"
       "# diffusion sections, which then take the values under `provides`.\n"
    << "written_by: \"" << provenance() << "\"\n";
  // Only what was measured: an m_N or c whose interval is unbounded is not handed on (a case
  // that asks for it then fails loudly instead of using a number the data do not support).
  o << "provides:";
  bool any = false;
  if (f.neutral_mass_bounded && f.drag_bounded) {
    o << "\n  segregation:\n    neutral_mass: " << yaml_number(f.neutral_mass)
      << "\n    drag_coefficient: " << yaml_number(f.drag);
    any = true;
  }
  if (cal.b > 0.0) {
    o << "\n  diffusion:\n    b: " << yaml_number(cal.b);
    any = true;
  }
  o << (any ? "\n" : " {}  # nothing: the fit did not bound m_N and c (more cycles?)\n");
  o << "results:\n"
    << "  neutral_mass: " << yaml_number(f.neutral_mass) << "          # m_N, m_S\n"
    << "  neutral_mass_ci95: "
    << interval(f.neutral_mass_low, f.neutral_mass_high, f.neutral_mass_bounded) << "\n"
    << "  drag_coefficient: " << yaml_number(f.drag) << "      # c of F_drag = c pi eta d_L v_L\n"
    << "  drag_coefficient_ci95: " << interval(f.drag_low, f.drag_high, f.drag_bounded) << "\n"
    << "  force_ratio: " << yaml_number(f.neutral_mass / std::pow(s.intruder_ratio, 3))
    << "           # F_L / F_g = m_N / r^3 for an intruder of the small grains' density\n"
    << "  packing_fraction: " << yaml_number(cal.phi) << "      # at the tether height\n"
    << "  inertial_number: " << yaml_number(cal.inertial_number) << "\n"
    << "  shear_rate: " << yaml_number(cal.shear_rate) << "            # sqrt(g/d_S)\n"
    << "  viscosity: " << yaml_number(cal.viscosity) << "             # eta = tau / gammadot\n"
    << "  friction: " << yaml_number(cal.friction) << "              # mu = tau / P\n"
    << "  b: " << yaml_number(cal.b)
    << "                     # D = b d_S^2 gammadot (small grains)\n"
    << "  b_standard_error: " << yaml_number(cal.b_standard_error) << "\n"
    << "  fit:                  # x = eta d_L v_L = intercept + slope m_L\n"
    << "    intercept: " << yaml_number(f.intercept) << "\n    slope: " << yaml_number(f.slope)
    << "\n    chi2: " << yaml_number(f.chi2) << "\n    dof: " << f.dof
    << "\n    weighted: " << (f.weighted ? "true" : "false") << "\n";
  o << "  kinetic_energy_per_cycle: [";
  for (std::size_t k = 0; k < cal.kinetic_energy.size(); ++k) {
    o << (k ? ", " : "") << yaml_number(cal.kinetic_energy[k]);
  }
  o << "]  # per grain at each release, m_S g d_S\n"
    << "  kinetic_energy_drift: " << yaml_number(cal.kinetic_energy_drift)
    << "  # (last - first) / first: a steady flow keeps it near 0\n";
  o << "conditions:\n"
    << "  size_ratio: " << yaml_number(s.intruder_ratio) << "\n"
    << "  inclination_deg: " << yaml_number(p.incline_degrees) << "\n"
    << "  depth: " << yaml_number(s.depth) << "                # at rest, d_S\n"
    << "  box: [" << yaml_number(s.lx) << ", " << yaml_number(s.lz) << "]\n"
    << "  tether_height: " << yaml_number(p.tether_height) << "\n"
    << "  masses: [";
  for (std::size_t k = 0; k < p.masses.size(); ++k)
    o << (k ? ", " : "") << yaml_number(p.masses[k]);
  o << "]\n"
    << "  intruders_per_cycle: " << s.intruder_heights.size() << "\n"
    << "  cycles: " << cal.cycles << "\n"
    << "  trajectories: " << cal.trajectories << "\n"
    << "  track_time: " << yaml_number(p.track_time) << "\n"
    << "  contact: {stiffness: " << yaml_number(s.simulation.contact.k_n)
    << ", friction: " << yaml_number(s.simulation.contact.friction)
    << ", restitution: " << yaml_number(s.simulation.contact.restitution) << ", damping: "
    << (s.simulation.contact.damping == dem::DampingMode::lammps_convention ? "lammps" : "per_pair")
    << ", time_step: " << yaml_number(s.simulation.dt) << "}\n"
    << "  seed: " << s.seed << "\n"
    << "  grains: " << grains << "\n"
    << "  threads: " << s.simulation.threads << "\n"
    << "  wall_time_s: " << yaml_number(wall_seconds)
    << "   # of the last process (a resumed run: its part)\n";
  return o.str();
}

namespace {

std::string rheology_points_csv(std::span<const dem::RheologyPoint> points) {
  std::ostringstream out;
  out << "# written by " << provenance() << "\n"
      << "# bulk bins of every incline of the rheology sweep; I, mu, phi dimensionless\n"
      << "I,mu,phi\n";
  for (const auto& p : points) {
    out << yaml_number(p.inertial_number) << ',' << yaml_number(p.friction) << ','
        << yaml_number(p.packing_fraction) << '\n';
  }
  return out.str();
}

std::string rheology_calibration_yaml(const DemCase& c, const dem::RheologyFit& f,
                                      std::span<const dem::CycleRecord> records,
                                      double wall_seconds, std::size_t grains) {
  const auto& s = c.scene;
  std::ostringstream o;
  o << "# segrheo calibration: mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) and phi = phi_max - a I\n"
       "# (Jop et al. 2006; da Cruz et al. 2005) from DEM chute flows at several inclines, run by\n"
       "# `segrheo calibrate "
    << c.source
    << "`. Errors are standard errors of the fit.\n"
       "# A continuum case uses it with `calibration: <this file>` in its rheology section.\n"
    << "written_by: \"" << provenance() << "\"\n";
  // Only what the data determine: mu_s, mu_2, I_0 when (RF1) is determined (rheology_fit.hpp),
  // phi_max and phi_slope when phi falls with I.
  o << "provides:\n  rheology:";
  bool any = false;
  if (f.friction_determined) {
    o << "\n    mu_s: " << yaml_number(f.mu_s) << "\n    mu_2: " << yaml_number(f.mu_2)
      << "\n    I_0: " << yaml_number(f.inertial_scale);
    any = true;
  }
  if (f.phi_slope >= 0.0 && f.phi_max > 0.0 && f.phi_max <= 1.0) {
    o << "\n    phi_max: " << yaml_number(f.phi_max)
      << "\n    phi_slope: " << yaml_number(f.phi_slope);
    any = true;
  }
  o << (any ? "\n" : " {}\n");
  if (!f.friction_determined) {
    o << "# mu(I) is not determined by these inclines (see results): more inclines, a wider\n"
         "# range of I, or longer averages\n";
  }
  o << "results:\n"
    << "  mu_s: " << yaml_number(f.mu_s) << "\n  mu_s_error: " << yaml_number(f.mu_s_error)
    << "\n  mu_2: " << yaml_number(f.mu_2) << "\n  mu_2_error: " << yaml_number(f.mu_2_error)
    << "\n  I_0: " << yaml_number(f.inertial_scale)
    << "\n  I_0_error: " << yaml_number(f.inertial_scale_error)
    << "\n  mu_rms_residual: " << yaml_number(f.mu_rms) << "\n  phi_max: " << yaml_number(f.phi_max)
    << "\n  phi_max_error: " << yaml_number(f.phi_max_error)
    << "\n  phi_slope: " << yaml_number(f.phi_slope)
    << "\n  phi_slope_error: " << yaml_number(f.phi_slope_error)
    << "\n  phi_rms_residual: " << yaml_number(f.phi_rms)
    << "\n  friction_converged: " << (f.friction_converged ? "true" : "false")
    << "\n  friction_determined: " << (f.friction_determined ? "true" : "false") << "\n";
  o << "inclines:               # per incline: steady kinetic energy per grain (m_S g d_S)\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    o << "  - {inclination_deg: " << yaml_number(c.rheology.inclines_degrees[k])
      << ", kinetic_energy: " << yaml_number(records[k].kinetic_energy)
      << ", settle_time: " << yaml_number(records[k].hold_duration) << "}\n";
  }
  o << "conditions:\n"
    << "  depth: " << yaml_number(s.depth) << "\n  box: [" << yaml_number(s.lx) << ", "
    << yaml_number(s.lz) << "]\n  average_time: " << yaml_number(c.rheology.average_time)
    << "\n  exclude_base: " << yaml_number(c.rheology.exclude_base)
    << "\n  exclude_surface: " << yaml_number(c.rheology.exclude_surface)
    << "\n  contact: {stiffness: " << yaml_number(s.simulation.contact.k_n)
    << ", friction: " << yaml_number(s.simulation.contact.friction)
    << ", restitution: " << yaml_number(s.simulation.contact.restitution)
    << ", time_step: " << yaml_number(s.simulation.dt) << "}\n  seed: " << s.seed
    << "\n  grains: " << grains << "\n  wall_time_s: " << yaml_number(wall_seconds) << "\n";
  return o.str();
}

// The analysis of the finished cycles, which can still fail (a fit the data do not support):
// then the work directory stays, with every record, and the error says how to go on.
template <class Analysis>
auto analysed(const fs::path& staging, Analysis&& analysis) {
  try {
    return analysis();
  } catch (const std::exception& e) {
    throw SolverError(std::string("the analysis of the finished run failed: ") + e.what() +
                      ". Every record is kept in " + staging.string() +
                      "; more cycles (--resume --cycles N) may give the fit what it needs");
  }
}

}  // namespace

CalibrationReport run_calibration(const DemCase& c, const std::string& case_text,
                                  const CalibrationRunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  const std::string directory = options.output_directory.value_or(c.output.directory);
  fs::path staging_path = fs::path(directory);
  if (staging_path.filename().empty()) staging_path = staging_path.parent_path();
  staging_path += ".incomplete";
  // The lock first: a second process given the same directory (a --restart or --resume of a
  // live run) must not touch the staging directory the first is writing.
  const bool staged_before = fs::exists(staging_path);
  StagedOutput out(directory, Staging::keep);
  // Interrupted: a run started here and left a checkpoint. A staging directory without one (a
  // run that failed before its first checkpoint) holds nothing to continue and is discarded.
  const bool interrupted =
      fs::exists(staging_path / "case.yaml") && resumable_cycles(staging_path) >= 0;
  if (!interrupted && !options.resume) {
    std::error_code ec;
    fs::remove_all(staging_path, ec);
  }
  if (interrupted && !options.resume && !options.restart) {
    throw std::runtime_error("an interrupted run of this output directory is in " +
                             staging_path.string() +
                             ": continue it with --resume or discard it with --restart");
  }
  if (options.resume && !interrupted) {
    throw std::runtime_error(
        staged_before
            ? "--resume: " + staging_path.string() +
                  " holds no checkpoint (the run stopped before its first cycle ended): start "
                  "it again without --resume"
            : "--resume: there is no interrupted run in " + staging_path.string());
  }
  if (options.restart) {
    std::error_code ec;
    fs::remove_all(staging_path, ec);
  }
  fs::create_directories(out.staged("cycles"));

  CalibrationReport report;
  report.output_directory = out.directory().string();
  const auto& proto = c.protocol;
  // The base's top, as make_chute_scene puts it (its thickness plus a base grain's radius).
  const double base_top = c.scene.base.thickness + 0.5 * c.scene.base.diameter;
  std::optional<dem::Simulation> sim;
  std::vector<std::size_t> intruders;
  std::vector<dem::CycleRecord> records;
  int done = 0;
  double earlier_wall = 0.0;  // of the processes before this one (a resumed run)
  if (options.resume) {
    if (read_text_file(out.staged("case.yaml")) != case_text) {
      throw std::runtime_error("--resume: the case file differs from the one the run in " +
                               staging_path.string() + " started from");
    }
    done = resumable_cycles(out.staging());
    if (done < 0) {
      throw std::runtime_error("--resume: no complete checkpoint in " + staging_path.string() +
                               " (use --restart)");
    }
    earlier_wall = earlier_wall_seconds(out);
    dem::SimulationSettings settings = c.scene.simulation;
    // The incline the checkpoint was written at: theta after the start-up, or for the sweep
    // the incline of the last finished one (the first before any).
    const double degrees =
        c.kind == DemScene::rheology
            ? c.rheology.inclines_degrees[static_cast<std::size_t>(std::max(0, done - 1))]
        : c.kind == DemScene::mixture ? c.scene.incline_degrees
                                      : proto.incline_degrees;
    settings.incline = degrees * std::numbers::pi / 180.0;
    sim.emplace(
        dem::read_checkpoint(out.staged(numbered("checkpoint", done, ".bin")).string(), settings));
    const auto types = sim->particles().type();
    for (std::size_t i = 0; i < types.size(); ++i) {
      if (types[i] == dem::kIntruderType) intruders.push_back(sim->particles().id()[i]);
    }
    // In id order, as make_chute_scene listed them: the masses rotate over this order.
    std::sort(intruders.begin(), intruders.end());
    // With fewer cycles asked for than are done (--cycles), the analysis takes the first ones.
    for (int k = 0; k < std::min(done, c.cycles); ++k) {
      const fs::path file = out.staged("cycles") / numbered("cycle", k, ".txt");
      records.push_back(parse_cycle_record(read_text_file(file), file.string()));
    }
    report.resumed_cycles = done;
  } else {
    out.write("case.yaml", case_text);
    auto scene = dem::make_chute_scene(c.scene);
    intruders = scene.intruders;
    sim.emplace(std::move(scene.simulation));
  }
  report.grains = sim->particles().mobile_count();

  // The unit of work: an intruder cycle, one incline of the rheology sweep, or a mixture window.
  const bool sweep_mode = c.kind == DemScene::rheology;
  const bool mixture_mode = c.kind == DemScene::mixture;
  std::optional<dem::IntruderProtocol> protocol;
  std::optional<dem::RheologySweep> sweep;
  std::optional<dem::MixtureRun> mixture;
  if (sweep_mode) {
    sweep.emplace(*sim, base_top, c.rheology);
  } else if (mixture_mode) {
    mixture.emplace(*sim, base_top, c.mixture);
  } else {
    protocol.emplace(*sim, intruders, base_top, proto);
  }
  // Planned simulated time, for the ETA (a hold that needs longer to be steady runs over it).
  const double planned =
      sweep_mode
          ? c.rheology.start_time + c.cycles * (c.rheology.settle_time + c.rheology.average_time)
      : mixture_mode ? c.mixture.start_time + c.cycles * c.mixture.window_time
                     : proto.start_time + proto.start_hold_time - proto.hold_time +
                           c.cycles * (proto.hold_time + proto.track_time);
  // Progress rates over a window of 30-60 s of wall time: `window` starts it, `next_window`
  // (taken 30 s into it) starts the next one once it is 60 s long.
  struct ProgressSample {
    double wall = 0.0, time = 0.0;
    std::int64_t step = 0;
  };
  ProgressSample window{0.0, sim->time(), sim->step_count()};
  std::optional<ProgressSample> next_window;
  const double snapshot_every = c.output.snapshot_interval;
  double next_snapshot = snapshot_every > 0.0
                             ? snapshot_every * std::ceil(sim->time() / snapshot_every + 1e-9)
                             : HUGE_VAL;
  if (snapshot_every > 0.0) fs::create_directories(out.staged("snapshots"));
  const auto monitor = [&](const std::string& phase, int cycle, double time) {
    if (time >= next_snapshot - 1e-9) {
      dem::write_lammps_dump(
          (out.staged("snapshots") / ("dump_" + std::to_string(sim->step_count()) + ".lammpstrj"))
              .string(),
          *sim);
      next_snapshot += snapshot_every;
    }
    if (!options.progress) return;
    CalibrationProgress pr;
    pr.phase = phase;
    pr.cycle = cycle;
    pr.cycles = c.cycles;
    pr.time = time;
    pr.wall_seconds = elapsed();
    const ProgressSample now{pr.wall_seconds, time, sim->step_count()};
    if (!next_window && now.wall - window.wall >= 30.0) next_window = now;
    if (next_window && now.wall - window.wall >= 60.0) {
      window = *next_window;
      next_window = now;
    }
    const double span = now.wall - window.wall;
    const double steps = static_cast<double>(now.step - window.step);
    pr.steps_per_second = span > 0.0 ? steps / span : 0.0;
    pr.particle_steps_per_second = pr.steps_per_second * static_cast<double>(report.grains);
    const double rate = span > 0.0 ? (now.time - window.time) / span : 0.0;
    pr.eta_seconds = rate > 0.0 ? std::max(0.0, planned - time) / rate : 0.0;
    options.progress(pr);
  };

  if (!options.resume) {
    if (protocol) protocol->start_up(monitor);  // the sweep's start-up is part of its incline 0
    dem::write_checkpoint(out.staged(numbered("checkpoint", 0, ".bin")).string(), *sim);
  }
  int this_process = 0;
  for (int k = done; k < c.cycles; ++k) {
    if (options.stop_after_cycles > 0 && this_process == options.stop_after_cycles) {
      report.finished_cycles = k;
      report.wall_seconds = earlier_wall + elapsed();
      return report;  // paused: the work directory stays for --resume
    }
    records.push_back(sweep     ? sweep->run_incline(k, monitor)
                      : mixture ? mixture->run_window(k, monitor)
                                : protocol->run_cycle(k, monitor));
    out.write("cycles/" + numbered("cycle", k, ".txt"), cycle_record_text(records.back()));
    out.write(kWallFile, yaml_number(earlier_wall + elapsed()) + "\n");
    dem::write_checkpoint(out.staged(numbered("checkpoint", k + 1, ".bin")).string(), *sim);
    std::error_code ec;
    fs::remove(out.staged(numbered("checkpoint", k, ".bin")), ec);
    ++this_process;
  }

  report.finished_cycles = c.cycles;
  report.complete = true;
  if (mixture_mode) {
    report.windows = records;
    report.wall_seconds = earlier_wall + elapsed();
    out.write("mixture_profiles.csv", mixture_profiles_csv(records, c.species_names));
    out.write("profile.csv", mixture_last_profile_csv(records.back(), c.species_names));
    out.write("summary.yaml", mixture_summary_yaml(c, records, report.wall_seconds, report.grains,
                                                   "segrheo calibrate " + c.source));
    out.commit();
    return report;
  }
  if (sweep_mode) {
    report.rheology_points = dem::rheology_points(records, c.rheology);
    out.write("rheology_points.csv", rheology_points_csv(report.rheology_points));
    report.rheology =
        analysed(staging_path, [&] { return dem::fit_rheology(report.rheology_points); });
    report.wall_seconds = earlier_wall + elapsed();
    out.write("calibration.yaml", rheology_calibration_yaml(c, *report.rheology, records,
                                                            report.wall_seconds, report.grains));
    out.commit();
    return report;
  }
  out.write("trajectories.csv", trajectories_csv(records));
  report.calibration = analysed(staging_path, [&] {
    return dem::analyse_calibration(records, proto.incline_degrees * std::numbers::pi / 180.0,
                                    proto.tether_height);
  });
  report.wall_seconds = earlier_wall + elapsed();
  out.write("points.csv", points_csv(report.calibration));
  out.write("profile.csv", profile_csv(report.calibration.profile));
  out.write("calibration.yaml",
            calibration_yaml(c, report.calibration, report.wall_seconds, report.grains));
  out.commit();
  return report;
}

}  // namespace segrheo
