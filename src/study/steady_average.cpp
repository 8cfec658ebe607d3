#include "segrheo/study/steady_average.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segrheo/dem/protocol/mixture_run.hpp"
#include "segrheo/format.hpp"
#include "segrheo/study/least_squares.hpp"

namespace segrheo {

double integrated_correlation_time(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 8) return 1.0;
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(n);
  double c0 = 0.0;
  for (const double v : x) c0 += (v - mean) * (v - mean);
  if (!(c0 > 0.0)) return 1.0;
  // Sokal's window: the smallest M with M >= 5 tau(M), and M below a quarter of the series.
  double tau = 1.0;
  for (std::size_t k = 1; k < n / 4; ++k) {
    double ck = 0.0;
    for (std::size_t i = 0; i + k < n; ++i) ck += (x[i] - mean) * (x[i + k] - mean);
    tau += 2.0 * ck / c0;
    if (static_cast<double>(k) >= 5.0 * tau) break;
  }
  return tau;
}

PlateauFit fit_plateau(std::span<const double> t, std::span<const double> s) {
  const auto m = static_cast<Eigen::Index>(t.size());
  if (m < 4 || s.size() != t.size()) {
    throw std::invalid_argument("fit_plateau: need at least four (t, s) points");
  }
  PlateauFit fit;
  fit.t_first = t.front();
  fit.t_last = t.back();
  const double span = fit.t_last - fit.t_first;
  // Parameters (s_inf, s_0, log T): the logarithm keeps T positive.
  const auto residual = [&](const Eigen::VectorXd& p) {
    const double time_constant = std::exp(p[2]);
    Eigen::VectorXd r(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto i = static_cast<std::size_t>(k);
      r[k] = p[0] - (p[0] - p[1]) * std::exp(-(t[i] - fit.t_first) / time_constant) - s[i];
    }
    return r;
  };
  const double scale = std::max(1e-3, std::abs(s.back() - s.front()));
  Eigen::VectorXd start(3);
  start << s.back(), s.front(), std::log(std::max(1e-6, span / 3.0));
  Eigen::VectorXd step(3);
  step << 1e-4 * scale, 1e-4 * scale, 1e-4;
  const LeastSquaresResult r = least_squares(residual, start, m, step);
  fit.s_inf = r.x[0];
  fit.s_0 = r.x[1];
  fit.time_constant = std::exp(r.x[2]);
  // SA5: the residuals of successive windows are correlated (the separation fluctuates slowly),
  // so the covariance, which takes them as independent, is scaled by their integrated
  // autocorrelation time.
  fit.residual_tau = integrated_correlation_time(
      std::span<const double>(r.residual.data(), static_cast<std::size_t>(r.residual.size())));
  const double inflation = std::max(1.0, fit.residual_tau);
  fit.s_inf_se = std::sqrt(inflation * r.covariance(0, 0));
  fit.time_constant_se = fit.time_constant * std::sqrt(inflation * r.covariance(2, 2));
  fit.approach = 1.0 - std::exp(-span / fit.time_constant);
  fit.rms = std::sqrt(r.rss / static_cast<double>(m));
  fit.converged = r.converged;
  fit.determined = r.converged && r.undetermined.empty() && std::isfinite(fit.s_inf_se) &&
                   std::isfinite(fit.time_constant_se) && std::isfinite(fit.time_constant);
  return fit;
}

