#!/usr/bin/env bash
# Writes the divesim(1) man page with help2man: the synopsis and options from `divesim --help`,
# then one section per command from `divesim COMMAND --help`, so the man page cannot drift from
# the program. Usage: scripts/make-man-page.sh HELP2MAN DIVESIM OUTPUT
set -euo pipefail
help2man=$1 divesim=$2 out=$3
include=$(mktemp)
trap 'rm -f "$include"' EXIT
commands=$("$divesim" --help | awk '/^Subcommands:/{s=1; next} s && NF {print $1}')
for c in $commands; do
  {
    echo "[COMMAND ${c^^}]"
    echo ".nf"
    "$divesim" "$c" --help | sed 's/\\/\\e/g; s/^\./\\\&./'
    echo ".fi"
  } >> "$include"
done
"$help2man" --no-info --no-discard-stderr --name="adaptive depth control simulator for AUVs" \
  --section=1 --include="$include" --output="$out.tmp" "$divesim"
mv "$out.tmp" "$out"
