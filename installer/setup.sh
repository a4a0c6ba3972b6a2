#!/usr/bin/env bash
# Installs the Debian 12 packages listed in installer/packages.txt that are not installed yet. Idempotent: when
# everything is there it changes nothing and does not touch the network. Run as root from any folder.
#   installer/setup.sh            what building, testing and the studio need
#   installer/setup.sh --fuzz     also installer/packages-fuzz.txt: clang and libFuzzer for scripts/fuzz.sh
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
lists=("${here}/packages.txt")

say() { printf 'setup: %s\n' "$*"; }
die() { printf 'setup: error: %s\n' "$*" >&2; exit 1; }

for argument in "$@"; do
  case "${argument}" in
    --fuzz) lists+=("${here}/packages-fuzz.txt") ;;
    *) die "unknown option '${argument}' (usage: setup.sh [--fuzz])" ;;
  esac
done
for list in "${lists[@]}"; do
  [[ -r "${list}" ]] || die "cannot read the package list ${list}"
done
if [[ "$(id -u)" -ne 0 ]]; then
  die "must run as root to install packages (try: sudo ${BASH_SOURCE[0]})"
fi
command -v dpkg-query >/dev/null && command -v apt-get >/dev/null ||
  die "dpkg-query and apt-get not found: this installer is for Debian 12 (bookworm)"

# Package names: the first word of each line, comments and blank lines dropped.
mapfile -t packages < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]].*$//' "${lists[@]}" | grep -v '^$')
[[ ${#packages[@]} -gt 0 ]] || die "no packages listed in ${lists[*]}"

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${db:Status-Status}' "${package}" 2>/dev/null || true)"
  [[ "${status}" == "installed" ]] || missing+=("${package}")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  say "all ${#packages[@]} packages of ${lists[*]/#"${here}"/installer} are installed; nothing to do"
  exit 0
fi

say "installing ${#missing[@]} of ${#packages[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
say "apt-get update"
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
say "installed: ${missing[*]}"
