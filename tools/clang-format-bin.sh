#!/usr/bin/env bash
# Prints the clang-format to use: $CLANG_FORMAT, else clang-format-14 (Debian 12's, the one
# CI installs and the tree is formatted with), else clang-format.
set -euo pipefail
for c in "${CLANG_FORMAT:-}" clang-format-14 clang-format; do
  if [ -n "$c" ] && command -v "$c" > /dev/null; then command -v "$c"; exit 0; fi
done
echo "clang-format not found (bash packaging/bootstrap-debian.sh installs it)" >&2
exit 1
