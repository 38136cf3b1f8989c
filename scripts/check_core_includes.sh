#!/bin/sh
# Fails when core/ includes anything from scenes/, widgets/ or app/, or when core/sim includes a
# layer above it (core/env, core/rl, core/train): arrows point down only.
# Usage: scripts/check_core_includes.sh [REPOSITORY_ROOT]; CTest runs it as structure.core_includes.
root="${1:-$(dirname "$0")/..}"
status=0

# Lists the #include lines under folder $1 whose path starts with one of the prefixes in $2.
includes() {
  grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)/" "$root/$1" \
    --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.cc' 2>/dev/null
}

found=$(includes core 'scenes|widgets|app')
if [ -n "$found" ]; then
  echo "core/ must not include scenes/, widgets/ or app/ headers:"
  echo "$found"
  status=1
fi
found=$(includes core/sim 'core/env|core/rl|core/train')
if [ -n "$found" ]; then
  echo "core/sim must not include core/env, core/rl or core/train headers:"
  echo "$found"
  status=1
fi
[ "$status" -eq 0 ] && echo "core/ includes nothing from scenes/, widgets/ or app/; core/sim nothing from env, rl, train"
exit "$status"
