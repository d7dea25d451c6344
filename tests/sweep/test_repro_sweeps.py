#!/usr/bin/python3
"""The sweep files repro/README.md points to stay valid: each lists its runs, and each run's
scene, with that run's values set, passes `tendril check` (a renamed parameter or a moved
scene fails here, not hours into a study).

usage: test_repro_sweeps.py BIN_DIR SWEEPS_DIR
"""
import itertools
import os
import subprocess
import sys

import yaml


def runs(sweep):
    """Each run's --set values, in the sweep's order (grid x list x seeds)."""
    grid = sweep.get('grid', {})
    points = [dict(zip(grid, values)) for values in itertools.product(*grid.values())] or [{}]
    listed = sweep.get('list') or [{}]
    seeds = sweep.get('seeds', 1)
    seeds = list(range(1, seeds + 1)) if isinstance(seeds, int) else seeds
    common = sweep.get('set', {})
    for point, item, seed in itertools.product(points, listed, seeds):
        yield {**common, **point, **item, sweep.get('seed_parameter', 'seed'): seed}


def main():
    bin_dir, sweeps_dir = sys.argv[1], sys.argv[2]
    tendril = os.path.join(bin_dir, 'tendril')
    files = sorted(f for f in os.listdir(sweeps_dir) if f.endswith('.yaml'))
    assert files, 'no sweep files in ' + sweeps_dir
    for name in files:
        path = os.path.join(sweeps_dir, name)
        with open(path) as f:
            sweep = yaml.safe_load(f)
        listing = subprocess.run([tendril, 'sweep', path, '--list'], capture_output=True, text=True)
        assert listing.returncode == 0, f'{name}: --list exited {listing.returncode}: {listing.stderr}'
        expected = list(runs(sweep))
        listed = [line for line in listing.stdout.splitlines() if line.strip()]
        assert len(listed) == len(expected), f'{name}: {len(listed)} runs listed, {len(expected)} expected'
        scene = os.path.join(os.path.dirname(path), sweep['scene'])
        for values in expected:
            args = [tendril, 'check', scene]
            for key, value in values.items():
                args += ['--set', f'{key}={value}']
            check = subprocess.run(args, capture_output=True, text=True)
            assert check.returncode == 0, f'{name}: {values}: tendril check exited {check.returncode}: {check.stderr}'
        print(f'{name}: {len(expected)} runs, every scene checks')


if __name__ == '__main__':
    main()
