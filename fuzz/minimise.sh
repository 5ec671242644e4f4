#!/usr/bin/env bash
# Minimises fuzz/corpus/TARGET before committing it (docs/development.md#fuzzing): the named
# seed files stay, and of the inputs the fuzzer added (named by their SHA-1) only those of at
# most MAX_BYTES (default 1024) that reach a code edge the seeds and smaller inputs do not are
# kept: libFuzzer's merge on edges alone (-use_counters=0, no hit counts).
# Usage: fuzz/minimise.sh TARGET [MAX_BYTES]      (nightly toolchain and cargo-fuzz needed)
set -euo pipefail
cd "$(dirname "$0")/.."
target=$1
max=${2:-1024}
dir=fuzz/corpus/$target
pool=$(mktemp -d)
trap 'rm -rf "$pool"' EXIT
find "$dir" -type f -regextype posix-extended -regex '.*/[0-9a-f]{40}' -exec mv {} "$pool/" \;
find "$pool" -type f -size +"${max}"c -delete
cargo +nightly fuzz run "$target" "$dir" "$pool" -- \
    -merge=1 -use_counters=0 -max_len=65536 -rss_limit_mb=2048 -timeout=10
