"""The Python module against the CLI and against the physics.

- A loaded case solves into numpy profiles whose depth average of f_L is f_T (mass balance), and
  with_values() changes a copy, validated as the CLI's --set (the same message for a misspelt
  key, as segrheo.ConfigError, a ValueError).
- A case built from a dict gives the same profile as the same case read from a file.
- A density difference (mixture.density_ratio, or named species with densities) from Python: the
  heavy large grains sink.
- Three species from a dict: a column f_<name> per species, summing to 1, each species' mass
  kept, the species stacked by size.
- compare() and fit() give the numbers `segrheo compare` and `segrheo fit` write.
- A transient returns its time series; a solver failure raises segrheo.SolverError.
- docs/python_example.py runs and draws its figure.
"""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import segrheo

ROOT = os.environ["SEGRHEO_SOURCE_DIR"]
CLI = os.environ["SEGRHEO_CLI"]
CASE = os.path.join(ROOT, "cases", "fig2a_quadratic_literature.yaml")
CALIBRATED = os.path.join(ROOT, "cases", "fig2a_quadratic.yaml")
DEM_FIG2A = os.path.join(ROOT, "validation_data", "dem_mixture_fig2a", "run")


def flat_yaml(path):
    out = {}
    with open(path) as f:
        for line in f:
            if ":" in line and not line.startswith(("#", " ")):
                key, value = line.split(":", 1)
                out[key.strip()] = value.split("#")[0].strip()
    return out


def test_a_case_solves_into_profiles_that_conserve_mass():
    case = segrheo.load_case(CASE)
    assert case.method == "closed_form"
    r = segrheo.solve(case)
    p = r["profile"]
    assert isinstance(p["y"], np.ndarray) and len(p["y"]) == 201
    assert p["y"][0] == 0.0 and p["y"][-1] == pytest.approx(case.value("flow.height"))
    h = p["y"][-1]
    assert np.trapz(p["f_L"], p["y"]) / h == pytest.approx(0.5, abs=1e-3)
    assert r["summary"]["mean_f_L"] == pytest.approx(0.5, abs=1e-6)
    assert r["units"]["u"] == "sqrt(g d_S)"
    assert np.all(np.diff(p["f_L"]) >= -1e-12)  # large grains rise: f_L grows with y


def test_with_values_changes_a_copy_validated_as_the_cli():
    case = segrheo.load_case(CASE)
    thin = case.with_values({"mixture.large_fraction": 0.3, "solver.points": 51})
    assert thin.overrides == ["mixture.large_fraction=0.3", "solver.points=51"]
    r = segrheo.solve(thin)
    assert len(r["profile"]["y"]) == 51
    assert r["summary"]["mean_f_L"] == pytest.approx(0.3, abs=1e-6)
    assert case.value("mixture.large_fraction") == 0.5  # the original is unchanged
    assert "with --set mixture.large_fraction=0.3" in thin.resolved_yaml().splitlines()[0]

    with pytest.raises(segrheo.ConfigError) as e:
        case.with_values({"segregation.nuetral_mass": 4})
    assert isinstance(e.value, ValueError)
    cli = subprocess.run([CLI, "check", CASE, "--set", "segregation.nuetral_mass=4"],
                         capture_output=True, text=True)
    assert cli.returncode == 1
    assert cli.stderr.strip() == "error: " + str(e.value)
    with pytest.raises(KeyError):
        case.value("segregation.nope")


def test_a_case_from_a_dict_is_the_case_from_its_file():
    d = {
        "mixture": {"size_ratio": 1.5, "large_fraction": 0.5},
        "flow": {"inclination_deg": 25, "height": 25},
        "segregation": {"neutral_mass": 4.85, "k": 1.5, "drag_coefficient": 3},
        "diffusion": {"b": 0.042},
        "rheology": {"mu_s": 0.382, "mu_2": 0.643, "I_0": 0.279, "phi_max": 0.6,
                     "phi_slope": 0.31},
    }
    from_dict = segrheo.solve(segrheo.case_from_dict(d))
    from_file = segrheo.solve(segrheo.load_case(CASE))
    np.testing.assert_allclose(from_dict["profile"]["f_L"], from_file["profile"]["f_L"],
                               rtol=0, atol=1e-12)
    bad = dict(d, mixture={"size_ratio": 1.5, "large_fraction": 1.5})
    with pytest.raises(segrheo.ConfigError, match="mixture.large_fraction"):
        segrheo.case_from_dict(bad)


