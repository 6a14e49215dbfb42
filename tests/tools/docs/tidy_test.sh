#!/bin/sh
# tests/tools/docs/tidy_test.sh SITE: every page of a `shadebook docs` site passes Debian's tidy
# (HTML Tidy 5) with no error and no warning.
site=$1
command -v tidy >/dev/null 2>&1 || { echo "tidy is not installed: apt-get install tidy (it is in tools/debian-packages.txt)"; exit 1; }
[ -f "$site/index.html" ] || { echo "$site/index.html: no site (docs_cli_test makes it)"; exit 1; }
status=0 pages=0
for f in $(find "$site" -name '*.html' | sort); do
  pages=$((pages + 1))
  out=$(tidy -q -e "$f" 2>&1)
  if [ $? -ne 0 ] || [ -n "$out" ]; then
    echo "$f:"; echo "$out"; status=1
  fi
done
[ "$pages" -ge 28 ] || { echo "only $pages pages in $site"; status=1; }
[ $status -eq 0 ] && echo "tidy: $pages pages, no errors or warnings"
exit $status
