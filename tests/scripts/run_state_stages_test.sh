#!/bin/bash
# scripts/run_state.sh pack on a staged output directory (the layout of
# torshear run / specimen: STAGE.h5 beside STAGE/): carried are the last
# end state, the running stage's checkpoint and the tables; not carried are
# the older end states, the finished stages' running checkpoints and final
# states, the snapshots. A top-level checkpoint.h5 (torshear dem) is kept;
# the specimen's end state (phase3.h5) is carried beside a later stage's.
# usage: run_state_stages_test.sh RUN_STATE_SH
set -u
state=$1
rm -rf stages stages.tar.xz
mkdir -p stages/phase1 stages/phase3 stages/twist
echo a > stages/phase1.h5
touch -d '2 minutes ago' stages/phase1.h5
echo b > stages/phase3.h5
for d in phase1 phase3; do
  echo c > stages/$d/checkpoint.h5; echo d > stages/$d/final_state.csv
  echo e > stages/$d/stage.csv
done
echo f > stages/twist/checkpoint.h5; echo g > stages/twist/series.csv
echo h > stages/twist/snapshot_00001.h5; echo k > stages/checkpoint.h5
bash "$state" pack stages stages.tar.xz || exit 1
got=$(tar -tJf stages.tar.xz | grep -v '/$' | sort | tr '\n' ' ')
want="./checkpoint.h5 ./phase1/stage.csv ./phase3.h5 ./phase3/stage.csv ./twist/checkpoint.h5 ./twist/series.csv "
echo "carried: $got"
test "$got" = "$want" || { echo "expected: $want"; exit 1; }

# a finished twist: its end state and the specimen's are carried, whatever
# the file times say (reading phase3.h5 again makes it the newest file)
rm -rf done done.tar.xz
mkdir -p done/phase1 done/phase3 done/twist
echo a > done/phase1.h5; echo b > done/twist.h5
echo c > done/twist/checkpoint.h5; echo d > done/twist/series.csv
echo e > done/phase3/stage.csv
touch -d '1 minute ago' done/twist.h5
echo f > done/phase3.h5
bash "$state" pack done done.tar.xz || exit 1
got=$(tar -tJf done.tar.xz | grep -v '/$' | sort | tr '\n' ' ')
want="./phase3.h5 ./phase3/stage.csv ./twist.h5 ./twist/series.csv "
echo "carried: $got"
test "$got" = "$want" || { echo "expected: $want"; exit 1; }

# a twist after a rest stage: the rested state (its start and schedule) is
# carried with the specimen's, the rest's record too; not its running
# checkpoint nor a state being written (rest.h5.part)
rm -rf rested rested.tar.xz
mkdir -p rested/phase3 rested/rest rested/twist
echo a > rested/phase3.h5; echo b > rested/phase3/stage.csv
echo c > rested/rest.h5; echo d > rested/rest/rest.csv
echo e > rested/rest/checkpoint.h5; echo f > rested/rest/final_state.csv
echo g > rested/twist/checkpoint.h5; echo h > rested/twist/series.csv
echo k > rested/rest.h5.part
bash "$state" pack rested rested.tar.xz || exit 1
got=$(tar -tJf rested.tar.xz | grep -v '/$' | sort | tr '\n' ' ')
want="./phase3.h5 ./phase3/stage.csv ./rest.h5 ./rest/rest.csv ./twist/checkpoint.h5 ./twist/series.csv "
echo "carried: $got"
test "$got" = "$want" || { echo "expected: $want"; exit 1; }
