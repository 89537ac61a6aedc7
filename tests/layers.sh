#!/usr/bin/env bash
# The layer order, checked on the sources: sim <- maps/analysis <- maps/sweep <- maps/figures -> render,
# maps/figures <- maps/report (pages of what the figures drew),
# app above all; VTK only in render/; each file format read only by its record.
# Prints every violation and exits 1 if there is any.
set -uo pipefail
cd "$(dirname "$0")/.."
bad=0
allowed() {  # folder -> the include prefixes it may use
  case "$1" in
    sim) echo "sim/" ;;
    render) echo "render/" ;;
    maps/analysis) echo "sim/ maps/analysis/" ;;
    maps/sweep) echo "sim/ maps/analysis/ maps/sweep/" ;;
    maps/figures) echo "sim/ maps/analysis/ maps/sweep/ maps/figures/ render/" ;;
    maps/report) echo "sim/ maps/analysis/ maps/sweep/ maps/figures/ maps/report/ render/colour_map.hpp" ;;
    app) echo "sim/ maps/analysis/ maps/sweep/ maps/figures/ maps/report/ render/ app/" ;;
  esac
}
for layer in sim render maps/analysis maps/sweep maps/figures maps/report app; do
  ok=$(allowed "$layer")
  while IFS= read -r file; do
    while IFS= read -r inc; do
      hit=0
      for p in $ok; do [[ "$inc" == "$p"* ]] && hit=1; done
      if ((!hit)); then echo "$file includes \"$inc\": against the layer order"; bad=1; fi
    done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$file")
    if [[ "$layer" != render ]] && grep -q '^#include <vtk' "$file"; then echo "$file includes VTK outside render/"; bad=1; fi
  done < <(find "$layer" -maxdepth 2 -name '*.cpp' -o -maxdepth 2 -name '*.hpp' | grep -v '^maps/[a-z]*/.*/' | sort)
done
# Each file format has one record: JSON files are parsed by the JSON records only, fields.h5 by its own.
for f in $(grep -rl 'nlohmann::json::parse' sim render maps app); do
  [[ "$f" == maps/analysis/json_file.cpp ]] || { echo "$f parses JSON outside the records (maps/analysis/json_file.cpp)"; bad=1; }
done
for f in $(grep -rl '"/time_averaged/\|"/phase_binned/\|"/profiles/' sim render maps app); do
  [[ "$f" == maps/analysis/fields_file.cpp ]] || { echo "$f reads fields.h5 outside its record"; bad=1; }
done
for f in $(grep -rlE '"(specific_damping_capacity|order_parameters|phase)"\]|\["(gamma|phase|status)"\]' sim render maps app); do
  [[ "$f" == maps/analysis/run_summary.cpp ]] || { echo "$f names summary.json keys outside its record"; bad=1; }
done
if ((bad)); then exit 1; fi
echo "layers: every include follows sim <- maps/analysis <- maps/sweep <- maps/figures -> render; the records own their formats"
