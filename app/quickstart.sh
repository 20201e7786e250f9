#!/bin/sh
# The README's first command: on a fresh Debian machine, installs the Debian packages
# that are missing (chromium only for the test that looks at the reports in a real
# browser; pybind11 and Python's numpy, matplotlib and pytest for the Python package,
# docs/python.md), configures and builds pushcert in build/, and runs the main job:
# `pushcert batch` over the part library cases/library, writing certificates and
# reports to out/library/ (open out/library/index.html), and `pushcert stable` over
# the cases in cases/, writing out/stable/<case>.json and .svg, and `pushcert plan` on
# the scenes of cases/scenes/ (the paper's five experiments), each plan verified,
# writing out/scenes/<scene>.json and .svg, and imports the bundled drawing
# cases/cad/fixture_parts.dxf (`pushcert import`, docs/import.md) into out/cad/parts/
# and batches those parts into out/cad/library/.
set -eu
cd "$(dirname "$0")/.."

packages="cmake make g++ pkg-config libgmp-dev libmpfr-dev libcgal-dev libeigen3-dev \
libnlopt-cxx-dev coinor-libipopt-dev libboost-test-dev nlohmann-json3-dev libsqlite3-dev libbox2d-dev libpugixml-dev \
gfortran liblapack-dev libblas-dev parallel chromium \
pybind11-dev python3-dev python3-pytest python3-numpy python3-matplotlib python3-pandas"
sh app/install_packages.sh $packages

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
build/pushcert batch cases/library -o out/library
build/pushcert import cases/cad/fixture_parts.dxf --mu 1/4 -o out/cad/parts
build/pushcert batch out/cad/parts -o out/cad/library
build/pushcert stable cases/*.json -o out/stable
mkdir -p out/scenes
for scene in cases/scenes/*.json; do
  name=$(basename "$scene" .json)
  build/pushcert plan "$scene" --json --svg "out/scenes/$name.svg" > "out/scenes/$name.json"
  echo "planned $scene: out/scenes/$name.svg"
done
