#!/usr/bin/env bash
# The bash completion that `magpend completion` writes offers every subcommand of `magpend --help`
# and, after `magpend SUB -`, every option of `magpend SUB --help`; an option's value completes
# from its choices (--profile: full quick) and a spec argument from *.yaml files. The options are
# read from CLI11's help text, not from the generator.
#
#   tests/cli/completion.sh MAGPEND WORK_DIR
set -euo pipefail
magpend=$1 work=$2
mkdir -p "$work"
script=$work/magpend-completion.bash
"$magpend" completion >"$script"
bash -n "$script" || { echo "FAIL: the completion is not valid bash"; exit 1; }
# What the completion offers for the words "$@" (the last one being completed).
offers() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _magpend
           printf "%s\n" "${COMPREPLY[@]}"' _ "$script" "$@"
}
status=0
commands=$("$magpend" --help | awk '/^(SUBCOMMANDS|Subcommands):/ {on = 1; next}
  on && /^  [a-z]/ {print $1} on && /^[^ ]/ {on = 0}')
[ -n "$commands" ] || { echo "FAIL: no subcommands in --help"; exit 1; }
top=$(offers magpend "")
for c in $commands; do
  grep -qx "$c" <<<"$top" || { echo "FAIL: 'magpend <TAB>' does not offer $c"; status=1; }
  # Every option spelling of the subcommand's help: "  -q,--quiet", "  --out TEXT", …
  options=$("$magpend" "$c" --help | grep -oE '^ +(-[A-Za-z0-9],)?--?[A-Za-z0-9][A-Za-z0-9-]*' |
    tr ',' '\n' | tr -d ' ')
  offered=$(offers magpend "$c" -)
  for o in $options; do
    grep -qx -- "$o" <<<"$offered" || { echo "FAIL: 'magpend $c -<TAB>' does not offer $o"; status=1; }
  done
  count=$((${count:-0} + $(wc -w <<<"$options")))
done
[ "$(offers magpend run --profile "" | sort | tr '\n' ' ')" = "full quick " ] ||
  { echo "FAIL: 'magpend run --profile <TAB>' does not offer full quick"; status=1; }
touch "$work/a.yaml" "$work/b.txt"
spec=$(offers magpend validate "$work/")
grep -q 'a\.yaml$' <<<"$spec" && ! grep -q 'b\.txt$' <<<"$spec" ||
  { echo "FAIL: 'magpend validate <TAB>' does not offer spec files alone: $spec"; status=1; }
[ $status -eq 0 ] && echo "completion: $(wc -w <<<"$commands") subcommands, $count options offered"
exit $status
