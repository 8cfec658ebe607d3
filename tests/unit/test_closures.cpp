// Walks the closure registry: every closure is built from its own spec (values inside the
// published bounds), and every derivative it returns is checked against central differences.
// A new closure registered in src/closures/registry.cpp is tested here without a new test.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "closure_examples.hpp"
#include "segrheo/closures/registry.hpp"

namespace {

using segrheo::CaseContext;
using segrheo::ClosureSpec;
using segrheo::SpeciesPair;
using segrheo::testing::example_parameters;

double central_difference(const std::function<double(double)>& g, double x, double h = 1e-6) {
  return (g(x + h) - g(x - h)) / (2.0 * h);
}

void expect_derivative(const std::function<segrheo::ValueDerivative(double)>& g, double x,
                       const std::string& what) {
  const double fd = central_difference([&](double t) { return g(t).value; }, x);
  EXPECT_NEAR(g(x).derivative, fd, 1e-6 * (1.0 + std::abs(fd))) << what << " at " << x;
}

const CaseContext kContext{segrheo::Composition::binary(1.5, 0.5), 25.0 * 3.14159265358979 / 180.0};

TEST(ClosureRegistry, SegregationFluxDerivatives) {
  for (const auto& entry : segrheo::segregation_fluxes().entries()) {
    for (const std::string alpha : {"constant", "linear", "quadratic"}) {
      const auto p = example_parameters(entry.spec, alpha);
      ASSERT_TRUE(!entry.spec.check || entry.spec.check(p, kContext).empty()) << entry.spec.name;
      const auto closure = entry.make(p, kContext);
      const segrheo::FlowConditions flow{0.9, 12.0, 0.3};
      for (double f : {0.05, 0.3, 0.5, 0.8, 0.95}) {
        expect_derivative([&](double x) { return closure->velocity(x, flow); }, f,
                          entry.spec.name + "/" + alpha);
        EXPECT_GE(closure->velocity(f, flow).value, 0.0);  // the large grains rise
      }
      const segrheo::FlowSensitivity ds = closure->speed_sensitivity(flow);
      const double h = 1e-6;
      const double d_eta =
          (closure->speed({0.9, 12.0 + h, 0.3}) - closure->speed({0.9, 12.0 - h, 0.3})) / (2 * h);
      const double d_g =
          (closure->speed({0.9, 12.0, 0.3 + h}) - closure->speed({0.9, 12.0, 0.3 - h})) / (2 * h);
      EXPECT_EQ(ds.value, closure->speed(flow)) << entry.spec.name;
      EXPECT_NEAR(ds.viscosity, d_eta, 1e-7 * (1.0 + std::abs(d_eta))) << entry.spec.name;
      EXPECT_NEAR(ds.shear_rate, d_g, 1e-7 * (1.0 + std::abs(d_g))) << entry.spec.name;
    }
  }
}

TEST(ClosureRegistry, DiffusivityDerivatives) {
  for (const auto& entry : segrheo::diffusivities().entries()) {
    const auto closure = entry.make(example_parameters(entry.spec), kContext);
    for (double f : {0.05, 0.5, 0.95}) {
      expect_derivative([&](double x) { return closure->diffusivity(x, 0.4); }, f, entry.spec.name);
      EXPECT_GT(closure->diffusivity(f, 0.4).value, 0.0);
      if (closure->vanishes_without_shear())  // the declared property holds
        EXPECT_EQ(closure->diffusivity(f, 0.0).value, 0.0) << entry.spec.name;
      else
        EXPECT_GT(closure->diffusivity(f, 0.0).value, 0.0) << entry.spec.name;
      const double d_g =
          central_difference([&](double g) { return closure->diffusivity(f, g).value; }, 0.4);
      const segrheo::DiffusivitySensitivity s = closure->sensitivity(f, 0.4);
      EXPECT_NEAR(s.shear_rate, d_g, 1e-8 * (1.0 + std::abs(d_g))) << entry.spec.name;
      EXPECT_EQ(s.value, closure->diffusivity(f, 0.4).value) << entry.spec.name;
      EXPECT_EQ(s.composition, closure->diffusivity(f, 0.4).derivative) << entry.spec.name;
    }
  }
}

// The composition form the multicomponent solver calls: on a ternary composition every
// diffusivity and rheology gives the derivative along each direction that keeps the sum of the
// fractions (e_i - e_j), and on a binary one the same values as the binary form.
TEST(ClosureRegistry, CompositionFormOnThreeSpecies) {
  const CaseContext ternary{
      segrheo::Composition({{1.0, 1.0, 0.4}, {1.5, 1.0, 0.3}, {2.0, 1.0, 0.3}}),
      25.0 * 3.14159265358979 / 180.0};
  const std::vector<double> f{0.5, 0.2, 0.3};
  const double h = 1e-6;
  auto along = [&](const std::function<double(const std::vector<double>&)>& g, std::size_t i,
                   std::size_t j) {
    std::vector<double> up = f, down = f;
    up[i] += h, up[j] -= h, down[i] -= h, down[j] += h;
    return (g(up) - g(down)) / (2.0 * h);
  };
  for (const auto& entry : segrheo::diffusivities().entries()) {
    const auto closure = entry.make(example_parameters(entry.spec), ternary);
    std::vector<double> gradient(3);
    const segrheo::DiffusivitySensitivity s = closure->sensitivity(f, 0.4, gradient);
    EXPECT_EQ(s.value, closure->diffusivity(f, 0.4)) << entry.spec.name;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        if (i == j) continue;
        const double fd =
            along([&](const std::vector<double>& x) { return closure->diffusivity(x, 0.4); }, i, j);
        EXPECT_NEAR(gradient[i] - gradient[j], fd, 1e-8) << entry.spec.name;
      }
    }
    const auto binary = entry.make(example_parameters(entry.spec), kContext);
    const std::vector<double> two{0.7, 0.3};
    EXPECT_EQ(binary->diffusivity(two, 0.4), binary->diffusivity(0.3, 0.4).value)
        << entry.spec.name;
  }
  for (const auto& entry : segrheo::rheologies().entries()) {
    for (const std::string mean : {"volume", "sauter"}) {
      const auto closure = entry.make(example_parameters(entry.spec, mean), ternary);
      std::vector<double> gradient(3);
      const double d = closure->inertial_diameter(f, gradient);
      // Between the smallest and the largest diameter, and the mean asked for.
      EXPECT_GT(d, 1.0);
      EXPECT_LT(d, 2.0);
      EXPECT_NEAR(
          d, mean == "volume" ? 0.5 + 0.2 * 1.5 + 0.3 * 2.0 : 1.0 / (0.5 + 0.2 / 1.5 + 0.15), 1e-15)
          << mean;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
          if (i == j) continue;
          const double fd =
              along([&](const std::vector<double>& x) { return closure->inertial_diameter(x, {}); },
                    i, j);
          EXPECT_NEAR(gradient[i] - gradient[j], fd, 1e-8) << entry.spec.name << "/" << mean;
        }
      }
    }
  }
}

