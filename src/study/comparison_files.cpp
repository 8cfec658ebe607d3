#include "segrheo/study/comparison_files.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "segrheo/format.hpp"
#include "segrheo/io/gnuplot_plot.hpp"
#include "segrheo/version.hpp"

namespace segrheo {
namespace {

// One colour per species or pair of species in the overlays, the first two those of the
// binary plots' prediction and reference.
constexpr const char* kSeriesColours[] = {"#1f5fa8", "#c03020", "#2a8a3a", "#8a4fb0",
                                          "#d08a10", "#108a8a", "#a04060", "#606060"};

void stats_yaml(std::ostringstream& o, const std::string& name, const SeriesStats& s) {
  o << name << "_rms: " << yaml_number(s.rms, 8) << "\n"
    << name << "_max_abs: " << yaml_number(s.max_abs, 8) << "\n";
  if (s.chi2_per_point)
    o << name << "_chi2_per_point: " << yaml_number(*s.chi2_per_point, 8) << "\n";
}

}  // namespace

std::string comparison_yaml(const ProfileComparison& c, const ReferenceProfile& ref,
                            const ComparisonContext& x) {
  std::ostringstream o;
  o << "# segrheo compare: prediction - reference per reference bin (comparison.csv).\n"
       "# rms = sqrt(mean d^2), chi2_per_point = mean (d / se)^2 where the reference gives se.\n"
       "# Units: y, heights in d_S; u in sqrt(g d_S); f_L dimensionless.\n"
    << "written_by: " << yaml_quoted(provenance()) << "\n"
    << "case: " << yaml_quoted(x.case_source) << "\n"
    << "reference: " << yaml_quoted(x.reference_source) << "\n";
  if (!ref.averaging.empty()) o << "reference_averaging: " << yaml_quoted(ref.averaging) << "\n";
  o << "layer_height: " << yaml_number(c.height, 8) << "   # h of the prediction, from the "
    << x.height_from << "\n";
  if (ref.surface_height) {
    o << "reference_surface: " << yaml_number(*ref.surface_height, 8)
      << "   # where the reference's phi falls to half its bulk value\n";
  }
  o << "y_range: [" << yaml_number(c.y_min, 8) << ", " << yaml_number(c.y_max, 8) << "]\n"
    << "points: " << c.bins.size() << "\n"
    << "points_outside_range: " << c.skipped << "\n";
  stats_yaml(o, "f_L", c.f_L);
  o << "f_L_rms_above_base_layer: " << yaml_number(c.f_L_above_base.rms, 8)
    << "   # bins with y >= 1 d_S only\n";
  if (c.f_L_above_base.chi2_per_point) {
    o << "f_L_chi2_per_point_above_base_layer: " << yaml_number(*c.f_L_above_base.chi2_per_point, 8)
      << "\n";
  }
  if (c.u) stats_yaml(o, "u", *c.u);
  if (c.phi) stats_yaml(o, "phi", *c.phi);
  for (const auto& sp : c.species)
    stats_yaml(o, "f_" + sp.name, sp.stats);  // three or more species
  if (!c.unmatched_species.empty()) {
    o << "species_not_compared: [";
    for (std::size_t k = 0; k < c.unmatched_species.size(); ++k)
      o << (k > 0 ? ", " : "") << yaml_quoted(c.unmatched_species[k]);
    o << "]   # named by only one of prediction and reference\n";
  }
  if (c.skipped > 0) {
    o << "# " << c.skipped << " reference bin(s) outside y_range left out (above the layer: the "
      << "reference's dilated surface, or --height-from reference)\n";
  }
  if (c.f_in_band_share) {
    o << "f_L_in_band_share: " << yaml_number(*c.f_in_band_share, 8)
      << "   # bins whose reference lies in the prediction's band (+- 1.96 se)\n";
  }
  if (c.u_in_band_share) o << "u_in_band_share: " << yaml_number(*c.u_in_band_share, 8) << "\n";
  if (c.separation_rms) {
    o << "separation_rms: " << yaml_number(*c.separation_rms, 8)
      << "   # y_L - y_S against time, over the reference's " << c.t.size() << " times (d_S)\n";
  }
  if (c.separation_fit_ref && c.separation_fit_pred) {
    // The prediction's curve has no noise: its fit is a summary of its shape, without errors.
    const auto fit = [](const PlateauFit& f, bool errors) {
      return "{s_inf: " + yaml_number(f.s_inf, 5) +
             (errors ? ", s_inf_se: " + yaml_number(f.s_inf_se, 3) : std::string()) +
             ", time_constant: " + yaml_number(f.time_constant, 5) +
             (errors ? ", time_constant_se: " + yaml_number(f.time_constant_se, 3)
                     : std::string()) +
             ", determined: " + (f.determined ? "true" : "false") + "}";
    };
    o << "separation_approach_reference: " << fit(*c.separation_fit_ref, true)
      << "   # SA1 over the same times: s_inf in d_S, T in sqrt(d_S/g)\n"
      << "separation_approach_prediction: " << fit(*c.separation_fit_pred, false) << "\n";
    if (c.separation_fit_ref->determined && c.separation_fit_pred->determined) {
      o << "separation_time_constant_ratio: "
        << yaml_number(c.separation_fit_pred->time_constant / c.separation_fit_ref->time_constant,
                       6)
        << "   # the prediction's T over the reference's: > 1, the prediction segregates slower\n";
    } else {
      o << "separation_time_constant_ratio: null   # a fit did not determine its T (a flat "
           "separation, or one not yet bending toward its plateau)\n";
    }
  }
  if (!c.pair_separations.empty()) {
    o << "pair_separations:   # each pair of species adjacent in size: y_upper - y_lower against "
         "time over the same times (d_S); SA1 of each side (s_inf d_S, T sqrt(d_S/g); a "
         "reference that overshoots fitted from there on, and then no ratio); ratio: the "
         "prediction's T over the reference's\n";
    for (const auto& p : c.pair_separations) {
      o << "  - {upper: " << yaml_quoted(p.upper) << ", lower: " << yaml_quoted(p.lower)
        << ", rms: " << yaml_number(p.rms, 6);
      const bool both = p.time_constants_comparable();
      if (p.fit_ref && p.fit_ref->determined) {
        o << ", reference: {s_inf: " << yaml_number(p.fit_ref->s_inf, 5)
          << ", s_inf_se: " << yaml_number(p.fit_ref->s_inf_se, 3)
          << ", time_constant: " << yaml_number(p.fit_ref->time_constant, 5)
          << ", time_constant_se: " << yaml_number(p.fit_ref->time_constant_se, 3) << "}";
      }
      if (p.fit_pred && p.fit_pred->determined) {
        o << ", prediction: {s_inf: " << yaml_number(p.fit_pred->s_inf, 5)
          << ", time_constant: " << yaml_number(p.fit_pred->time_constant, 5) << "}";
      }
      o << (p.overshoots ? ", reference_overshoots: true" : "") << ", time_constant_ratio: "
        << (both ? yaml_number(p.fit_pred->time_constant / p.fit_ref->time_constant, 6)
                 : std::string("null"))
        << "}\n";
    }
  }
  for (const auto& [k, v] : x.extra) o << k << ": " << v << "\n";
  if (!x.notes.empty()) {
    o << "notes:\n";
    for (const auto& n : x.notes) o << "  - " << yaml_quoted(n) << "\n";
  }
  return o.str();
}

std::string comparison_csv(const ProfileComparison& c) {
  std::ostringstream o;
  o << "# written by " << provenance() << "\n";
  o << "# per reference bin: y (d_S above the base), f_L (1) and u (sqrt(g d_S)) of the reference "
       "with their standard errors (nan: not given), the prediction at y, prediction - "
       "reference; phi (1) likewise"
    << (c.species.empty() ? "" : "; f_<name> (1): each species' share likewise")
    << "\ny,f_L_ref,f_L_se,f_L_pred,f_L_diff,u_ref,u_se,u_pred,u_diff,phi_ref,phi_pred";
  for (const auto& sp : c.species) {
    const std::string f = ",f_" + sp.name;
    o << f << "_ref" << f << "_se" << f << "_pred" << f << "_diff";
  }
  o << '\n';
  for (std::size_t k = 0; k < c.bins.size(); ++k) {
    const ComparedBin& b = c.bins[k];
    o << csv_number(b.y) << ',' << csv_number(b.f_ref) << ',' << csv_number(b.f_se) << ','
      << csv_number(b.f_pred) << ',' << csv_number(b.f_pred - b.f_ref) << ',' << csv_number(b.u_ref)
      << ',' << csv_number(b.u_se) << ',' << csv_number(b.u_pred) << ','
      << csv_number(b.u_pred - b.u_ref) << ',' << csv_number(b.phi_ref) << ','
      << csv_number(b.phi_pred);
    for (const auto& sp : c.species) {
      o << ',' << csv_number(sp.reference[k]) << ',' << csv_number(sp.se[k]) << ','
        << csv_number(sp.prediction[k]) << ',' << csv_number(sp.difference(k));
    }
    o << '\n';
  }
  return o.str();
}

std::string prediction_csv(const Prediction& p) {
  const bool band = p.f_L_low.size() == p.y.size();
  const bool u_band = p.u_low.size() == p.y.size();
  std::ostringstream o;
  o << "# written by " << provenance() << "\n";
  o << "# the prediction: y (d_S), f_L (1), u (sqrt(g d_S)); _low, _high: its band (nan: none)"
    << (p.species.empty() ? "" : "; f_<name> (1): each species' share")
    << "\ny,f_L,u,f_L_low,f_L_high,u_low,u_high";
  for (const auto& sp : p.species) o << ",f_" << sp.name;
  o << '\n';
  for (std::size_t k = 0; k < p.y.size(); ++k) {
    o << csv_number(p.y[k]) << ',' << csv_number(p.f_L[k]) << ','
      << csv_number(p.u.empty() ? NAN : p.u[k]) << ',' << csv_number(band ? p.f_L_low[k] : NAN)
      << ',' << csv_number(band ? p.f_L_high[k] : NAN) << ','
      << csv_number(u_band ? p.u_low[k] : NAN) << ',' << csv_number(u_band ? p.u_high[k] : NAN);
    for (const auto& sp : p.species)
      o << ',' << csv_number(k < sp.values.size() ? sp.values[k] : NAN);
    o << '\n';
  }
  return o.str();
}

std::string separation_csv(const ProfileComparison& c) {
  std::ostringstream o;
  o << "# written by " << provenance() << "\n";
  o << "# centre-of-mass separation y_L - y_S of the species (d_S) at time t (sqrt(d_S/g))\n"
    << (c.pair_separations.empty()
            ? ""
            : "# s_<upper>_<lower>: the same for each pair of species adjacent in size (d_S)\n")
    << "t,s_ref,s_pred";
  for (const auto& p : c.pair_separations) {
    const std::string s = ",s_" + p.upper + "_" + p.lower;
    o << s << "_ref" << s << "_pred";
  }
  o << '\n';
  for (std::size_t k = 0; k < c.t.size(); ++k) {
    o << csv_number(c.t[k]) << ',' << csv_number(c.s_ref[k]) << ',' << csv_number(c.s_pred[k]);
    for (const auto& p : c.pair_separations)
      o << ',' << csv_number(p.s_ref[k]) << ',' << csv_number(p.s_pred[k]);
    o << '\n';
  }
  return o.str();
}

std::string comparison_plot_script(const std::string& title, const ProfileComparison& c,
                                   const Prediction& p, bool transient) {
  const bool band = c.f_in_band_share.has_value();
  // The band as one box per prediction point, [low, high] wide and a point spacing high, so
  // that the boxes join into the band between the two curves at every y.
  double half = 0.0;
  for (std::size_t k = 1; k < p.y.size(); ++k) half = std::max(half, 0.5 * (p.y[k] - p.y[k - 1]));
  double y_top = c.height;
  for (const auto& b : c.bins) y_top = std::max(y_top, b.y);
  const auto band_plot = [](int low, int high, double h) {
    std::ostringstream b;
    b << "'prediction.csv' using (0.5*($" << low << "+$" << high << ")):1:" << low << ':' << high
      << ":($1-" << h << "):($1+" << h
      << ") with boxxyerror fs solid 1.0 noborder lc rgb '#c0d8f0' title 'band', ";
    return b.str();
  };
  std::ostringstream s;
  s << "# gnuplot script written by segrheo compare: run `gnuplot plot.gp` in this directory.\n"
    << "set terminal pngcairo size 640,720 enhanced font 'Sans,11'\n"
    << "set datafile separator ','\n"
    << "set datafile commentschars '#'\n"
    << "set datafile missing 'nan'\n"
    << "set key bottom right\n"
    << "set grid\n"
    << "set ylabel 'y / d_S'\n"
    << "set yrange [0:" << fmt_g(y_top, 6) << "]\n"
    << "set title " << gnuplot_quoted(title) << " noenhanced\n"
    << "set output 'f_L.png'\n"
    << "set xlabel 'f_L (large-grain volume fraction)'\n"
    << "set xrange [0:1]\n"
    << "plot " << (band ? band_plot(4, 5, half) : "")
    << "'prediction.csv' using 2:1 with lines lw 2 lc rgb '#1f5fa8' title "
    << gnuplot_quoted("prediction (rms " + fmt_g(c.f_L.rms, 3) + ")") << ", "
    << "'comparison.csv' using 2:1:(column(3) == column(3) ? 1.96*column(3) : 0) with xerrorbars "
       "pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'\n";
  if (c.u) {
    s << "set output 'u.png'\n"
      << "set xlabel 'u / sqrt(g d_S)'\n"
      << "set xrange [0:*]\n"
      << "plot " << (band ? band_plot(6, 7, half) : "")
      << "'prediction.csv' using 3:1 with lines lw 2 lc rgb '#1f5fa8' title "
      << gnuplot_quoted("prediction (rms " + fmt_g(c.u->rms, 3) + ")") << ", "
      << "'comparison.csv' using 6:1:(column(7) == column(7) ? 1.96*column(7) : 0) with "
         "xerrorbars pt 7 ps 0.6 lc rgb '#c03020' title 'reference (95%)'\n";
  }
  if (!c.species.empty()) {
    // Every species compared: its predicted share as a line (column 8 + q of prediction.csv, q
    // its place among the prediction's species) and the reference's with 95% bars
    // (comparison.csv's four columns per species after the eleven of the binary view), one
    // colour per species; names as they are (noenhanced: an underscore is no subscript).
    s << "set output 'f_species.png'\n"
      << "set xlabel 'f (volume fraction of each species)'\n"
      << "set xrange [0:1]\n"
      << "set key below maxrows 3 noenhanced\n"
      << "plot ";
    for (std::size_t n = 0; n < c.species.size(); ++n) {
      const ComparedSpecies& sp = c.species[n];
      const char* colour = kSeriesColours[n % std::size(kSeriesColours)];
      std::size_t column = 0;
      for (std::size_t q = 0; q < p.species.size() && column == 0; ++q)
        if (p.species[q].name == sp.name) column = 8 + q;
      const std::size_t ref = 12 + 4 * n;
      if (n > 0) s << ", ";
      if (column > 0) {
        s << "'prediction.csv' using " << column << ":1 with lines lw 2 lc rgb '" << colour
          << "' title "
          << gnuplot_quoted(sp.name + ": prediction (rms " + fmt_g(sp.stats.rms, 3) + ")") << ", ";
      }
      s << "'comparison.csv' using " << ref << ":1:(column(" << ref + 1 << ") == column(" << ref + 1
        << ") ? 1.96*column(" << ref + 1 << ") : 0) with xerrorbars pt 7 ps 0.5 lc rgb '" << colour
        << "' title " << gnuplot_quoted(sp.name + ": reference (95%)");
    }
    s << "\nset key default\nset key bottom right\n";
  }
  if (transient && !c.t.empty()) {
    s << "set output 'separation.png'\n"
      << "set key bottom right\n"
      << "set xlabel 't / sqrt(d_S/g)'\n"
      << "set ylabel 'y_L - y_S / d_S'\n"
      << "set xrange [*:*]\n"
      << "set yrange [*:*]\n"
      << "plot 'separation.csv' using 1:3 with lines lw 2 lc rgb '#1f5fa8' title "
      << gnuplot_quoted("prediction (rms " + fmt_g(c.separation_rms.value_or(NAN), 3) + ")")
      << ", 'separation.csv' using 1:2 with points pt 7 ps 0.5 lc rgb '#c03020' title "
         "'reference'\n";
    if (!c.pair_separations.empty()) {
      // Each pair adjacent in size: columns 4 + 2 n (reference) and 5 + 2 n (prediction).
      s << "set output 'separation_pairs.png'\n"
        << "set ylabel 'y_{upper} - y_{lower} / d_S'\n"
        << "set key inside bottom right noenhanced\n"
        << "plot ";
      for (std::size_t n = 0; n < c.pair_separations.size(); ++n) {
        const ComparedSeparation& pair = c.pair_separations[n];
        const char* colour = kSeriesColours[n % std::size(kSeriesColours)];
        const std::string name = pair.upper + " - " + pair.lower;
        s << (n > 0 ? ", " : "") << "'separation.csv' using 1:" << 5 + 2 * n
          << " with lines lw 2 lc rgb '" << colour << "' title "
          << gnuplot_quoted(name + ": prediction (rms " + fmt_g(pair.rms, 3) + ")")
          << ", 'separation.csv' using 1:" << 4 + 2 * n << " with points pt 7 ps 0.4 lc rgb '"
          << colour << "' title " << gnuplot_quoted(name + ": reference");
      }
      s << "\nset key enhanced\n";
    }
  }
  s << "unset output\n";
  return s.str();
}

std::string fit_yaml(const ProfileFit& f, const ComparisonContext& x) {
  std::ostringstream o;
  o << "# segrheo fit: least squares of the prediction on the reference (Levenberg-Marquardt).\n"
       "# ci95: linearised 95% interval, value +- t sqrt(C_jj), C = s^2 (J^T J)^-1.\n"
       "# Units as in the case file; rms of f_L (1) and u (sqrt(g d_S)).\n"
    << "written_by: " << yaml_quoted(provenance()) << "\n"
    << "case: " << yaml_quoted(x.case_source) << "\n"
    << "reference: " << yaml_quoted(x.reference_source) << "\n"
    << "points: " << f.points << "\n"
    << "converged: " << (f.converged ? "true" : "false") << "   # " << f.status << "\n"
    << "condition: " << yaml_number(f.condition, 8) << "   # of the scaled J^T J\n"
    << "parameters:\n";
  for (const auto& p : f.parameters) {
    // A pair's key (segregation.pairs[i].k) quoted, for YAML readers that take [ as a flow.
    const bool quote = p.key.find('[') != std::string::npos;
    o << "  " << (quote ? yaml_quoted(p.key) : p.key) << ": {value: " << yaml_number(p.value, 8)
      << ", ci95: [" << yaml_number(p.ci_low, 8) << ", " << yaml_number(p.ci_high, 8)
      << "], se: " << yaml_number(p.se, 8) << ", start: " << yaml_number(p.start, 8)
      << ", determined: " << (p.determined ? "true" : "false")
      << ", at_limit: " << (p.at_limit ? "true" : "false") << "}\n";
  }
  if (f.parameters.size() > 1 && f.correlation.size() == f.parameters.size()) {
    o << "correlation:   # C_ij / sqrt(C_ii C_jj), rows and columns in the order of parameters; "
         "null: a key not determined\n";
    for (const auto& row : f.correlation) {
      o << "  - [";
      for (std::size_t j = 0; j < row.size(); ++j)
        o << (j > 0 ? ", " : "") << (std::isfinite(row[j]) ? yaml_number(row[j], 4) : "null");
      o << "]\n";
    }
  }
  if (f.A) {
    o << "A: {value: " << yaml_number(*f.A, 8);
    if (f.A_low)
      o << ", ci95: [" << yaml_number(*f.A_low, 8) << ", " << yaml_number(*f.A_high, 8) << "]";
    o << "}   # Eq. 7's segregation number at the fit\n";
  }
  o << "rms_before: {f_L: " << yaml_number(f.before.f_L.rms, 8);
  if (f.before.u) o << ", u: " << yaml_number(f.before.u->rms, 8);
  o << "}\nrms_after: {f_L: " << yaml_number(f.after.f_L.rms, 8);
  if (f.after.u) o << ", u: " << yaml_number(f.after.u->rms, 8);
  o << "}\n";
  std::vector<std::string> notes = x.notes;
  notes.insert(notes.end(), f.notes.begin(), f.notes.end());
  if (!notes.empty()) {
    o << "notes:\n";
    for (const auto& n : notes) o << "  - " << yaml_quoted(n) << "\n";
  }
  return o.str();
}

}  // namespace segrheo
