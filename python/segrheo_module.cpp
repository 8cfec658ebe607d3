// The Python module `segrheo` (pybind11): the library's case loading, solvers, compare and fit
// for scripts and notebooks. A case is loaded from a file or built from a dict, changed with
// overrides (the --set of the CLI, validated the same way), solved into numpy arrays; problems
// raise segrheo.ConfigError (a ValueError) or segrheo.SolverError (a RuntimeError) with the
// messages the CLI prints. Units as everywhere: d_S, m_S, m_S g (g = 1). docs/python.md.
#include <yaml-cpp/yaml.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "segrheo/errors.hpp"
#include "segrheo/format.hpp"
#include "segrheo/io/case_loader.hpp"
#include "segrheo/io/text_file.hpp"
#include "segrheo/study/case_parameters.hpp"
#include "segrheo/study/case_runner.hpp"
#include "segrheo/study/compare_case.hpp"
#include "segrheo/study/profile_fit.hpp"
#include "segrheo/study/reference_agreement.hpp"
#include "segrheo/version.hpp"

namespace py = pybind11;

namespace {

// A case as Python sees it: the YAML it came from and the overrides on it, so that more
// overrides are applied to the file's own text and checked as the CLI checks --set.
struct PyCase {
  std::string text, source;
  segrheo::CaseOverrides overrides;
  segrheo::LoadedCase loaded;
};

PyCase load(std::string text, std::string source, segrheo::CaseOverrides overrides) {
  auto loaded = segrheo::load_case_text(text, source, overrides);
  return PyCase{std::move(text), std::move(source), std::move(overrides), std::move(loaded)};
}

// A Python value as the YAML text --set takes: numbers and strings as they print, lists and
// dicts in flow style.
YAML::Node to_yaml(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>());
  if (py::isinstance<py::int_>(v)) return YAML::Node(v.cast<long long>());
  // Floats in their shortest exact form (0.3, not yaml-cpp's 0.29999999999999999).
  if (py::isinstance<py::float_>(v)) return YAML::Node(segrheo::round_trip_text(v.cast<double>()));
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, item] : v.cast<py::dict>())
      map[py::str(k).cast<std::string>()] = to_yaml(item);
    return map;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& item : v) seq.push_back(to_yaml(item));
    return seq;
  }
  // numpy scalars and anything else with a float value.
  return YAML::Node(segrheo::round_trip_text(v.cast<double>()));
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

segrheo::CaseOverrides overrides_of(const py::dict& values) {
  segrheo::CaseOverrides out;
  for (const auto& [k, v] : values) {
    const std::string key = py::str(k).cast<std::string>();
    const YAML::Node node = to_yaml(v);
    out.push_back(segrheo::parse_case_override(
        key + "=" + (node.IsScalar() ? node.Scalar() : yaml_text(node))));
  }
  return out;
}

py::array_t<double> array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict profile_dict(const segrheo::Profile& p) {
  py::dict out;
  const auto& columns = segrheo::profile_columns();
  for (std::size_t k = 0; k < columns.size(); ++k)
    out[py::str(columns[k].name)] = array(p.column(k));
  for (const auto& species : p.species)  // three or more species: f_<name> per species
    out[py::str("f_" + species.name)] = array(species.values);
  return out;
}

py::dict result_dict(const segrheo::SolverResult& r) {
  py::dict out;
  out["profile"] = profile_dict(r.profile);
  py::dict units;
  for (const auto& c : segrheo::profile_columns()) units[py::str(c.name)] = c.unit;
  for (const auto& species : r.profile.species) units[py::str("f_" + species.name)] = "1";
  out["units"] = units;
  py::dict summary, summary_units;
  for (const auto& item : r.summary) {
    summary[py::str(item.key)] = item.value;
    summary_units[py::str(item.key)] = item.unit;
  }
  out["summary"] = summary;
  out["summary_units"] = summary_units;
  out["notes"] = r.notes;
  if (!r.series.rows.empty()) {
    py::dict series;
    for (std::size_t k = 0; k < r.series.columns.size(); ++k) {
      std::vector<double> column;
      for (const auto& row : r.series.rows) column.push_back(row[k]);
      series[py::str(r.series.columns[k].name)] = array(column);
    }
    out["series"] = series;
  }
  if (!r.snapshots.empty()) {  // output.times: a profile at each, in time order
    py::list snapshots;
    for (const auto& snap : r.snapshots) {
      py::dict d;
      d["t"] = snap.time;
      d["profile"] = profile_dict(snap.profile);
      snapshots.append(d);
    }
    out["snapshots"] = snapshots;
  }
  return out;
}

