#!/usr/bin/env bash
# Figs 3.26-3.28: coherence within a component (firmness 0.9/0.5) for three networks of connections.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for net in chain star neighbours; do
  strip "fig-3.2x-$net" "$EX/clay-chunk.model" "$EX/chunk-pull-$net.anim" "0 2 4 6 8 10"
done
