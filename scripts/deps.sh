#!/usr/bin/env bash
# Installs the Debian packages bvhlab needs, if any is missing. As root it runs apt-get itself
# (refreshing the package lists first); otherwise it prints the exact command and fails.
#   scripts/deps.sh            everything: build, measure, test, analyse
#   scripts/deps.sh analysis   only what the analysis needs to write the report from results
set -euo pipefail

analysis_packages=(python3-pandas python3-matplotlib python3-scipy python3-statsmodels python3-markdown)
packages=(
  cmake ninja-build pkg-config g++ make git time
  libbenchmark-dev libbenchmark-tools libgtest-dev libopenimageio-dev libembree-dev libcli11-dev
  python3-pytest "${analysis_packages[@]}"
)
case "${1:-}" in
  "") ;;
  analysis) packages=("${analysis_packages[@]}") ;;
  *) echo "deps: unknown package group '$1' (use: analysis, or nothing for all)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

command="apt-get update && apt-get install -y ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "deps: missing Debian packages: ${missing[*]}" >&2
  echo "deps: run as root: $command" >&2
  exit 1
fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q "${missing[@]}"
