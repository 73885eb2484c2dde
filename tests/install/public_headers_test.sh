#!/usr/bin/env bash
# Each public header compiles on its own, with nothing but include/ (and the generated
# version.hpp) on the include path: no header leans on another's includes or on src/.
#   public_headers_test.sh CXX INCLUDE_DIR GENERATED_INCLUDE_DIR
set -euo pipefail
cxx=$1 include=$2 generated=$3
status=0
count=0
for header in "$include"/phong/*.hpp "$generated"/phong/*.hpp; do
  name=phong/$(basename "$header")
  if ! echo "#include <$name>" | "$cxx" -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror \
      -I"$include" -I"$generated" -x c++ -; then
    echo "FAIL: <$name> does not compile alone"
    status=1
  fi
  if grep -nE '#include +"' "$header"; then
    echo "FAIL: <$name> includes a private header (\"...\"); public headers include only <phong/...> and system headers"
    status=1
  fi
  count=$((count + 1))
done
[[ $count -ge 14 ]] || { echo "FAIL: only $count public headers found"; exit 1; }
echo "$count public headers compile alone"
exit $status
