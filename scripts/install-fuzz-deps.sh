#!/usr/bin/env bash
# Installs what scripts/fuzz.sh needs beyond scripts/install-deps.sh: clang with libFuzzer. Idempotent.
set -euo pipefail
bash "$(dirname "$0")/install-deps.sh"
PKGS=(clang libclang-rt-14-dev)
bash "$(dirname "$0")/ensure-packages.sh" install-fuzz-deps "${PKGS[@]}"
