#!/usr/bin/env bash
# Checks C++ files against .clang-format (clang-format --dry-run -Werror); exits 1 listing the misformatted ones.
# Which files: with origin/main, those changed relative to the merge-base with it (committed, uncommitted and
# untracked; none when HEAD is origin/main); without origin/main, or with `--all`, every C++ file in the checkout
# that git tracks or would track (not ignored). SYMSKEL_FORMAT_BASE=REV sets the base explicitly.
# Fix with: clang-format -i FILE...
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${root}"
cxx_pattern='\.(h|hh|hpp|hxx|c|cc|cpp|cxx|ipp|tpp)$'

base="${SYMSKEL_FORMAT_BASE:-}"
if [[ -z "${base}" && "${1:-}" != "--all" ]] && git rev-parse -q --verify origin/main >/dev/null; then
  base="$(git merge-base HEAD origin/main)"
fi

if [[ -n "${base}" ]]; then
  scope="changed since $(git rev-parse --short "${base}")"
  mapfile -t files < <({ git diff --name-only --diff-filter=ACMR "${base}" --
                         git ls-files --others --exclude-standard; } | grep -E "${cxx_pattern}" | sort -u)
else
  scope="tracked"
  mapfile -t files < <(git ls-files --cached --others --exclude-standard | grep -E "${cxx_pattern}" | sort -u)
fi

bad=()
for file in "${files[@]}"; do
  [[ -f "${file}" ]] || continue
  clang-format --dry-run -Werror "${file}" >/dev/null 2>&1 || bad+=("${file}")
done

if [[ ${#bad[@]} -gt 0 ]]; then
  printf 'check-format: %d of %d C++ files (%s) are not formatted per .clang-format:\n' "${#bad[@]}" "${#files[@]}" "${scope}"
  printf '  %s\n' "${bad[@]}"
  printf 'check-format: fix with: clang-format -i %s\n' "${bad[*]}"
  exit 1
fi
printf 'check-format: %d C++ files (%s) are formatted per .clang-format\n' "${#files[@]}" "${scope}"
