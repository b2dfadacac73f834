#!/usr/bin/env bash
# The README's run command: the cyclic torsional shear test of the reference
# study on G1 at full size (examples/g1_ts_test.prm): builds the specimen
# once (5100 beads, cap, membrane; reused from output/g1_ts/phase3.h5 on
# later runs), twists it at six amplitudes from 1e-4 % to 4e-2 %, and writes
# G and D against the lab test TS1-100-01 with the figures.
# Output: output/g1_ts/specimen_report.md and output/g1_ts/twist/ (report.md,
# results.csv, comparison.csv, curves.png, loops.png, profiles.png,
# cumulative_torque.png, series.csv, snapshots.xmf). After a kill, run it
# again with --resume: bash scripts/run_main_job.sh --resume
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/apps/torshear run examples/g1_ts_test.prm "$@"
echo "Results: output/g1_ts/twist/report.md (figures beside it)"
