#!/usr/bin/env bash
# The compiler's vectorisation report for the core's files, with the build's own flags
# (build/compile_commands.json): which loops became SIMD and why the others did not.
#   bash bench/vectorisation.sh [sim/system.cpp sim/neighbour_list.cpp]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/compile_commands.json ] || { echo "configure first: bash scripts/setup.sh"; exit 2; }
for src in "${@:-sim/system.cpp sim/neighbour_list.cpp}"; do
  for f in $src; do
    cmd=$(python3 - "$PWD/$f" <<'PY'
import json, sys, shlex
for e in json.load(open("build/compile_commands.json")):
    if e["file"] == sys.argv[1]:
        args = shlex.split(e["command"])
        out = args.index("-o")
        del args[out:out + 2]
        print(shlex.join(args + ["-o", "/dev/null", "-fopt-info-vec-optimized", "-fopt-info-vec-missed"]))
PY
)
    echo "== $f"
    (cd build && eval "$cmd" 2>&1) | grep -E "^$PWD/$f:[0-9]+:[0-9]+: (optimized: loop vectorized|missed: couldn't vectorize loop|missed: not vectorized: (control flow|no vectype|multiple nested|statement can throw))" \
      | sed "s|^$PWD/||" | sort -t: -k2,2n | uniq
  done
done
