#!/usr/bin/env bash
# The README's run command. Until the cyclic torsional shear test lands this
# runs the DEM showcase: G1-size glass beads settling in the 50 mm cylinder
# of the reference study (examples/settling_column_g1.prm), then plots it.
# Output: output/settling_column_g1/ (energies.csv, final_state.csv,
# particle_*.csv, parameters_used.prm, snapshot_*.h5 + snapshots.xmf,
# energies.png, final_state.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/torshear dem examples/settling_column_g1.prm
# Debian's interpreter carries python3-matplotlib
PYTHON=/usr/bin/python3
[ -x "$PYTHON" ] || PYTHON=python3
"$PYTHON" scripts/plot_dem_run.py output/settling_column_g1
echo "Results: output/settling_column_g1/ (plots: energies.png, final_state.png)"
