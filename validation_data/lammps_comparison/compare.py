#!/usr/bin/python3
"""Engine against LAMMPS on one scene: phi(y), u(y), P(y), tau(y) bin by bin and v_L per mass.

usage: compare.py ENGINE_DIR LAMMPS_DIR OUT_DIR
  ENGINE_DIR  the output of `segrheo calibrate` (cycles/cycle_NNNN.txt, points.csv,
              calibration.yaml)
  LAMMPS_DIR  the output of `segrheo dem analyse-lammps` (the same files)
Writes OUT_DIR/profile_comparison.csv, OUT_DIR/rise_velocity_comparison.csv and
OUT_DIR/summary.txt.

Errors: a profile's error is the standard error of the mean over cycles, sd(cycle means) /
sqrt(n), treating the cycles' tracks as independent (they are 5 time units of hold apart, longer
than the flow's correlation time of a few 1/gammadot). v_L and its standard error are the
analysis's own (rise_velocity.hpp: spread of the trajectories' slopes). A difference is given in
units of the combined error, z = (engine - lammps) / sqrt(se_engine^2 + se_lammps^2).
Plain Python (no numpy), so that it runs wherever the shell script does.
"""
import glob
import math
import os
import sys


def read_cycle(path):
    """The profile rows (y phi u stress_xy stress_yy) of a cycle record (cycle_record_io.hpp)."""
    with open(path) as f:
        words = f.read().split('\n')
    rows = []
    for k, line in enumerate(words):
        if line.startswith('profile '):
            n = int(line.split()[1])
            for row in words[k + 1:k + 1 + n]:
                rows.append([float(v) for v in row.split()])
            break
    return rows


def profiles(directory):
    files = sorted(glob.glob(os.path.join(directory, 'cycles', 'cycle_*.txt')))
    if not files:
        sys.exit(f'compare.py: no cycle records in {directory}/cycles')
    return [read_cycle(f) for f in files]


def mean_se(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, 0.0
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def read_points(directory):
    out = {}
    with open(os.path.join(directory, 'points.csv')) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith('#')]
    header = lines[0].split(',')
    for line in lines[1:]:
        row = dict(zip(header, line.split(',')))
        out[float(row['mass'])] = (float(row['v_L']), float(row['v_L_standard_error']),
                                   int(row['trajectories']), float(row['mean_height']))
    return out


def read_results(directory):
    """The scalar results of calibration.yaml (flat 'key: value' lines under results:)."""
    out = {}
    with open(os.path.join(directory, 'calibration.yaml')) as f:
        section = None
        for line in f:
            if not line.startswith(' '):
                section = line.split(':')[0]
                continue
            if section != 'results':
                continue
            key, _, value = line.strip().partition(':')
            try:
                out[key] = float(value.split('#')[0])
            except ValueError:
                pass
    return out


def z(a, sa, b, sb):
    s = math.hypot(sa, sb)
    return (a - b) / s if s > 0 else float('nan')


def main():
    engine_dir, lammps_dir, out_dir = sys.argv[1:4]
    engine, lammps = profiles(engine_dir), profiles(lammps_dir)
    bins = min(min(len(p) for p in engine), min(len(p) for p in lammps))
    quantities = [('phi', 1, 1.0), ('u', 2, 1.0), ('P', 4, 1.0), ('tau', 3, -1.0)]
    rows = []
    for b in range(bins):
        row = {'y': engine[0][b][0]}
        for name, col, sign in quantities:
            me, se = mean_se([sign * p[b][col] for p in engine])
            ml, sl = mean_se([sign * p[b][col] for p in lammps])
            row[name] = (me, se, ml, sl, me - ml, z(me, se, ml, sl))
        rows.append(row)
    with open(os.path.join(out_dir, 'profile_comparison.csv'), 'w') as f:
        f.write('# engine (segrheo calibrate) against LAMMPS (analyse-lammps), per bin of 1 d_S; '
                'mean over cycles and its standard error (se); diff = engine - lammps; '
                'z = diff / sqrt(se_engine^2 + se_lammps^2). Units: y d_S above the base; '
                'phi 1; u sqrt(g d_S); P = sigma_yy and tau = -sigma_xy m_S g / d_S^2\n')
        cols = ['y']
        for name, _, _ in quantities:
            cols += [f'{name}_engine', f'{name}_engine_se', f'{name}_lammps', f'{name}_lammps_se',
                     f'{name}_diff', f'{name}_z']
        f.write(','.join(cols) + '\n')
        for row in rows:
            vals = [row['y']]
            for name, _, _ in quantities:
                vals += list(row[name])
            f.write(','.join(f'{v:.6g}' for v in vals) + '\n')

    pe, pl = read_points(engine_dir), read_points(lammps_dir)
    with open(os.path.join(out_dir, 'rise_velocity_comparison.csv'), 'w') as f:
        f.write('# v_L per release mass (rise_velocity.hpp), sqrt(g d_S), positive upwards; '
                'se its standard error from the trajectories; n trajectories; mean height d_S '
                'above the base; z = (engine - lammps) / sqrt(se_e^2 + se_l^2)\n')
        f.write('mass,n_engine,v_L_engine,se_engine,height_engine,n_lammps,v_L_lammps,se_lammps,'
                'height_lammps,diff,z\n')
        for m in sorted(pe):
            ve, se, ne, he = pe[m]
            vl, sl, nl, hl = pl[m]
            f.write(f'{m:g},{ne},{ve:.6g},{se:.6g},{he:.6g},{nl},{vl:.6g},{sl:.6g},{hl:.6g},'
                    f'{ve - vl:.6g},{z(ve, se, vl, sl):.3g}\n')

    # Summary over the bulk: bins where both codes have phi > 0.4 (below the dilute surface).
    bulk = [r for r in rows if r['phi'][0] > 0.4 and r['phi'][2] > 0.4]
    lines = [f'cycles: engine {len(engine)}, lammps {len(lammps)}; bins compared {bins}, '
             f'bulk (phi > 0.4 in both) y = {bulk[0]["y"]:g} .. {bulk[-1]["y"]:g}']
    for name, _, _ in quantities:
        zs = [r[name][5] for r in bulk if not math.isnan(r[name][5])]
        chi2 = sum(v * v for v in zs)
        rel = [abs(r[name][4]) / abs(r[name][2]) for r in bulk if r[name][2] != 0]
        lines.append(f'{name}: max |z| {max(abs(v) for v in zs):.2f}, chi2 {chi2:.1f} for '
                     f'{len(zs)} bins, mean |diff| / |lammps| {sum(rel) / len(rel):.3%}')
    for m in sorted(pe):
        ve, se, ne, _ = pe[m]
        vl, sl, nl, _ = pl[m]
        lines.append(f'v_L(m = {m:g}): engine {ve:.4f} +- {se:.4f} (n {ne}), lammps {vl:.4f} +- '
                     f'{sl:.4f} (n {nl}), z {z(ve, se, vl, sl):.2f}')
    re, rl = read_results(engine_dir), read_results(lammps_dir)
    for key in ('packing_fraction', 'inertial_number', 'shear_rate', 'friction', 'b',
                'neutral_mass', 'drag_coefficient'):
        if key in re and key in rl:
            lines.append(f'{key} at the tether: engine {re[key]:.5g}, lammps {rl[key]:.5g}')
    with open(os.path.join(out_dir, 'summary.txt'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
