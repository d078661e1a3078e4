#!/usr/bin/env bash
# The sharded study under a real scheduler on this machine: starts a single-node SLURM (single_node_slurm.sh), then
# runs soils/tests/test_shards.sh with its shards as a SLURM job array and the merge as a job depending on it
# (submit.sh): the merged outputs must equal one process's. As root; not part of ctest (ctest runs the same
# checks with GNU parallel).
#   scripts/cluster/check_slurm.sh [PATH/TO/soildem]        (default build/soildem)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
"$root/scripts/cluster/single_node_slurm.sh" start
SHARDS_VIA=slurm "$root/soils/tests/test_shards.sh" "${1:-$root/build/soildem}"
