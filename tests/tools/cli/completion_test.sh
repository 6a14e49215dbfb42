#!/usr/bin/env bash
# tests/tools/cli/completion_test.sh SHADEBOOK: the bash completion that `shadebook completion
# bash` generates, sourced in bash: it offers every option of every command (every name each
# command's --help lists), every command and subcommand, and the values of enumerated options
# (targets, formats, stages), also after '=' and inside comma-separated lists.
set -u
exe=$1
scratch=$(mktemp -d)  # under $TMPDIR when set
trap 'rm -rf "$scratch"' EXIT
if ! "$exe" completion bash >"$scratch/completion.bash"; then
  echo "FAIL: shadebook completion bash"
  exit 1
fi
bash -n "$scratch/completion.bash" || { echo "FAIL: the script does not parse"; exit 1; }
# shellcheck source=/dev/null
source "$scratch/completion.bash"
complete -p shadebook >/dev/null || { echo "FAIL: no completion registered for shadebook"; exit 1; }

failures=0
# offers WORD...: what completing the last word gives (one per line)
offers() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _shadebook
  printf '%s\n' "${COMPREPLY[@]}"
}
expect() {  # expect WANT WORD...
  local want=$1 got
  shift
  got=$(offers "$@")
  if ! grep -qxF -- "$want" <<<"$got"; then
    echo "FAIL: completing '$*' does not offer '$want'; it offers: $(tr '\n' ' ' <<<"$got")"
    failures=$((failures + 1))
  fi
}
expect_none() {  # expect_none UNWANTED WORD...
  local unwanted=$1 got
  shift
  got=$(offers "$@")
  if grep -qxF -- "$unwanted" <<<"$got"; then
    echo "FAIL: completing '$*' offers '$unwanted'"
    failures=$((failures + 1))
  fi
}

# Every command and subcommand, then every option each one's help lists.
section() {  # section TITLE: the first words of the rows under "TITLE:" in a help text on stdin
  awk -v t="$1:" '$0 == t { on = 1; next } on && /^$/ { on = 0 } on && /^  [^ ]/ { print $1 }'
}
paths=()
for c in $("$exe" --help | section commands); do
  paths+=("$c")
  expect "$c" shadebook ""
  help=$("$exe" "$c" --help)
  for title in benchmarks shells; do
    for s in $(section "$title" <<<"$help"); do
      paths+=("$c $s")
      expect "$s" shadebook "$c" ""
    done
  done
done
[[ ${#paths[@]} -ge 8 ]] || { echo "FAIL: only ${#paths[@]} commands found in the help: ${paths[*]}"; failures=$((failures + 1)); }
options=0
for p in "${paths[@]}"; do
  read -ra words <<<"$p"
  # option rows: "  -j, --jobs N   text": the names before the first double space, comma-separated
  while read -r names; do
    for n in $(grep -oE '(^|, )-[^ ,]+' <<<"$names" | sed 's/^, //'); do
      expect "$n" shadebook "${words[@]}" -
      options=$((options + 1))
    done
  done < <("$exe" "${words[@]}" --help |
    awk '$0 == "options:" { on = 1; next } on && /^$/ { on = 0 } on && /^  -/ { sub(/^  /, ""); sub(/  .*/, ""); print }')
done
[[ $options -ge 60 ]] || { echo "FAIL: only $options options checked"; failures=$((failures + 1)); }

# A few prefixes.
expect check shadebook ch
expect_none include shadebook ch
expect --targets shadebook check --tar
expect --target shadebook include --tar
expect -MD shadebook include -M
expect --quick shadebook bench check --q

# Enumerated values: after a space, after '=' (bash splits --opt=value at '='), inside a list.
expect gl330 shadebook check --targets ""
expect es300 shadebook check --targets e
expect_none gl330 shadebook check --targets e
expect gl330,es100 shadebook check --targets gl330,e
expect json shadebook check --format ""
expect json shadebook check --format = ""
expect json shadebook check --format =
expect html shadebook check --format = h
expect sarif shadebook validate --format s
expect lib shadebook validate --stage ""
expect auto shadebook validate --targets a
expect google shadebook include --lines g
expect frag,comp shadebook check --stages frag,c
expect softpipe shadebook check --driver ""
expect lavapipe shadebook check --driver l
expect swiftshader shadebook check --driver s
expect webgl shadebook check --backend w
expect egl,vulkan shadebook check --backend egl,v
expect webgl1 shadebook validate --targets w
expect es100,webgl2 shadebook validate --targets es100,webgl2
expect --kernel-timeout shadebook check --kern
expect cpp shadebook include --emit ""
expect es300 shadebook export --target e
expect frag shadebook export --stage f
expect --verify-proof shadebook export --ver
expect export shadebook bench ex

# Files: operands and file-valued options; nothing for an option that takes a free value.
touch "$scratch/shader.frag"
mkdir -p "$scratch/shaders"
expect "$scratch/shader.frag" shadebook validate "$scratch/sha"
expect "$scratch/shader.frag" shadebook include -o "$scratch/sha"
expect "$scratch/shaders" shadebook include -I "$scratch/sha"
expect_none "$scratch/shader.frag" shadebook include -I "$scratch/sha"
expect_none "$scratch/shader.frag" shadebook check --samples "$scratch/sha"
expect "$scratch/shader.frag" shadebook export --from "$scratch/sha"
expect_none "$scratch/shader.frag" shadebook export --prefix "$scratch/sha"

if [[ $failures -ne 0 ]]; then
  echo "$failures failures"
  exit 1
fi
echo "bash completion: ${#paths[@]} commands, $options option names, values and files: all offered"