namespace {

// Mean and standard error of a series of successive windows: the error is scaled by the series'
// integrated autocorrelation time (SA5), since successive windows are not independent.
MeanAndError mean_and_error(const std::vector<double>& x) {
  MeanAndError m;
  m.n = static_cast<int>(x.size());
  if (x.empty()) return m;
  for (const double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double s2 = 0.0;
  for (const double v : x) s2 += (v - m.mean) * (v - m.mean);
  m.se = x.size() > 1
             ? std::sqrt(s2 / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()) *
                         std::max(1.0, integrated_correlation_time(x)))
             : std::nan("");
  return m;
}

// SA3 of the header, per window with every species' displacement: two species from f_L and r,
// three or more from each species' share and diameter (options.diameters).
std::optional<MixtureDiffusivity> mixture_diffusivity(
    const std::vector<const dem::CycleRecord*>& windows, const SteadyAverageOptions& o) {
  const std::size_t species = o.diameters.empty() ? 2 : o.diameters.size();
  const std::vector<double> diameters =
      o.diameters.empty() ? std::vector<double>{1.0, o.size_ratio} : o.diameters;
  std::vector<std::vector<double>> b(species);
  std::vector<double> bm, rate, height;
  for (const auto* w : windows) {
    const bool many = species > 2;
    if (w->msd_tracked == 0 || w->msd_tracked_large == 0) continue;
    if (many && w->msd_diffusion_species.size() != species) continue;
    const auto& p = w->profile;
    if (many && p.species_fractions.size() != species) continue;
    // u(y) = a + gammadot y over the bins in the band (least squares), each share their mean.
    double n = 0.0, sy = 0.0, su = 0.0, syy = 0.0, syu = 0.0;
    std::vector<double> sf(species, 0.0);
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      if (std::abs(p.y[k] - w->msd_height) > o.msd_band) continue;
      n += 1.0;
      sy += p.y[k];
      su += p.u[k];
      syy += p.y[k] * p.y[k];
      syu += p.y[k] * p.u[k];
      if (many) {
        for (std::size_t m = 0; m < species; ++m) sf[m] += p.species_fractions[m][k];
      } else {
        sf[1] += p.large_fraction.empty() ? 0.0 : p.large_fraction[k];
      }
    }
    const double det = n * syy - sy * sy;
    if (n < 2.0 || !(det > 0.0)) continue;
    const double gammadot = (n * syu - sy * su) / det;
    if (!(gammadot > 0.0)) continue;
    const std::vector<double> d =
        many ? w->msd_diffusion_species
             : std::vector<double>{w->msd_diffusion, w->msd_diffusion_large};
    double total = 0.0;
    if (many) {
      for (const double f : sf) total += f;
    } else {
      total = n;
      sf[0] = n - sf[1];
    }
    if (!(total > 0.0)) continue;
    double d_mix = 0.0, flux = 0.0;  // sum f_m d_m and sum f_m D_m, the shares normalised
    for (std::size_t m = 0; m < species; ++m) {
      const double f = sf[m] / total;
      d_mix += f * diameters[m];
      flux += f * d[m];
      b[m].push_back(d[m] / (diameters[m] * diameters[m] * gammadot));
    }
    bm.push_back(flux / (d_mix * d_mix * gammadot));
    rate.push_back(gammadot);
    height.push_back(w->msd_height);
  }
  if (bm.empty()) return std::nullopt;
  MixtureDiffusivity out{mean_and_error(b.front()), mean_and_error(b.back()), mean_and_error(bm),
                         mean_and_error(rate),      mean_and_error(height),   {}};
  if (species > 2)
    for (const auto& x : b) out.b_species.push_back(mean_and_error(x));
  return out;
}

// SA4's ratio for one quantity: x[k][b] per block k and bin b (NaN where a block has no grains),
// each long block the mean of m consecutive blocks, weighted by w[k][b] where given (f_L, u and
// the shares are phi-weighted, as the volumes in a slab are); over the first m L blocks and the
// bins in `bins`.
double long_block_growth(const std::vector<std::vector<double>>& x,
                         const std::vector<std::vector<double>>* w, std::size_t m,
                         std::size_t long_blocks, const std::vector<std::size_t>& bins) {
  const auto variance_of_mean = [](const std::vector<double>& v) {
    double sum = 0.0, sum2 = 0.0;
    for (const double a : v) sum += a;
    const double mean = sum / static_cast<double>(v.size());
    for (const double a : v) sum2 += (a - mean) * (a - mean);
    const auto n = static_cast<double>(v.size());
    return sum2 / (n - 1.0) / n;
  };
  double short_sum = 0.0, long_sum = 0.0;
  for (const std::size_t b : bins) {
    std::vector<double> shorts, longs;
    for (std::size_t l = 0; l < long_blocks; ++l) {
      double sum = 0.0, weight = 0.0;
      for (std::size_t k = l * m; k < (l + 1) * m; ++k) {
        if (std::isnan(x[k][b])) continue;
        const double wk = w ? (*w)[k][b] : 1.0;
        sum += wk * x[k][b];
        weight += wk;
        shorts.push_back(x[k][b]);
      }
      if (weight > 0.0) longs.push_back(sum / weight);
    }
    if (longs.size() < 2 || shorts.size() < 2) continue;
    short_sum += variance_of_mean(shorts);
    long_sum += variance_of_mean(longs);
  }
  return short_sum > 0.0 ? long_sum / short_sum : 1.0;
}

}  // namespace