// A reference path, or a list of paths of independent runs of one scene taken together
// (docs/theory.md, RE1-RE3).
using References = std::variant<std::string, std::vector<std::string>>;

// A DEM run's steady average as `--block-time`, `--steady-from` and `--raw-block-errors` set it.
segrheo::LoadedReference reference_of(const References& paths, double block_time,
                                      std::optional<double> steady_from, bool raw_block_errors) {
  if (!(block_time > 0.0)) throw py::value_error("block_time must be > 0");
  segrheo::SteadyAverageOptions steady;
  steady.block_time = block_time;
  steady.correct_for_correlation = !raw_block_errors;
  steady.steady_from = steady_from;
  if (const auto* one = std::get_if<std::string>(&paths))
    return segrheo::load_reference(*one, steady);
  return segrheo::load_references(std::get<std::vector<std::string>>(paths), steady);
}

py::dict stats_dict(const segrheo::SeriesStats& s) {
  py::dict out;
  out["rms"] = s.rms;
  out["max_abs"] = s.max_abs;
  if (s.chi2_per_point) out["chi2_per_point"] = *s.chi2_per_point;
  return out;
}

py::dict comparison_dict(const segrheo::ProfileComparison& c) {
  py::dict out;
  out["f_L"] = stats_dict(c.f_L);
  out["f_L_above_base"] = stats_dict(c.f_L_above_base);
  if (c.u) out["u"] = stats_dict(*c.u);
  // Three or more species: each species both sides name, by name.
  py::dict species;
  for (const auto& sp : c.species) species[py::str(sp.name)] = stats_dict(sp.stats);
  if (!c.species.empty()) out["species"] = species;
  out["height"] = c.height;
  out["y_min"] = c.y_min;
  out["y_max"] = c.y_max;
  std::vector<double> y, f_ref, f_se, f_pred, u_ref, u_se, u_pred;
  for (const auto& b : c.bins) {
    y.push_back(b.y);
    f_ref.push_back(b.f_ref);
    f_se.push_back(b.f_se);
    f_pred.push_back(b.f_pred);
    u_ref.push_back(b.u_ref);
    u_se.push_back(b.u_se);
    u_pred.push_back(b.u_pred);
  }
  py::dict bins;
  bins["y"] = array(y);
  bins["f_L_ref"] = array(f_ref);
  bins["f_L_se"] = array(f_se);
  bins["f_L_pred"] = array(f_pred);
  bins["u_ref"] = array(u_ref);
  bins["u_se"] = array(u_se);
  bins["u_pred"] = array(u_pred);
  for (const auto& sp : c.species) {
    bins[py::str("f_" + sp.name + "_ref")] = array(sp.reference);
    bins[py::str("f_" + sp.name + "_se")] = array(sp.se);
    bins[py::str("f_" + sp.name + "_pred")] = array(sp.prediction);
  }
  out["bins"] = bins;
  // A transient case against a DEM run from its start: the separation y_L - y_S in time, and
  // the approach to the plateau (SA1) fitted to each side.
  if (c.separation_rms) {
    py::dict sep;
    sep["t"] = array(c.t);
    sep["s_ref"] = array(c.s_ref);
    sep["s_pred"] = array(c.s_pred);
    sep["rms"] = *c.separation_rms;
    if (c.separation_fit_ref && c.separation_fit_pred && c.separation_fit_ref->determined &&
        c.separation_fit_pred->determined) {
      sep["time_constant_ref"] = c.separation_fit_ref->time_constant;
      sep["time_constant_ref_se"] = c.separation_fit_ref->time_constant_se;
      sep["time_constant_pred"] = c.separation_fit_pred->time_constant;
      sep["s_inf_ref"] = c.separation_fit_ref->s_inf;
      sep["s_inf_pred"] = c.separation_fit_pred->s_inf;
    }
    // Three or more species: each pair adjacent in size, on the same times.
    py::list pairs;
    for (const auto& p : c.pair_separations) {
      py::dict q;
      q["upper"] = p.upper;
      q["lower"] = p.lower;
      q["s_ref"] = array(p.s_ref);
      q["s_pred"] = array(p.s_pred);
      q["rms"] = p.rms;
      q["reference_overshoots"] = p.overshoots;
      if (p.time_constants_comparable()) {
        q["time_constant_ref"] = p.fit_ref->time_constant;
        q["time_constant_ref_se"] = p.fit_ref->time_constant_se;
        q["time_constant_pred"] = p.fit_pred->time_constant;
        q["s_inf_ref"] = p.fit_ref->s_inf;
        q["s_inf_pred"] = p.fit_pred->s_inf;
      }
      pairs.append(q);
    }
    if (!c.pair_separations.empty()) sep["pairs"] = pairs;
    out["separation"] = sep;
  }
  return out;
}

