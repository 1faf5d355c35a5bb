#!/usr/bin/env bash
# Every sepdyn command the README and docs/ show, run as shown: it must exit 0, or the code its
# trailing comment names ("# exit 2: ..."). Output folders (-o DIR) go under WORKDIR.
#   check_docs.sh SEPDYN SOURCE_DIR WORKDIR
set -uo pipefail
sepdyn=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/root"
cd "$src" || exit 1
for entry in examples docs fuzz web; do ln -s "$src/$entry" "$work/root/$entry"; done
count=0 failed=0
# the commands: lines of sh blocks that start with the binary, continuation lines joined
commands=$(awk '
  /^```sh/ { in_block = 1; next }
  /^```/ { in_block = 0; next }
  in_block && /^build\/apps\/sepdyn\/sepdyn / { line = $0; while (line ~ /\\[[:space:]]*(#.*)?$/ && (getline next_line) > 0) {
      sub(/\\[[:space:]]*(#.*)?$/, "", line); line = line " " next_line }
    print line }
' README.md docs/*.md)
while IFS= read -r line; do
  [ -n "$line" ] || continue
  expected=0
  if [[ "$line" =~ \#.*exit\ ([0-9]+) ]]; then expected=${BASH_REMATCH[1]}; fi
  cmd=${line%%#*}
  cmd=${cmd/build\/apps\/sepdyn\/sepdyn/$sepdyn}
  # every path under out/ into the work folder; the runs quiet
  cmd=$(sed -E "s# out/# $work/out/#g; s# -o out\b# -o $work/out#g" <<< "$cmd")
  case "$cmd" in *" run "* | *" compare "* | *" analyze "*) cmd="$cmd -q" ;; esac
  count=$((count + 1))
  # run where the default folders (out/<name>/) are fresh: a root of links to the sources
  (cd "$work/root" && eval "$cmd") > "$work/last.txt" 2>&1 < /dev/null
  code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "FAIL (exit $code, expected $expected): $line"
    tail -3 "$work/last.txt"
    failed=$((failed + 1))
  fi
done <<< "$commands"
echo "$count commands from the docs, $failed failed"
[ "$failed" -eq 0 ] && [ "$count" -gt 10 ] && echo "docs OK"
