#!/usr/bin/env bash
# Installs phonglab's build and test dependencies from Debian packages, only those missing.
# Idempotent: a second run with everything present does nothing and touches no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3
  libglfw3-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev libegl-dev libegl-mesa0
  nlohmann-json3-dev libstb-dev python3-glad libcli11-dev libpng-dev libtinyobjloader-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  xvfb xdotool x11-apps
  valgrind
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