std::size_t separation_turning_point(std::span<const double> s) {
  const std::size_t n = s.size();
  if (n < 20) return 0;
  const auto mean_of = [&](std::size_t a, std::size_t b) {
    double sum = 0.0;
    for (std::size_t k = a; k < b; ++k) sum += s[k];
    return sum / static_cast<double>(b - a);
  };
  // Running means over five windows, centred (the ends over those there are).
  std::vector<double> smooth(n);
  for (std::size_t i = 0; i < n; ++i) smooth[i] = mean_of(i < 2 ? 0 : i - 2, std::min(n, i + 3));
  // The last of equal extremes, so that a plateau reached at the extreme counts from its end.
  std::size_t hi = 0, lo = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (smooth[i] >= smooth[hi]) hi = i;
    if (smooth[i] <= smooth[lo]) lo = i;
  }
  const double range = smooth[hi] - smooth[lo], end = mean_of(n - 5, n);
  if (!(range > 0.0)) return 0;
  const auto usable = [&](std::size_t i) { return i > 0 && i + 10 < n; };  // ten windows after
  if (usable(hi) && smooth[hi] - end > 0.05 * range) return hi;
  if (usable(lo) && end - smooth[lo] > 0.05 * range) return lo;
  return 0;
}

SteadyAverage steady_average(std::span<const dem::CycleRecord> windows, double window_time,
                             const SteadyAverageOptions& options) {
  if (!(window_time > 0.0) || !(options.block_time >= window_time)) {
    throw std::invalid_argument("steady_average: block time shorter than a window");
  }
  SteadyAverage out;
  ReferenceProfile& ref = out.profile;
  std::vector<double> separation;
  for (const auto& w : windows) {
    const auto centres = dem::species_centres(w.profile);
    ref.t.push_back(w.start_time + 0.5 * window_time);
    ref.centre_large.push_back(centres.large);
    ref.centre_small.push_back(centres.small);
    separation.push_back(centres.large - centres.small);
    const auto each = dem::each_species_centre(w.profile);
    if (ref.t.size() == 1) ref.species_centre.resize(each.size());  // the first window's count
    if (each.size() != ref.species_centre.size())
      throw std::invalid_argument("steady_average: windows of different species counts");
    for (std::size_t k = 0; k < each.size(); ++k) ref.species_centre[k].push_back(each[k]);
  }
  if (windows.size() >= 4) {
    out.plateau = fit_plateau(ref.t, separation);
    out.shown_steady = out.plateau.converged && out.plateau.approach >= options.approach_share;
  } else {
    out.notes.push_back("fewer than four windows: no plateau fit");
  }
  const double ln_share = std::log(1.0 / (1.0 - options.approach_share));
  double t98 = out.plateau.t_first + out.plateau.time_constant * ln_share;
  // Three or more species: each pair adjacent in size has to have settled as well. The fit that
  // fails (least approach made) or that sets the start is named in the notes.
  double worst_approach = out.plateau.approach;
  std::string worst, latest;  // worst empty: the largest and the smallest species' separation
  const double outer_t98 = t98;
  if (windows.size() >= 4 && ref.species_centre.size() >= 3) {
    for (std::size_t k = 0; k + 1 < ref.species_centre.size(); ++k) {
      std::vector<double> s(ref.t.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = ref.species_centre[k + 1][i] - ref.species_centre[k][i];
      const std::size_t from_index = separation_turning_point(s);
      const PlateauFit pair =
          fit_plateau(std::span(ref.t).subspan(from_index), std::span(s).subspan(from_index));
      out.pair_plateaus.push_back(pair);
      const std::string which =
          "the species " + std::to_string(k + 1) + " and " + std::to_string(k + 2) + " by size";
      // A flat pair (its fitted change within three times its scatter) has nothing to settle; one
      // whose T the run does not determine but that changes is still sorting: not steady.
      const bool flat = !(std::abs(pair.s_inf - pair.s_0) > 3.0 * pair.rms);
      if (!pair.determined) {
        if (flat) {
          out.notes.push_back(which + " hardly separate: their approach is not used");
        } else {
          out.shown_steady = false;
          if (worst.empty() || pair.approach < worst_approach) {
            worst_approach = std::min(worst_approach, pair.approach);
            worst = "the separation of " + which + " (still sorting, its T not determined)";
          }
        }
        continue;
      }
      const double pair_t98 = pair.t_first + pair.time_constant * ln_share;
      if (pair_t98 > t98) {
        t98 = pair_t98;
        latest = which;
      }
      if (pair.approach < options.approach_share) out.shown_steady = false;
      if (pair.approach < worst_approach) {
        worst_approach = pair.approach;
        worst = "the separation of " + which;
      }
    }
  }
  double from = options.steady_from.value_or(t98);
  if (!options.steady_from && out.shown_steady && !latest.empty()) {
    out.notes.push_back("averaged from t = " + fmt_g(t98, 4) + ", where the separation of " +
                        latest + " has made " + fmt_g(100.0 * options.approach_share, 3) +
                        "% of its approach (the largest and the smallest species' at t = " +
                        fmt_g(outer_t98, 4) + ")");
  }
  if (!options.steady_from && !out.shown_steady) {
    // Not steady by the fits' own measure: the last half, said as such.
    from = windows.empty() ? 0.0
                           : windows.front().start_time +
                                 0.5 * (windows.back().start_time - windows.front().start_time);
    out.notes.push_back("the run has not made " + fmt_g(100.0 * options.approach_share, 3) +
                        "% of " +
                        (worst.empty() ? "its fitted approach to the plateau"
                                       : "the fitted approach to the plateau of " + worst) +
                        " (made " + fmt_g(100.0 * worst_approach, 3) +
                        "%); averaged over its last half, which is not shown steady");
  }
  const auto per_block = static_cast<std::size_t>(std::lround(options.block_time / window_time));
  std::vector<const dem::CycleRecord*> used;
  for (const auto& w : windows) {
    if (w.start_time >= from - 1e-9 * std::max(1.0, std::abs(from))) used.push_back(&w);
  }
  const std::size_t blocks = used.size() / per_block;
  if (blocks < 2) {
    throw std::invalid_argument("steady_average: fewer than two blocks of " +
                                fmt_g(options.block_time) + " time units after t = " + fmt_g(from) +
                                " (a longer run, or an earlier --steady-from)");
  }
  if (used.size() % per_block != 0) {
    out.notes.push_back(std::to_string(used.size() % per_block) +
                        " window(s) at the end left out (not a whole block)");
  }
  out.steady_from = used.front()->start_time;
  out.blocks = static_cast<int>(blocks);
  out.windows = static_cast<int>(blocks * per_block);

  std::size_t bins = 0;
  const std::vector<double>* grid = nullptr;
  for (const auto* w : used) {
    if (w->profile.y.size() > bins) {
      bins = w->profile.y.size();
      grid = &w->profile.y;
    }
  }
  // Every species' share too where every window has them (three or more species).
  const std::size_t n_species = used.front()->profile.species_fractions.size();
  for (const auto* w : used) {
    if (w->profile.species_fractions.size() != n_species)
      throw std::invalid_argument("steady_average: windows with different numbers of species");
  }
  // Per block and bin: mean phi, phi-weighted f_L, u and species shares.
  std::vector<std::vector<double>> phi(blocks, std::vector<double>(bins, 0.0));
  auto f = phi, u = phi;
  std::vector<std::vector<std::vector<double>>> f_n(n_species, phi);
  for (std::size_t k = 0; k < blocks; ++k) {
    std::vector<double> volume(bins, 0.0), large(bins, 0.0), flow(bins, 0.0);
    std::vector<std::vector<double>> share(n_species, std::vector<double>(bins, 0.0));
    for (std::size_t j = 0; j < per_block; ++j) {
      const auto& p = used[k * per_block + j]->profile;
      if (p.large_fraction.size() != p.y.size()) {
        throw std::invalid_argument("steady_average: a window without f_L (not a mixture run)");
      }
      for (std::size_t b = 0; b < p.y.size(); ++b) {
        volume[b] += p.phi[b];
        large[b] += p.phi[b] * p.large_fraction[b];
        flow[b] += p.phi[b] * p.u[b];
        for (std::size_t n = 0; n < n_species; ++n)
          share[n][b] += p.phi[b] * p.species_fractions[n].at(b);
      }
    }
    for (std::size_t b = 0; b < bins; ++b) {
      phi[k][b] = volume[b] / static_cast<double>(per_block);
      f[k][b] = volume[b] > 0.0 ? large[b] / volume[b] : std::nan("");
      u[k][b] = volume[b] > 0.0 ? flow[b] / volume[b] : std::nan("");
      for (std::size_t n = 0; n < n_species; ++n)
        f_n[n][k][b] = volume[b] > 0.0 ? share[n][b] / volume[b] : std::nan("");
    }
  }
  ref.species_f.assign(n_species, {});
  ref.species_f_se.assign(n_species, {});
  const auto mean_se = [&](const std::vector<std::vector<double>>& x, std::size_t b) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < blocks; ++k) {
      if (std::isnan(x[k][b])) continue;
      sum += x[k][b];
      ++n;
    }
    const double mean = sum / n;
    for (std::size_t k = 0; k < blocks; ++k) {
      if (!std::isnan(x[k][b])) sum2 += (x[k][b] - mean) * (x[k][b] - mean);
    }
    return std::pair{mean, n > 1 ? std::sqrt(sum2 / (n - 1) / n) : std::nan("")};
  };
  std::vector<std::size_t> kept;  // the bins the profile reports
  for (std::size_t b = 0; b < bins; ++b) {
    int present = 0;
    for (std::size_t k = 0; k < blocks; ++k) present += std::isnan(f[k][b]) ? 0 : 1;
    if (2 * present < static_cast<int>(blocks) || present < 2) continue;
    kept.push_back(b);
    const auto [p, p_se] = mean_se(phi, b);
    const auto [fl, fl_se] = mean_se(f, b);
    const auto [ux, ux_se] = mean_se(u, b);
    ref.y.push_back((*grid)[b]);
    ref.phi.push_back(p);
    ref.phi_se.push_back(p_se);
    ref.f_L.push_back(fl);
    ref.f_L_se.push_back(fl_se);
    ref.u.push_back(ux);
    ref.u_se.push_back(ux_se);
    ref.lines.push_back(0);
    for (std::size_t n = 0; n < n_species; ++n) {
      const auto [fn, fn_se] = mean_se(f_n[n], b);
      ref.species_f[n].push_back(fn);
      ref.species_f_se[n].push_back(fn_se);
    }
  }
  // SA4: the errors against those of the longest blocks with at least min_long_blocks of them.
  const std::size_t min_long = static_cast<std::size_t>(std::max(2, options.min_long_blocks));
  const std::size_t m = blocks / min_long;
  std::string correlation_note;
  if (m >= 2) {
    BlockCorrelation c;
    const std::size_t long_blocks = blocks / m;
    c.long_block_time = static_cast<double>(m * per_block) * window_time;
    c.long_blocks = static_cast<int>(long_blocks);
    c.phi = long_block_growth(phi, nullptr, m, long_blocks, kept);
    c.f_L = long_block_growth(f, &phi, m, long_blocks, kept);
    c.u = long_block_growth(u, &phi, m, long_blocks, kept);
    for (std::size_t n = 0; n < n_species; ++n)
      c.species.push_back(long_block_growth(f_n[n], &phi, m, long_blocks, kept));
    c.applied = options.correct_for_correlation;
    if (c.applied) {
      const auto scale = [](std::vector<double>& se, double g) {
        const double k = std::sqrt(std::max(1.0, g));
        for (auto& e : se) e *= k;
      };
      scale(ref.phi_se, c.phi);
      scale(ref.f_L_se, c.f_L);
      scale(ref.u_se, c.u);
      for (std::size_t n = 0; n < n_species; ++n) scale(ref.species_f_se[n], c.species[n]);
    }
    correlation_note = "; against " + std::to_string(long_blocks) + " blocks of " +
                       fmt_g(c.long_block_time) +
                       " the errors' squares grow by g = " + fmt_g(c.f_L, 3) + " (f_L), " +
                       fmt_g(c.u, 3) + " (u), " + fmt_g(c.phi, 3) + " (phi)" +
                       (c.applied ? ", and are multiplied by max(1, g) (SA4)"
                                  : ", not applied (SA2's errors as they are)");
    out.correlation = c;
  } else {
    correlation_note = "; fewer than " + std::to_string(2 * min_long) +
                       " blocks: no check of the errors against longer blocks (SA4)";
    out.notes.push_back("only " + std::to_string(blocks) + " blocks of " +
                        fmt_g(options.block_time) +
                        ": the standard errors are not checked against longer blocks (SA4) and "
                        "may understate a slowly fluctuating flow's");
  }
  ref.surface_height = half_bulk_height(ref.y, ref.phi);
  if (options.size_ratio >= 1.0 || !options.diameters.empty())
    out.diffusivity = mixture_diffusivity(used, options);
  ref.averaging = std::to_string(out.windows) + " windows from t = " + fmt_g(out.steady_from) +
                  " to " + fmt_g(out.steady_from + out.windows * window_time) + " in " +
                  std::to_string(blocks) + " blocks of " + fmt_g(options.block_time) +
                  " (standard errors over blocks" + correlation_note + ")";
  return out;
}

}  // namespace segrheo
