#!/usr/bin/env bash
# Installs those of the given Debian packages that are missing (apt-get; root). Idempotent.
# Usage: bash scripts/ensure-packages.sh WHO PACKAGE... (WHO names the caller in the message)
set -euo pipefail
who=$1
shift
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "$who: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
