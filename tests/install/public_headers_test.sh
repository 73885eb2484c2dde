#!/usr/bin/env bash
# Each public header compiles on its own, with nothing but include/ (and the generated
# version.hpp) on the include path: no header leans on another's includes or on src/.
#   public_headers_test.sh CXX INCLUDE_DIR GENERATED_INCLUDE_DIR
set -euo pipefail
cxx=$1 include=$2 generated=$3
headers=("$include"/phong/*.hpp "$generated"/phong/*.hpp)
[[ ${#headers[@]} -ge 14 ]] || { echo "FAIL: only ${#headers[@]} public headers found"; exit 1; }
if grep -nE '#include +"' "${headers[@]}"; then
  echo "FAIL: a public header includes a private one (\"...\"): only <phong/...> and system headers"
  exit 1
fi
# One compiler per header, two at a time (the machine's cores); each prints FAIL on error.
export cxx include generated
printf '%s\n' "${headers[@]}" | xargs -P 2 -I{} bash -c '
  name=phong/$(basename "{}")
  echo "#include <$name>" | "$cxx" -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror \
    -I"$include" -I"$generated" -x c++ - || { echo "FAIL: <$name> does not compile alone"; exit 1; }'
echo "${#headers[@]} public headers compile alone"
