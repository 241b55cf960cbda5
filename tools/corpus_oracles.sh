#!/usr/bin/env bash
# Writes OpenSees' outputs of the differential corpus (tests/corpus/*.tcl) as the test oracles
# in tests/corpus/oracle/<name>/ (docs/compatibility.md). Needs an OpenSees executable built
# as docs/opensees-plugin.md §1 says (not part of CI).
#   tools/corpus_oracles.sh /path/to/OpenSees [script.tcl ...]
# WRI scripts (tests/corpus/wri_*.tcl) need WRI.so (docs/opensees-plugin.md): they are included
# when WRI_SO_DIR names the folder holding it (e.g. WRI_SO_DIR=build-plugin).
set -euo pipefail
ops=${1:?usage: tools/corpus_oracles.sh /path/to/OpenSees [script.tcl ...]}
shift
cd "$(dirname "$0")/.."
scripts=("$@")
if [ ${#scripts[@]} -eq 0 ]; then
  if [ -n "${WRI_SO_DIR:-}" ]; then scripts=($(ls tests/corpus/*.tcl | grep -v '/check\.tcl$'))
  else scripts=($(ls tests/corpus/*.tcl | grep -v '/check\.tcl$' | grep -v '/wri_')); fi
fi
if [ -n "${WRI_SO_DIR:-}" ]; then export LD_LIBRARY_PATH="$(cd "$WRI_SO_DIR" && pwd)${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"; fi
for s in "${scripts[@]}"; do
  name=$(basename "$s" .tcl)
  dir=tests/corpus/oracle/$name
  rm -rf "$dir"
  mkdir -p "$dir"
  if ! "$ops" "$s" "$dir" > "/tmp/corpus_oracle_$name.log" 2>&1 </dev/null; then
    echo "$name: OpenSees failed (/tmp/corpus_oracle_$name.log)" >&2
    exit 1
  fi
  echo "$name: $(ls "$dir" | wc -l) files"
done
ver=$(echo 'puts [version]' | "$ops" 2>&1 | grep -E '^[0-9]' | head -1 || true)
commit=${OPENSEES_COMMIT:-unknown}
echo "OpenSees $ver (commit $commit); written by tools/corpus_oracles.sh on $(date -u +%Y-%m-%d)" > tests/corpus/oracle/OPENSEES_VERSION
