# Sourced by the benchmark scripts: prepares the settled bed of 10,000 two-sphere
# clusters (untimed) and sets $clusters_scene to a copy of
# data/examples/bench_clusters_10000.json that restarts from it.
#
# The bed is settled by data/examples/bench_clusters_settle.json and cached in
# $VOIDSPAN_BENCH_CACHE (default /tmp/voidspan_bench_cache), keyed by the settling scene
# and the voidspan version; a cached checkpoint this build cannot read (e.g. another
# checkpoint format) is settled again. Needs $ROOT, $VOIDSPAN, $WORK and jq.
prepare_cluster_bed() {
  local cache=${VOIDSPAN_BENCH_CACHE:-/tmp/voidspan_bench_cache}
  local settle=$ROOT/data/examples/bench_clusters_settle.json key settled
  key=$( (cat "$settle"; "$VOIDSPAN" --version) | sha256sum | cut -c1-16)
  settled=$cache/clusters_settled_$key.bin
  clusters_scene=$WORK/bench_clusters_10000.json
  # bench_clusters_10000.json's restart_from is relative to data/examples: point it at the cache.
  jq --arg c "$settled" '.restart_from = $c' "$ROOT/data/examples/bench_clusters_10000.json" >"$clusters_scene"
  # --steps 0 only loads the checkpoint: exit 2 if it is missing or unreadable by this build.
  if ! "$VOIDSPAN" simulate "$clusters_scene" --steps 0 --out "$WORK/clusters_probe" >/dev/null 2>&1; then
    echo "settling the cluster bed (untimed, cached as $settled) ..." >&2
    mkdir -p "$cache"
    "$VOIDSPAN" simulate "$settle" --json --threads 2 --out "$WORK/clusters_settle" >"$WORK/clusters_settle.json" \
      2>"$WORK/clusters_settle.err" || { echo "settling failed, see $WORK/clusters_settle.err" >&2; exit 1; }
    cp "$WORK/clusters_settle/checkpoint.bin" "$settled.tmp" && mv "$settled.tmp" "$settled"
    jq -r '"settled: \(.steps) steps (stop: \(.stop_reason)), \(.contacts) contacts, unbalanced-force ratio \(.unbalanced_force_ratio), \(.wall_time_s) s wall"' \
      "$WORK/clusters_settle.json" >&2
  fi
}
