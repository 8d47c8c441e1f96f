#!/bin/bash
# Start an OpenFOAM replay case on a finer grid at time T from a coarser run's fields at T, so
# that a finer reference of a late window (the replay's strong episodes) costs only that window.
#
# Usage: openfoam_map_restart.sh SOURCE TARGET_CASE T
#
# SOURCE is an OpenFOAM case, or a wap O-grid run (a directory with case.toml and
# checkpoint/state.bin, run to time.t_end = T on the same motion table): then TARGET starts
# from wap's flow, so that both solvers go on from one common state (step 3 below becomes
# scripts/openfoam_start_from_wap.py: `wap sample` at every cell centre; $WAP names the wap
# binary, build/wap by default).
#
# Both cases come from the peers' make_replay_case.py with the same kinematics table; SOURCE
# must have written its fields at T (--writeInterval). Both meshes move rigidly with the foil
# by the same table, so at T they have the same pose and the fields map cell by cell in the lab
# frame:
#   1. the target mesh is moved to its pose at T by moveDynamicMesh in one step of length T
#      (solid-body motion is absolute, so one step lands on the table's pose at T);
#   2. T/uniform (which would restart with that step's deltaT) and meshPhi are removed;
#   3. mapFields -consistent interpolates SOURCE's U and p at T onto the target's cells;
#   4. the old-time fields it maps too (U_0, p_0, ...: the source's previous step, on the source's
#      step length) are removed, so that the target's first step starts clean from U and p alone.
#      With a mapped U_0, G4n's first momentum solve stopped on a floating-point exception
#      (twentieth session).
# Then run pimpleFoam in TARGET: it starts from its latest time, T (startFrom latestTime),
# with its own deltaT; its forces go to postProcessing/forces/T/, which
# scripts/openfoam_reference_csv.py joins with any earlier start. The first ~0.1 time units
# carry the coarse run's boundary layer and should be left out of comparisons.
# For a G2 (288 x 119) target set `nCorrectors 3` in its system/fvSolution first: with the
# generator's two PISO correctors G2 develops a step-to-step odd-even mode that holds its step at
# ~2.5e-4; with three it is clean and three times cheaper (docs/validation.md, nineteenth session).
set -euo pipefail
if [ $# -ne 3 ]; then
  sed -n '2,16p' "$0" >&2
  exit 2
fi
src=$(realpath "$1")
tgt=$(realpath "$2")
T=$3
from_wap=0
if [ -f "$src/case.toml" ] && [ -f "$src/checkpoint/state.bin" ]; then
  from_wap=1
  wap=$(realpath "${WAP:-build/wap}")
  here=$(cd "$(dirname "$0")" && pwd)
  need=("$tgt/0" "$tgt/system/controlDict" "$wap")
else
  need=("$src/$T" "$tgt/0" "$tgt/system/controlDict")
fi
for d in "${need[@]}"; do
  if [ ! -e "$d" ]; then
    echo "openfoam_map_restart.sh: $d does not exist" >&2
    exit 1
  fi
done
# The mesh moves by the table constant/motion.dat, which make_replay_case.py ends 0.2 past the
# endTime it was given. A run past the table's end stops there, and over its last interval the
# motion is wrong: a G6n run whose endTime had been raised to the table's end (14.05) doubled its
# F_y over the last 0.002 and carried that into its flow (docs/validation.md, thirty-fifth
# session). So the target's endTime must stay 0.05 inside the table; remake the case (or its
# motion.dat, with the generator's --endTime) for a longer run.
table="$tgt/constant/motion.dat"
if [ -f "$table" ]; then
  last=$(awk '/^\([0-9]/ { t = substr($1, 2) } END { print t }' "$table")
  end=$(awk '$1 == "endTime" { sub(/;/, "", $2); print $2 }' "$tgt/system/controlDict")
  if [ -z "$last" ] || [ -z "$end" ] || awk -v l="$last" -v e="$end" 'BEGIN { exit !(l < e + 0.05) }'; then
    echo "openfoam_map_restart.sh: $table ends at t = ${last:-?}, and system/controlDict's endTime is ${end:-?}; the table must run at least 0.05 past endTime (remake the case with a later --endTime)" >&2
    exit 1
  fi
fi
if [ -e "$tgt/$T" ]; then
  echo "openfoam_map_restart.sh: $tgt/$T exists already; remove it to map again" >&2
  exit 1
fi
if [ -f /usr/share/openfoam/etc/bashrc ]; then
  set +u
  # shellcheck disable=SC1091
  source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
  set -u
fi
cd "$tgt"
cp system/controlDict system/controlDict.run
trap 'cp system/controlDict.run system/controlDict' EXIT
sed -e "s/^endTime .*/endTime         $T;/" -e "s/^deltaT .*/deltaT          $T;/" \
  -e "s/^adjustTimeStep .*/adjustTimeStep  no;/" -e "s/^writeControl .*/writeControl    timeStep;/" \
  -e "s/^writeInterval .*/writeInterval   1;/" -e "s/^writeFormat .*/writeFormat     ascii;/" \
  system/controlDict.run > system/controlDict
moveDynamicMesh -noFunctionObjects > log.moveDynamicMesh 2>&1
if [ ! -f "$T/polyMesh/points" ]; then
  echo "openfoam_map_restart.sh: moveDynamicMesh wrote no $T/polyMesh/points (log.moveDynamicMesh)" >&2
  exit 1
fi
rm -rf "$T/uniform" "$T"/meshPhi*
cp 0/U 0/p "$T/"
if [ "$from_wap" -eq 1 ]; then
  postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1
  python3 "$here/openfoam_start_from_wap.py" . "$T" "$src" --wap "$wap"
  rm -f 0/C 0/Cx 0/Cy 0/Cz 0/V
  echo "started $tgt at t = $T from wap's flow in $src; now run pimpleFoam in $tgt"
else
  mapFields "$src" -sourceTime "$T" -consistent > log.mapFields 2>&1
  rm -f "$T"/*_0
  echo "mapped $src at t = $T onto $tgt (log.mapFields); now run pimpleFoam in $tgt"
fi
