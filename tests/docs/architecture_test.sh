#!/usr/bin/env bash
# tests/docs/architecture_test.sh SOURCE_DIR: docs/architecture.md's table of libraries is the
# CMake files' graph: every library target (shadebook_X, aliased shadebook::X) is a row and no
# other, and each row's "links" are the project libraries its target_link_libraries names.
set -u
src=$1
doc=$src/docs/architecture.md
files=$(find "$src/CMakeLists.txt" "$src/tools" "$src/harness" \( -name CMakeLists.txt -o -name '*.cmake' \) -type f)
# The project libraries target shadebook_$1 links, sorted, comma-separated.
links_of() {
  # shellcheck disable=SC2086
  awk -v t="target_link_libraries(shadebook_$1" '
    index($0, t) == 1 || (on == 0 && index($0, t " ") == 1) { on = 1 }
    on { print; if (index($0, ")")) on = 0 }' $files |
    grep -oE 'shadebook::[a-z_]+' | sed 's/shadebook:://' | sort -u | paste -sd, | sed 's/,/, /g'
}
# shellcheck disable=SC2086
defined=$(grep -hoE '^add_library\(shadebook_[a-z_]+ ' $files | sed -E 's/^add_library\(shadebook_([a-z_]+) $/\1/' | sort -u)
status=0
for t in $defined; do
  row=$(grep -E "^\| \`shadebook::$t\` \|" "$doc")
  if [[ -z $row ]]; then
    echo "docs/architecture.md: shadebook::$t (a CMake library) has no row"; status=1; continue
  fi
  said=$(awk -F' \\| ' '{print $3}' <<<"$row")
  [[ $said == "—" ]] && said=""
  want=$(links_of "$t")
  [[ $said == "$want" ]] || { echo "docs/architecture.md: shadebook::$t links '$want', the table says '$said'"; status=1; }
done
for t in $(grep -oE '^\| `shadebook::[a-z_]+` \|' "$doc" | sed -E 's/^\| `shadebook::([a-z_]+)` \|$/\1/'); do
  grep -qx "$t" <<<"$defined" || { echo "docs/architecture.md: shadebook::$t has a row but no CMake file defines it"; status=1; }
done
[[ $status -eq 0 ]] && echo "docs/architecture.md: the $(wc -w <<<"$defined") libraries and their links"
exit $status
