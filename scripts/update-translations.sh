#!/usr/bin/env bash
# Refreshes translations/*.ts from the studio's sources (gui/, recursive). Locations are not stored, so the
# .ts files change only when a message does; vanished messages are dropped.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
lupdate="${LUPDATE:-}"
if [[ -z "$lupdate" ]]; then
  for candidate in /usr/lib/qt6/bin/lupdate "$(command -v lupdate6 || true)" "$(command -v lupdate || true)"; do
    if [[ -n "$candidate" && -x "$candidate" ]]; then lupdate="$candidate"; break; fi
  done
fi
if [[ -z "$lupdate" ]]; then
  echo "update-translations: lupdate not found (Debian: apt-get install qt6-l10n-tools), or set LUPDATE" >&2
  exit 1
fi
cd "$root"
"$lupdate" -silent -recursive -extensions cpp,h -locations none -no-obsolete gui -ts translations/*.ts "$@"
for ts in translations/*.ts; do
  echo "$ts: $(grep -c '<message' "$ts") messages, $(grep -c 'type="unfinished"' "$ts" || true) unfinished"
done
