#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the demo on its
# embedded default (a rendered approach to a turbine). Output in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
exec build/examples/turbinenav-demo --out out/demo "$@"