@pytest.mark.skipif(not os.path.isdir(DEM_FIG2A), reason="no DEM reference run")
def test_a_density_difference_from_python_sinks_the_heavy_large_grains():
    case = segrheo.load_case(CASE)
    with pytest.raises(segrheo.ConfigError, match="assumes a pressure linear in depth"):
        case.with_values({"mixture.density_ratio": 2})  # the case asks for the closed form
    heavy = segrheo.solve(case.with_values({"mixture.density_ratio": 2,
                                            "solver.method": "steady"}))
    p = heavy["profile"]
    assert np.all(np.diff(p["f_L"]) <= 1e-12)  # R r^3 = 6.75 > m_N = 4.85: they sink
    assert heavy["summary"]["mean_f_L"] == pytest.approx(0.5, abs=1e-9)
    # The species form of the same mixture, in other units, is the same case.
    named = {
        "mixture": {"species": [{"name": "glass", "diameter": 2.0, "density": 2.5},
                                {"name": "steel", "diameter": 3.0, "density": 5.0}],
                    "fractions": [0.5, 0.5]},
        "flow": {"inclination_deg": 25, "height": 25},
        "segregation": {"neutral_mass": 4.85, "k": 1.5, "drag_coefficient": 3},
        "diffusion": {"b": 0.042},
        "rheology": {"mu_s": 0.382, "mu_2": 0.643, "I_0": 0.279, "phi_max": 0.6,
                     "phi_slope": 0.31},
        "solver": {"method": "steady"},
    }
    same = segrheo.solve(segrheo.case_from_dict(named))
    np.testing.assert_allclose(same["profile"]["f_L"], p["f_L"], rtol=0, atol=1e-12)


