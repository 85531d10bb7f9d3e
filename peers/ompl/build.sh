#!/usr/bin/env bash
# Builds the OMPL driver peers/ompl/build/pathbench-ompl (C++17, linked with OMPL 1.5 from the
# Debian package libompl-dev). pathbench finds it through PATHBENCH_OMPL or --ompl-driver.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
include="$(ls -d /usr/include/ompl-1.* 2>/dev/null | sort -V | tail -n 1 || true)"
if [[ -z "$include" ]]; then
    echo "peers/ompl/build.sh: OMPL headers not found; install them with" >&2
    echo "    apt-get install -y libompl-dev ompl-demos" >&2
    exit 2
fi
mkdir -p "$here/build"
"${CXX:-g++}" -std=c++17 -O2 -Wall -Wextra \
    -I"$include" -I/usr/include/eigen3 \
    "$here"/src/*.cpp -o "$here/build/pathbench-ompl.tmp" -lompl -lpthread
mv "$here/build/pathbench-ompl.tmp" "$here/build/pathbench-ompl"
echo "built $here/build/pathbench-ompl"