// The pairwise closures of three or more species: built from the section, the composition and
// the pairs (each pair's own parameters, its model's pair_parameters), one speed per pair,
// finite; for two species every pair model's flux f (1 - f) s is its binary form's flux f v_L at
// every f.
TEST(ClosureRegistry, PairwiseSegregationOnTheCompositionAndItsBinaryLimit) {
  const segrheo::FlowConditions flow{0.9, 12.0, 0.3};
  for (const auto& entry : segrheo::pair_segregation_fluxes().entries()) {
    const auto* binary_entry = segrheo::segregation_fluxes().find(entry.spec.name);
    ASSERT_NE(binary_entry, nullptr) << entry.spec.name
                                     << ": a pairwise model is named as its "
                                        "binary form";
    EXPECT_FALSE(entry.spec.pair_parameters.empty()) << entry.spec.name;
    CaseContext ternary{segrheo::Composition({{1.0, 1.0, 0.4}, {1.5, 1.0, 0.3}, {2.0, 1.0, 0.3}}),
                        25.0 * 3.14159265358979 / 180.0};
    ClosureSpec per_pair;
    per_pair.parameters = entry.spec.pair_parameters;
    const segrheo::ParameterSet pair_values = example_parameters(per_pair);
    for (const auto& [i, j] : {std::pair{1, 0}, std::pair{2, 0}, std::pair{2, 1}})
      ternary.pairs.push_back({std::size_t(i), std::size_t(j), pair_values.reals});
    const auto closure = entry.make(example_parameters(entry.spec, "quadratic"), ternary);
    ASSERT_EQ(closure->pairs().size(), 3U) << entry.spec.name;
    for (std::size_t p = 0; p < 3; ++p) {
      EXPECT_EQ(closure->pairs()[p].intruder, ternary.pairs[p].larger);
      EXPECT_EQ(closure->pairs()[p].bed, ternary.pairs[p].smaller);
      for (const double f : {0.0, 0.3, 1.0})
        EXPECT_TRUE(std::isfinite(closure->speed(p, f, flow))) << entry.spec.name;
    }
    // Two species: the pair (L in S) with the binary section's values of the pair's keys.
    const segrheo::ParameterSet params = example_parameters(binary_entry->spec, "quadratic");
    CaseContext two = kContext;
    SpeciesPair pair{1, 0, {}};
    for (const auto& spec : entry.spec.pair_parameters)
      if (params.reals.contains(spec.key)) pair.values[spec.key] = params.real(spec.key);
    two.pairs = {pair};
    const auto binary = binary_entry->make(params, two);
    const auto pairwise = entry.make(params, two);
    for (const double f : {0.0, 0.2, 0.5, 0.9}) {
      const double v = binary->velocity(f, flow).value;
      EXPECT_NEAR(pairwise->speed(0, f, flow) * (1.0 - f), v, 1e-14 * std::abs(v))
          << entry.spec.name << " at f = " << f;
    }
  }
  // The pair with its own c (2 in 1, c = 2.765) and one with the section's (1.5 in 1): s_ij =
  // alpha0_ij m_i / (c pi d_i) cos(theta) / eta (1 + k f_i), alpha0_ij = m_N m_j / m_i - 1.
  CaseContext ternary{segrheo::Composition({{1.0, 1.0, 0.4}, {1.5, 1.0, 0.3}, {2.0, 1.0, 0.3}}),
                      25.0 * 3.14159265358979 / 180.0};
  ternary.pairs = {{1, 0, {{"neutral_mass", 4.454}, {"k", 1.5}}},
                   {2, 0, {{"neutral_mass", 10.88}, {"k", 2.0}, {"drag_coefficient", 2.765}}},
                   {2, 1, {{"neutral_mass", 2.876}, {"k", 1.5}}}};
  const auto& force_based = *segrheo::pair_segregation_fluxes().find("force_based");
  const segrheo::ParameterSet section = example_parameters(force_based.spec, "quadratic");
  const auto pairs = force_based.make(section, ternary);
  const double c_section = section.real("drag_coefficient");
  const double own = (10.88 / 8.0 - 1.0) * 8.0 / (2.765 * 3.14159265358979 * 2.0);
  const double shared = (4.454 / 3.375 - 1.0) * 3.375 / (c_section * 3.14159265358979 * 1.5);
  EXPECT_NEAR(pairs->speed(1, 0.3, flow), own * 0.9 / 12.0 * (1.0 + 2.0 * 0.3), 1e-12);
  EXPECT_NEAR(pairs->speed(0, 0.3, flow), shared * 0.9 / 12.0 * (1.0 + 1.5 * 0.3), 1e-12);
}