py::dict agreement_stats_dict(const segrheo::AgreementStats& s) {
  py::dict out;
  out["rms"] = s.rms;
  out["max_abs"] = s.max_abs;
  out["points"] = s.points;
  if (s.chi2_per_point) out["chi2_per_point"] = *s.chi2_per_point;
  if (s.within_95) out["within_95"] = *s.within_95;
  return out;
}

segrheo::ComparisonOptions range_of(std::optional<double> y_min, std::optional<double> y_max) {
  segrheo::ComparisonOptions o;
  o.y_min = y_min;
  o.y_max = y_max;
  return o;
}

}  // namespace

PYBIND11_MODULE(segrheo, m) {
  m.doc() =
      "segrheo: size segregation and rheology of granular chute flows (force-based theory of "
      "Tripathi et al., PRE 103, L031301, 2021). Units d_S, m_S, m_S g.";
  m.attr("__version__") = segrheo::version();

  // The CLI's messages: a ConfigError's text is every issue, "file:line: 'key': message".
  py::register_exception<segrheo::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<segrheo::SolverError>(m, "SolverError", PyExc_RuntimeError);

  py::class_<PyCase>(m, "Case",
                     "A validated case: load_case(path) or case_from_dict(d); with_values() "
                     "returns a changed copy")
      .def_property_readonly("source", [](const PyCase& c) { return c.source; })
      .def_property_readonly("overrides",
                             [](const PyCase& c) {
                               std::vector<std::string> out;
                               for (const auto& o : c.overrides) out.push_back(o.text());
                               return out;
                             })
      .def_property_readonly("warnings", [](const PyCase& c) { return c.loaded.warnings; })
      .def_property_readonly("method", [](const PyCase& c) { return c.loaded.value.solver.method; })
      .def(
          "value",
          [](const PyCase& c, const std::string& key) {
            try {
              return segrheo::case_parameter(c.loaded.value, key);
            } catch (const std::invalid_argument& e) {
              throw py::key_error(e.what());
            }
          },
          py::arg("key"), "A real value of the case by its dotted key, e.g. 'segregation.k'")
      .def(
          "with_values",
          [](const PyCase& c, const py::dict& values) {
            auto all = c.overrides;
            for (auto& o : overrides_of(values)) all.push_back(std::move(o));
            return load(c.text, c.source, std::move(all));
          },
          py::arg("values"),
          "A copy with values set by dotted key ({'segregation.k': 0.5}), validated as the "
          "file's own")
      .def("resolved_yaml",
           [](const PyCase& c) { return segrheo::resolved_case_yaml(c.loaded.value); })
      .def("__repr__", [](const PyCase& c) {
        return "<segrheo.Case " + c.source + " (" + c.loaded.value.solver.method + ")>";
      });

  m.def(
      "load_case",
      [](const std::string& path, const py::dict& values) {
        return load(segrheo::read_case_file(path), path, overrides_of(values));
      },
      py::arg("path"), py::arg("values") = py::dict(),
      "Reads and validates a case file; values: {dotted key: value} set as with --set");
  m.def(
      "case_from_dict",
      [](const py::dict& d, const std::string& source) {
        return load(yaml_text(to_yaml(d)), source, {});
      },
      py::arg("case"), py::arg("source") = "<dict>",
      "A case from a dict of its sections ({'mixture': {'size_ratio': 1.5, ...}, ...}); paths "
      "in it are relative to the working directory");
  m.def(
      "solve",
      [](const PyCase& c) {
        segrheo::SolverResult r;
        {
          py::gil_scoped_release release;
          r = segrheo::solve_case(c.loaded.value);
        }
        return result_dict(r);
      },
      py::arg("case"),
      "Solves without writing: {'profile': {column: array}, 'units', 'summary', 'summary_units', "
      "'notes', 'series' (transient), 'snapshots' (output.times: [{'t', 'profile'}])}");
  m.def(
      "run",
      [](const PyCase& c, const std::optional<std::string>& out, bool plot) {
        segrheo::RunOptions o;
        o.output_directory = out;
        o.plot = plot;
        segrheo::RunReport report;
        {
          py::gil_scoped_release release;
          report = segrheo::run_case(c.loaded.value, o);
        }
        py::dict d = result_dict(report.result);
        d["directory"] = report.output_directory;
        d["notices"] = report.notices;
        return d;
      },
      py::arg("case"), py::arg("out") = py::none(), py::arg("plot") = false,
      "Solves and writes the output directory (out, or the case's output.directory) whole");
  m.def(
      "compare",
      [](const PyCase& c, const References& reference, std::optional<double> y_min,
         std::optional<double> y_max, const std::string& height_from, double block_time,
         std::optional<double> steady_from, bool raw_block_errors) {
        if (height_from != "case" && height_from != "reference")
          throw py::value_error("height_from must be 'case' or 'reference'");
        const auto ref = reference_of(reference, block_time, steady_from, raw_block_errors);
        segrheo::CompareOptions o;
        o.range = range_of(y_min, y_max);
        o.height_from_reference = height_from == "reference";
        const auto cmp = segrheo::compare_case(c.loaded.value, ref, o);
        py::dict d = comparison_dict(cmp.comparison);
        d["steady_shown"] = ref.shown_steady;
        d["prediction"] = result_dict(cmp.result);
        return d;
      },
      py::arg("case"), py::arg("reference"), py::arg("y_min") = py::none(),
      py::arg("y_max") = py::none(), py::arg("height_from") = "case", py::arg("block_time") = 100.0,
      py::arg("steady_from") = py::none(), py::arg("raw_block_errors") = false,
      "Measures the case against reference data (a DEM mixture run directory or a CSV, or a list "
      "of independent runs of one scene taken together), as `segrheo compare`: {'f_L': {'rms', "
      "'max_abs', 'chi2_per_point'}, 'u', 'bins', ...}");
  m.def(
      "compare_references",
      [](const References& a, const References& b, std::optional<double> y_min,
         std::optional<double> y_max, double block_time, std::optional<double> steady_from,
         bool raw_block_errors) {
        const auto ra = reference_of(a, block_time, steady_from, raw_block_errors),
                   rb = reference_of(b, block_time, steady_from, raw_block_errors);
        const auto r = segrheo::compare_references(ra.profile, rb.profile, range_of(y_min, y_max));
        py::dict d;
        d["f_L"] = agreement_stats_dict(r.f_L);
        d["f_L_above_base"] = agreement_stats_dict(r.f_L_above_base);
        if (r.u) d["u"] = agreement_stats_dict(*r.u);
        if (r.phi) d["phi"] = agreement_stats_dict(*r.phi);
        py::dict species;
        for (const auto& [name, s] : r.species) species[py::str(name)] = agreement_stats_dict(s);
        if (!r.species.empty()) d["species"] = species;
        d["y_min"] = r.y_min;
        d["y_max"] = r.y_max;
        d["unmatched"] = r.unmatched;
        d["steady_shown"] = py::make_tuple(ra.shown_steady, rb.shown_steady);
        std::vector<double> y, fa, fa_se, fb, fb_se;
        for (const auto& bin : r.bins) {
          y.push_back(bin.y);
          fa.push_back(bin.f_a);
          fa_se.push_back(bin.f_a_se);
          fb.push_back(bin.f_b);
          fb_se.push_back(bin.f_b_se);
        }
        py::dict bins;
        bins["y"] = array(y);
        bins["f_L_a"] = array(fa);
        bins["f_L_a_se"] = array(fa_se);
        bins["f_L_b"] = array(fb);
        bins["f_L_b_se"] = array(fb_se);
        d["bins"] = bins;
        d["notes"] = r.notes;
        return d;
      },
      py::arg("a"), py::arg("b"), py::arg("y_min") = py::none(), py::arg("y_max") = py::none(),
      py::arg("block_time") = 100.0, py::arg("steady_from") = py::none(),
      py::arg("raw_block_errors") = false,
      "Two references of one scene (two DEM mixture runs, or a run and a CSV) against each other, "
      "as `segrheo compare DEM_RUN REFERENCE`: b - a per common bin with the combined standard "
      "error; {'f_L': {'rms', 'chi2_per_point', 'within_95', ...}, 'u', 'phi', 'bins', ...}");
  m.def(
      "fit",
      [](const PyCase& c, const References& reference, const std::vector<std::string>& free,
         const std::string& on, std::optional<double> y_min, std::optional<double> y_max,
         double block_time, std::optional<double> steady_from, bool raw_block_errors) {
        if (on != "f_L" && on != "f_L,u") throw py::value_error("on must be 'f_L' or 'f_L,u'");
        const auto ref = reference_of(reference, block_time, steady_from, raw_block_errors);
        segrheo::check_same_scene(c.loaded.value, ref.profile);
        segrheo::FitOptions f;
        f.free = free;
        f.on_u = on == "f_L,u";
        f.range = range_of(y_min, y_max);
        for (const auto& k : free) {
          try {
            (void)segrheo::case_parameter(c.loaded.value, k);
          } catch (const std::invalid_argument& e) {
            throw py::key_error(e.what());
          }
        }
        const auto fit = segrheo::fit_case(c.loaded.value, ref.profile, f);
        py::dict d;
        py::dict parameters;
        for (const auto& p : fit.parameters) {
          py::dict q;
          q["value"] = p.value;
          q["start"] = p.start;
          q["se"] = p.se;
          q["ci95"] = py::make_tuple(p.ci_low, p.ci_high);
          q["determined"] = p.determined;
          q["at_limit"] = p.at_limit;
          parameters[py::str(p.key)] = q;
        }
        d["parameters"] = parameters;
        // The free keys' correlations, in the order of `free` (NaN: a key not determined).
        const auto n = static_cast<py::ssize_t>(fit.correlation.size());
        py::array_t<double> corr({n, n});
        auto cells = corr.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i)
          for (py::ssize_t j = 0; j < n; ++j)
            cells(i, j) = fit.correlation[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        d["correlation"] = corr;
        d["f_L_rms_before"] = fit.before.f_L.rms;
        d["f_L_rms_after"] = fit.after.f_L.rms;
        d["converged"] = fit.converged;
        d["notes"] = fit.notes;
        if (fit.A) d["A"] = *fit.A;
        // The fitted case, as a Case of its own (its resolved YAML, loaded again).
        d["case"] = load(segrheo::resolved_case_yaml(fit.fitted), c.source + " (fitted)", {});
        return d;
      },
      py::arg("case"), py::arg("reference"), py::arg("free"), py::arg("on") = "f_L",
      py::arg("y_min") = py::none(), py::arg("y_max") = py::none(), py::arg("block_time") = 100.0,
      py::arg("steady_from") = py::none(), py::arg("raw_block_errors") = false,
      "Fits the free keys to the reference by least squares, as `segrheo fit`");
}
