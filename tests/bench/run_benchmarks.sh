#!/usr/bin/env bash
# make bench: runs every benchmark program and keeps its JSON next to the console output.
set -euo pipefail
build=$1; out=$2
for b in "$build"/tests/bench/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name" >&2
  "$b" --benchmark_out="$out/$name.json" --benchmark_out_format=json
done
