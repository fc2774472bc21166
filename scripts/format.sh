#!/usr/bin/env bash
# Formats the project's C++ sources (engine/, app/, tests/, python/: *.cpp, *.hpp) with Debian 12's clang-format
# (14) and the repository's .clang-format. Only files git knows or would add are touched, so build
# directories and anything .gitignore excludes are left alone.
# Usage: scripts/format.sh [--check] [FILE...]
#   (no option)  rewrites the files in place
#   --check      changes nothing; lists the files that are not formatted and exits 1 if there are any
#   FILE...      only these files (default: every C++ source under engine/, app/, tests/ and python/)
# CLANG_FORMAT overrides the binary (default clang-format-14, else clang-format); other major versions
# format some constructs differently, so the tree is formatted and checked with 14.
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
files=()
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    -h | --help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "format: unknown option $arg" >&2; exit 2 ;;
    *) files+=("$arg") ;;
  esac
done

if [ -n "${CLANG_FORMAT:-}" ]; then
  tool="$CLANG_FORMAT"
elif command -v clang-format-14 >/dev/null; then
  tool=clang-format-14
elif command -v clang-format >/dev/null; then
  tool=clang-format
else
  echo "format: clang-format not found (scripts/setup-debian.sh installs it)" >&2
  exit 2
fi
command -v "$tool" >/dev/null || { echo "format: $tool not found" >&2; exit 2; }

if [ ${#files[@]} -eq 0 ]; then
  # Tracked files and new ones not ignored, as they are on disk (a deleted file is left out).
  while IFS= read -r -d '' f; do
    [ -f "$f" ] && files+=("$f")
  done < <(git ls-files -z --cached --others --exclude-standard -- \
             'engine/*.cpp' 'engine/*.hpp' 'app/*.cpp' 'app/*.hpp' 'tests/*.cpp' 'tests/*.hpp' \
             'python/*.cpp' 'python/*.hpp' | sort -zu)
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "format: no C++ sources found" >&2
  exit 2
fi
for f in "${files[@]}"; do
  [ -f "$f" ] || { echo "format: no such file: $f" >&2; exit 2; }
done

jobs="$(nproc 2>/dev/null || echo 2)"
"$tool" --style=file --dump-config >/dev/null  # a broken .clang-format fails here, not file by file
if [ "$check" -eq 1 ]; then
  # --dry-run --Werror reports each difference as "FILE:LINE:COL: error: ..."; each batch of files keeps
  # only the names, so the parallel batches' reports cannot interleave mid-line.
  unformatted="$(printf '%s\0' "${files[@]}" |
    xargs -0 -n 32 -P "$jobs" sh -c \
      '"$0" --style=file --dry-run --Werror "$@" 2>&1 >/dev/null | sed -nE "s/^(.+):[0-9]+:[0-9]+: error: .*/\1/p" | sort -u' \
      "$tool" | sort -u)"
  if [ -n "$unformatted" ]; then
    count="$(printf '%s\n' "$unformatted" | wc -l)"
    echo "format: $count of ${#files[@]} files are not formatted ($("$tool" --version | head -n 1)):" >&2
    printf '%s\n' "$unformatted" | sed 's/^/  /' >&2
    echo "format: run scripts/format.sh to fix them" >&2
    exit 1
  fi
  echo "format: all ${#files[@]} files are formatted"
else
  printf '%s\0' "${files[@]}" | xargs -0 -n 32 -P "$jobs" "$tool" --style=file -i
  echo "format: formatted ${#files[@]} files"
fi
