#!/bin/bash
# The library boundaries of docs/architecture.md: every project include of a
# library's sources names a library it may include, no file named gap_*
# stands directly under coupling/, and the error types exist once.
# usage: layout_check.sh SOURCE_DIR
set -u
cd "$1" || exit 1
status=0
# allowed: library folder -> include prefixes it may use (besides its own)
check() {
  local dir=$1; shift
  local allowed="$*"
  local files
  files=$(find "$dir" -maxdepth 1 \( -name '*.h' -o -name '*.cc' \))
  for f in $files; do
    grep -o '^#include "[^"]*"' "$f" | sed 's/#include "//; s/"$//' | while read -r inc; do
      local ok=0
      for a in $allowed; do
        case $inc in "$a"/*) ok=1 ;; esac
      done
      # the particle core never includes the specimen built on it
      case $dir:$inc in dem*:dem/specimen/*) [ "$dir" = dem/specimen ] || ok=0 ;; esac
      if [ $ok -eq 0 ]; then
        echo "$f includes $inc: $dir may include only ${allowed// /, }"
        echo bad >> layout_check_failures.txt
      fi
    done
  done
}
rm -f layout_check_failures.txt
check common                common
check dem                   common dem
check dem/contact_models    common dem
check dem/walls             common dem
check dem/specimen          common dem
check fem                   common fem
check fem/membrane          common fem
check coupling/analysis     common coupling/analysis
check coupling/torsion      common dem fem coupling/analysis coupling/exchange coupling/torsion
check coupling/gap          common dem fem coupling/analysis coupling/exchange coupling/torsion coupling/gap
check coupling/exchange     common dem fem coupling/exchange
if [ -e layout_check_failures.txt ]; then status=1; rm -f layout_check_failures.txt; fi
for f in coupling/gap_*; do
  if [ -e "$f" ]; then echo "$f: gap files belong in coupling/gap/"; status=1; fi
done
n=$(grep -rl "class InputError\b" --include=*.h common dem fem coupling | wc -l)
if [ "$n" -ne 1 ]; then echo "InputError is defined in $n headers (one, common/errors.h)"; status=1; fi
if [ $status -eq 0 ]; then echo "layout: every include within its library's boundaries"; fi
exit $status
