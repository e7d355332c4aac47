#!/usr/bin/env bash
# candidate_outcomes.sh EIGENHAND OUT_DIR: every candidate of the SDM hand
# (designs/sdm4f) on the five objects of pools/objects, 400 per object (the
# counts the docs cite): its outcome, contacts, unbalances, epsilon and
# stiffness (the CSV) and the touched grasps' postures and contacts (the
# pool), numbers written round-trip. Run it with two binaries and diff the
# two directories: a change meant only to be faster must leave them equal.
set -eu
B=$1
O=$(mkdir -p "$2" && cd "$2" && pwd)
cd "$(dirname "$0")/../.."
for obj in glass flask mug phone airplane; do
  "$B" candidates -q --design designs/sdm4f --object "pools/objects/$obj.obj" -n 400 --threads 2 \
    -o "$O/$obj.yaml" --csv "$O/$obj.csv" >"$O/$obj.stdout"
done
# the generated pools name the command that made them (its output path)
sed -i -E "s#$O#OUT#g" "$O"/*.yaml
