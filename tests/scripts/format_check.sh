#!/bin/bash
# Every C++ source of the project is formatted by its .clang-format
# (clang-format 14, installed by scripts/install_dependencies.sh); lists the
# files that are not. To format: clang-format -i -style=file FILE...
# usage: format_check.sh SOURCE_DIR
set -u
cd "$1" || exit 1
formatter=$(command -v clang-format-14 || command -v clang-format) ||
  { echo "clang-format is not installed (bash scripts/install_dependencies.sh)"; exit 1; }
bad=0
n=0
while IFS= read -r f; do
  n=$((n + 1))
  if ! "$formatter" -style=file "$f" | cmp -s - "$f"; then
    echo "not formatted: $f"
    bad=$((bad + 1))
  fi
done < <(find common dem fem coupling apps tests bench \( -name '*.h' -o -name '*.cc' \) | sort)
echo "$n files checked, $bad not formatted"
test $bad -eq 0
