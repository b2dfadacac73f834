#!/bin/bash
# cmake --install into a staging prefix; a downstream project configured
# with find_package(torshear) against it builds and runs; the installed
# executable runs and finds the installed plotting scripts.
# usage: install_downstream_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$1; src=$2
stage=$PWD/install_staging; work=$PWD/downstream_build
rm -rf "$stage" "$work"
cmake --install "$build" --prefix "$stage" > install.log 2>&1 ||
  { cat install.log; echo "cmake --install failed"; exit 1; }
for f in bin/torshear include/torshear/dem/dem_solver.h \
         include/torshear/common/csv_table.h share/torshear/scripts/plot_gap.py \
         lib/cmake/torshear/torshearConfig.cmake; do
  test -e "$stage/$f" || { echo "not installed: $f"; exit 1; }
done
ls "$stage"/lib/libtorshear_*.a > /dev/null 2>&1 || { echo "no libraries installed"; exit 1; }
cmake -S "$src/tests/downstream" -B "$work" -DCMAKE_PREFIX_PATH="$stage" \
  > configure.log 2>&1 || { cat configure.log; echo "downstream configure failed"; exit 1; }
cmake --build "$work" -j2 > build.log 2>&1 ||
  { tail -30 build.log; echo "downstream build failed"; exit 1; }
"$work/downstream" || { echo "downstream run failed"; exit 1; }
"$stage/bin/torshear" --version | grep -q "torshear" ||
  { echo "the installed torshear does not run"; exit 1; }
# the installed executable takes its scripts from the installed tree
"$stage/bin/torshear" --version | grep -qx "scripts $stage/share/torshear/scripts" ||
  { "$stage/bin/torshear" --version; echo "the installed torshear does not find its scripts"; exit 1; }
TORSHEAR_SCRIPTS=/elsewhere "$stage/bin/torshear" --version | grep -qx "scripts /elsewhere" ||
  { echo "TORSHEAR_SCRIPTS does not override the script directory"; exit 1; }
# its starting cases come from the installed examples and data
"$stage/bin/torshear" prm-template gap > installed_gap.prm &&
  grep -q "= $stage/share/torshear/examples/g1_screening.prm" installed_gap.prm &&
  "$stage/bin/torshear" prm-check installed_gap.prm > /dev/null ||
  { echo "the installed torshear's gap template does not use the installed examples"; exit 1; }
echo "install and downstream OK"