TEST(ClosureRegistry, RheologyDerivativesLimitsAndInverse) {
  for (const auto& entry : segrheo::rheologies().entries()) {
    for (const std::string mean : {"volume", "sauter"}) {
      const auto closure = entry.make(example_parameters(entry.spec, mean), kContext);
      for (double i : {1e-3, 0.05, 0.3, 1.0}) {
        expect_derivative([&](double x) { return closure->friction(x); }, i, entry.spec.name);
        expect_derivative([&](double x) { return closure->packing_fraction(x); }, i,
                          entry.spec.name);
        EXPECT_GT(closure->friction(i).derivative, 0.0);  // mu'(I) > 0: well-posed in 1D
      }
      for (double f : {0.0, 0.3, 1.0}) {
        expect_derivative([&](double x) { return closure->inertial_diameter(x); }, f,
                          entry.spec.name + "/" + mean);
      }
      EXPECT_DOUBLE_EQ(closure->inertial_diameter(0.0).value, 1.0);
      EXPECT_DOUBLE_EQ(closure->inertial_diameter(1.0).value, 1.5);
      EXPECT_DOUBLE_EQ(closure->friction(0.0).value, closure->static_friction());
      EXPECT_NEAR(closure->friction(1e12).value, closure->limiting_friction(), 1e-9);
      for (double mu : {0.4, 0.466, 0.6}) {
        EXPECT_NEAR(closure->friction(closure->inertial_number_at(mu)).value, mu, 1e-14);
      }
      EXPECT_THROW((void)closure->inertial_number_at(closure->static_friction()),
                   std::domain_error);
      EXPECT_THROW((void)closure->inertial_number_at(closure->limiting_friction()),
                   std::domain_error);
    }
  }
}

TEST(ClosureRegistry, NamesAreUniqueAndFindable) {
  for (const auto& name : segrheo::segregation_fluxes().names())
    EXPECT_NE(segrheo::segregation_fluxes().find(name), nullptr);
  EXPECT_EQ(segrheo::segregation_fluxes().find("no_such_model"), nullptr);
  EXPECT_NE(segrheo::rheologies().find("mu_I"), nullptr);
  EXPECT_NE(segrheo::diffusivities().find("shear_scaled"), nullptr);
}

}  // namespace
