#!/usr/bin/env bash
# Sets up, builds and runs the main job: the verification report of the Shuttle LWT External Tank
# LO2 tank against NSTS 08209 Table 3.3.1.2.1, in out/lwt-lo2-report/ (open report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh slosh # the program alone: the tests are the second command's
./build/slosh report --case cases/et-lwt-lo2.toml -o out/lwt-lo2-report
echo "main job: open out/lwt-lo2-report/report.html"