def test_three_species_from_a_dict_stack_by_size_and_keep_their_sum():
    ternary = {
        "mixture": {"species": [{"name": "fine", "diameter": 1}, {"name": "mid", "diameter": 1.5},
                                {"name": "coarse", "diameter": 2}],
                    "fractions": [0.5, 0.3, 0.2]},
        "flow": {"inclination_deg": 25, "height": 25},
        "segregation": {"alpha": "quadratic", "drag_coefficient": 3,
                        "pairs": [{"intruder": "mid", "bed": "fine", "neutral_mass": 4.85, "k": 1.5},
                                  {"intruder": "coarse", "bed": "fine", "neutral_mass": 11.57,
                                   "k": 2},
                                  {"intruder": "coarse", "bed": "mid", "neutral_mass": 3.4,
                                   "k": 1.5}]},
        "diffusion": {"b": 0.042},
        "rheology": {"mu_s": 0.382, "mu_2": 0.643, "I_0": 0.279, "phi_max": 0.6,
                     "phi_slope": 0.31},
    }
    r = segrheo.solve(segrheo.case_from_dict(ternary))
    p = r["profile"]
    total = p["f_fine"] + p["f_mid"] + p["f_coarse"]
    np.testing.assert_allclose(total, 1.0, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(p["f_L"], p["f_coarse"])
    assert r["units"]["f_mid"] == "1"
    dy = 25.0 / len(p["y"])
    for name, fraction in (("fine", 0.5), ("mid", 0.3), ("coarse", 0.2)):
        assert np.sum(p["f_" + name]) * dy == pytest.approx(fraction * 25.0, abs=1e-11)
    cm = {n: r["summary"]["centre_of_mass_" + n] for n in ("fine", "mid", "coarse")}
    assert cm["fine"] < cm["mid"] < cm["coarse"]


def test_three_species_with_the_gray_thornton_pairs_from_a_dict():
    """Gray & Ancey's multi-component flux: one speed per pair, a constant D; the same invariants,
    and a faster pair separates its species further."""
    def ternary(speed_coarse_fine):
        return {
            "mixture": {"species": [{"name": "fine", "diameter": 1},
                                    {"name": "mid", "diameter": 1.5},
                                    {"name": "coarse", "diameter": 2}],
                        "fractions": [0.5, 0.3, 0.2]},
            "flow": {"inclination_deg": 25, "height": 25},
            "segregation": {"model": "gray_thornton",
                            "pairs": [{"intruder": "mid", "bed": "fine", "segregation_speed": 0.01},
                                      {"intruder": "coarse", "bed": "fine",
                                       "segregation_speed": speed_coarse_fine},
                                      {"intruder": "coarse", "bed": "mid",
                                       "segregation_speed": 0.012}]},
            "diffusion": {"model": "constant", "diffusivity": 0.05},
            "rheology": {"mu_s": 0.382, "mu_2": 0.643, "I_0": 0.279, "phi_max": 0.6,
                         "phi_slope": 0.31},
        }
    slow, fast = (segrheo.solve(segrheo.case_from_dict(ternary(s))) for s in (0.015, 0.03))
    for r in (slow, fast):
        p = r["profile"]
        np.testing.assert_allclose(p["f_fine"] + p["f_mid"] + p["f_coarse"], 1.0, rtol=0,
                                   atol=1e-14)
        cm = {n: r["summary"]["centre_of_mass_" + n] for n in ("fine", "mid", "coarse")}
        assert cm["fine"] < cm["mid"] < cm["coarse"]
    gap = [r["summary"]["centre_of_mass_coarse"] - r["summary"]["centre_of_mass_fine"]
           for r in (slow, fast)]
    assert gap[1] > gap[0]


def test_compare_and_fit_give_the_numbers_of_the_cli(tmp_path):
    case = segrheo.load_case(CALIBRATED)
    c = segrheo.compare(case, DEM_FIG2A)
    out = tmp_path / "cmp"
    subprocess.run([CLI, "compare", CALIBRATED, DEM_FIG2A, "--out", str(out), "--no-plot"],
                   check=True, capture_output=True)
    cli = flat_yaml(out / "comparison.yaml")
    assert c["f_L"]["rms"] == pytest.approx(float(cli["f_L_rms"]), rel=1e-6)
    assert c["u"]["rms"] == pytest.approx(float(cli["u_rms"]), rel=1e-6)
    assert len(c["bins"]["y"]) == int(cli["points"])

    f = segrheo.fit(case, DEM_FIG2A, ["segregation.k"])
    out = tmp_path / "fit"
    subprocess.run([CLI, "fit", CALIBRATED, DEM_FIG2A, "--free", "segregation.k", "--out",
                    str(out), "--no-plot"], check=True, capture_output=True)
    text = (out / "fit.yaml").read_text()
    k_cli = float(re.search(r"segregation\.k: \{value: ([-0-9.e+]+),", text).group(1))
    assert f["parameters"]["segregation.k"]["value"] == pytest.approx(k_cli, rel=1e-6)
    assert f["f_L_rms_after"] <= f["f_L_rms_before"]
    fitted = segrheo.solve(f["case"])
    assert fitted["summary"]["mean_f_L"] == pytest.approx(0.5, abs=1e-6)
    # Two keys: their correlations, the matrix fit.yaml writes.
    two = segrheo.fit(case, DEM_FIG2A, ["segregation.k", "diffusion.b"])
    out = tmp_path / "fit2"
    subprocess.run([CLI, "fit", CALIBRATED, DEM_FIG2A, "--free", "segregation.k,diffusion.b",
                    "--out", str(out), "--no-plot"], check=True, capture_output=True)
    rows = re.search(r"\ncorrelation:[^\n]*\n  - \[([^\]]+)\]\n  - \[([^\]]+)\]",
                     (out / "fit.yaml").read_text())
    cli_corr = np.array([[float(v) for v in rows.group(g).split(",")] for g in (1, 2)])
    assert two["correlation"].shape == (2, 2)
    assert two["correlation"][0, 1] == two["correlation"][1, 0]
    assert np.allclose(two["correlation"], cli_corr, atol=1e-3)
    assert abs(two["correlation"][0, 1]) < 1.0


@pytest.mark.skipif(not os.path.isdir(DEM_FIG2A), reason="no DEM reference run")
def test_two_references_are_compared_as_the_cli_compares_them(tmp_path):
    same = segrheo.compare_references(DEM_FIG2A, DEM_FIG2A)
    assert same["f_L"]["rms"] == 0.0 and same["f_L"]["within_95"] == 1.0
    # The run against a CSV of its own bins moved by three combined errors.
    out = tmp_path / "self"
    subprocess.run([CLI, "compare", DEM_FIG2A, DEM_FIG2A, "--out", str(out), "--no-plot"],
                   check=True, capture_output=True)
    cli = flat_yaml(out / "agreement.yaml")
    assert int(cli["points"]) == len(same["bins"]["y"]) == same["f_L"]["points"]
    bins = same["bins"]
    shifted = tmp_path / "shifted.csv"
    with open(shifted, "w") as fh:
        fh.write("y,f_L,f_L_se\n")
        for y, f, se in zip(bins["y"], bins["f_L_a"], bins["f_L_a_se"]):
            step = 3.0 * np.sqrt(2.0) * se  # towards the middle, so f stays in [0, 1]
            fh.write("%.12g,%.12g,%.12g\n" % (y, f + step if f <= 0.5 else f - step, se))
    moved = segrheo.compare_references(DEM_FIG2A, str(shifted))
    # Bins whose f_L is the same in every window of the run (se = 0) do not move and agree.
    still = np.mean(np.asarray(bins["f_L_a_se"]) == 0.0)
    assert moved["f_L"]["chi2_per_point"] == pytest.approx(9.0 * (1.0 - still), rel=1e-6)
    assert moved["f_L"]["within_95"] == pytest.approx(still)


def test_a_list_of_runs_is_taken_together_as_the_cli_takes_them(tmp_path):
    seeds = [DEM_FIG2A, os.path.join(ROOT, "validation_data", "dem_mixture_fig2a_seed2", "run")]
    lammps = os.path.join(ROOT, "validation_data", "lammps_mixture_fig2a", "run")
    r = segrheo.compare_references(lammps, seeds)
    out = tmp_path / "ens"
    subprocess.run([CLI, "compare", lammps] + seeds + ["--out", str(out), "--no-plot"],
                   check=True, capture_output=True)
    cli = flat_yaml(out / "agreement.yaml")
    assert float(cli["f_L_chi2_per_point"]) == pytest.approx(r["f_L"]["chi2_per_point"], rel=1e-6)
    # The ensemble's errors carry the runs' scatter: the single run's error is its own block
    # error times the same factor kappa >= 1 in every bin.
    one = segrheo.compare_references(lammps, seeds[0])
    own = dict(zip(one["bins"]["y"], one["bins"]["f_L_a_se"]))
    ratio = np.array([se / own[y] for y, se in zip(r["bins"]["y"], r["bins"]["f_L_a_se"])
                      if y in own and own[y] > 0.0])
    assert len(ratio) > 40
    assert ratio.min() >= 1.0 and ratio.max() == pytest.approx(ratio.min(), rel=1e-9)
    c = segrheo.compare(segrheo.load_case(CALIBRATED), seeds)
    assert 0.0 < c["f_L"]["rms"] < 0.05


def test_raw_block_errors_are_the_clis_and_the_widened_ones_larger(tmp_path):
    seed2 = os.path.join(ROOT, "validation_data", "dem_mixture_fig2a_seed2", "run")
    widened = segrheo.compare_references(DEM_FIG2A, seed2)
    raw = segrheo.compare_references(DEM_FIG2A, seed2, raw_block_errors=True)
    out = tmp_path / "raw"
    subprocess.run([CLI, "compare", DEM_FIG2A, seed2, "--raw-block-errors", "--out", str(out),
                    "--no-plot"], check=True, capture_output=True)
    cli = flat_yaml(out / "agreement.yaml")
    assert float(cli["f_L_chi2_per_point"]) == pytest.approx(raw["f_L"]["chi2_per_point"],
                                                             rel=1e-6)
    # Each run's errors are its block errors times one factor >= 1 (SA4): never smaller.
    se, se_raw = np.asarray(widened["bins"]["f_L_a_se"]), np.asarray(raw["bins"]["f_L_a_se"])
    ratio = se[se_raw > 0.0] / se_raw[se_raw > 0.0]  # the pure layers' bins have se = 0
    assert len(ratio) > 40
    assert ratio.min() >= 1.0 and ratio.max() == pytest.approx(ratio.min(), rel=1e-9)
    assert widened["f_L"]["chi2_per_point"] < raw["f_L"]["chi2_per_point"]
    assert widened["f_L"]["rms"] == raw["f_L"]["rms"]


def test_a_transient_against_a_dem_run_compares_the_separation_in_time(tmp_path):
    case = segrheo.load_case(CALIBRATED, {"solver.method": "transient"})
    c = segrheo.compare(case, DEM_FIG2A)
    sep = c["separation"]
    assert len(sep["t"]) == len(sep["s_ref"]) == len(sep["s_pred"]) > 100
    assert sep["rms"] == pytest.approx(np.sqrt(np.mean((sep["s_pred"] - sep["s_ref"]) ** 2)))
    out = tmp_path / "in_time"
    subprocess.run([CLI, "compare", CALIBRATED, DEM_FIG2A, "--set", "solver.method=transient",
                    "--out", str(out), "--no-plot"], check=True, capture_output=True)
    cli = flat_yaml(out / "comparison.yaml")
    assert float(cli["separation_time_constant_ratio"]) == pytest.approx(
        sep["time_constant_pred"] / sep["time_constant_ref"], rel=1e-5)
    assert "separation" not in segrheo.compare(segrheo.load_case(CALIBRATED), DEM_FIG2A)


def test_a_transient_returns_its_series_and_a_failure_raises():
    case = segrheo.load_case(os.path.join(ROOT, "cases", "transient_fig2a_well_mixed.yaml"))
    quick = case.with_values({"solver.t_end": 50, "solver.cells": 40})
    r = segrheo.solve(quick)
    assert len(r["profile"]["y"]) == 40
    t = r["series"]["t"]
    assert t[0] == 0.0 and t[-1] == pytest.approx(50.0)
    assert np.max(np.abs(r["series"]["mass_error"])) < 1e-10
    with pytest.raises(segrheo.SolverError):
        segrheo.solve(case.with_values({"solver.max_steps": 3}))


def test_snapshots_of_output_times_come_back_with_every_species():
    """output.times gives a profile at each time, in order; of three species, each one's column,
    the base cell all small grains at t = 0 of the layered start, each species' mass kept."""
    case = segrheo.load_case(os.path.join(ROOT, "cases", "ternary_equal_volumes.yaml"))
    r = segrheo.solve(case.with_values({"initial.composition": "small_near_base",
                                        "output.times": [0, 20, 200]}))
    snaps = r["snapshots"]
    assert [s["t"] for s in snaps] == [0.0, 20.0, 200.0]
    first = snaps[0]["profile"]
    assert first["f_small"][0] == 1.0 and first["f_large"][-1] == 1.0
    dy = np.diff(first["y"])[0]
    for s in snaps:
        for name in ("f_small", "f_medium", "f_large"):
            assert np.sum(s["profile"][name]) * dy == pytest.approx(25.0 / 3.0, rel=1e-10)
    # A binary transient has them too.
    binary = segrheo.load_case(os.path.join(ROOT, "cases", "transient_fig2a_well_mixed.yaml"))
    b = segrheo.solve(binary.with_values({"solver.t_end": 50, "solver.cells": 40,
                                          "output.times": [10]}))
    assert len(b["snapshots"]) == 1 and len(b["snapshots"][0]["profile"]["f_L"]) == 40


def test_the_example_draws_its_figure(tmp_path):
    png = tmp_path / "example.png"
    subprocess.run([sys.executable, os.path.join(ROOT, "docs", "python_example.py"), "--out",
                    str(png)], check=True, capture_output=True, env=dict(os.environ))
    assert png.stat().st_size > 10000


def test_three_species_are_compared_by_name(tmp_path):
    """A ternary DEM run (the tiny scene with sizes 1, 1.5, 2) against the ternary case on its
    scene: every species both name, the largest's statistics those of f_L."""
    with open(os.path.join(ROOT, "cases", "dem", "mixture_tiny.yaml")) as fh:
        dem = fh.read()
    dem = dem.replace("  size_ratio: 1.5\n  large_fraction: 0.5\n",
                      "  species: [{name: small, diameter: 1}, {name: medium, diameter: 1.5}, "
                      "{name: large, diameter: 2}]\n  fractions: [0.333333333333333, "
                      "0.333333333333333, 0.333333333333334]\n").replace("windows: 3", "windows: 6")
    (tmp_path / "dem3.yaml").write_text(dem)
    subprocess.run([CLI, "calibrate", str(tmp_path / "dem3.yaml"), "--out", str(tmp_path / "dem3")],
                   check=True, capture_output=True)
    with open(os.path.join(ROOT, "cases", "ternary_equal_volumes.yaml")) as fh:
        case = fh.read()
    case = case.replace("inclination_deg: 25", "inclination_deg: 27").replace("height: 25", "height: 8")
    case = case.replace("../validation_data", os.path.join(ROOT, "validation_data"))
    (tmp_path / "ternary27.yaml").write_text(case)
    c = segrheo.compare(segrheo.load_case(str(tmp_path / "ternary27.yaml")), str(tmp_path / "dem3"),
                        block_time=1.0, steady_from=1.5)
    assert set(c["species"]) == {"small", "medium", "large"}
    assert c["species"]["large"]["rms"] == c["f_L"]["rms"]
    assert all(s["rms"] > 0.0 for s in c["species"].values())
    # Every species' share bin by bin: the largest's columns are f_L's, the predicted shares
    # sum to 1 in every bin, and each species' rms is that of its own columns.
    bins = c["bins"]
    assert np.array_equal(bins["f_large_ref"], bins["f_L_ref"])
    assert np.allclose(bins["f_large_pred"], bins["f_L_pred"], rtol=0, atol=1e-12)
    total = sum(bins["f_%s_pred" % n] for n in ("small", "medium", "large"))
    assert np.allclose(total, 1.0, rtol=0, atol=1e-9)
    # In time, each pair adjacent in size on its own separation, smallest first.
    pairs = c["separation"]["pairs"]
    assert [(p["upper"], p["lower"]) for p in pairs] == [("medium", "small"), ("large", "medium")]
    assert all(len(p["s_ref"]) == len(c["separation"]["t"]) for p in pairs)
    for name in ("small", "medium", "large"):
        d = bins["f_%s_pred" % name] - bins["f_%s_ref" % name]
        assert np.sqrt(np.mean(d ** 2)) == pytest.approx(c["species"][name]["rms"], rel=1e-12)
        assert len(bins["f_%s_se" % name]) == len(bins["y"])
    same = segrheo.compare_references(str(tmp_path / "dem3"), str(tmp_path / "dem3"),
                                      block_time=1.0, steady_from=1.5)
    assert set(same["species"]) == {"small", "medium", "large"}
    assert all(s["rms"] == 0.0 and s["within_95"] == 1.0 for s in same["species"].values())
    with pytest.raises(ValueError):
        segrheo.compare_references(str(tmp_path / "dem3"), str(tmp_path / "dem3"), block_time=0.0)
    # A pair's k by its key, fitted on the species' shares; an unknown pair is a KeyError.
    ternary = segrheo.load_case(str(tmp_path / "ternary27.yaml"))
    f = segrheo.fit(ternary, str(tmp_path / "dem3"), ["segregation.pairs[1].k"], block_time=1.0,
                    steady_from=1.5)
    assert set(f["parameters"]) == {"segregation.pairs[1].k"}
    assert any("2 of the 3 species" in n for n in f["notes"])
    with pytest.raises(KeyError):
        segrheo.fit(ternary, str(tmp_path / "dem3"), ["segregation.pairs[7].k"], block_time=1.0,
                    steady_from=1.5)

