# bash completion for magpend: subcommands, their options, and spec files / folders as arguments.
# Installed as share/bash-completion/completions/magpend; from a checkout:
#   source scripts/magpend-completion.bash
_magpend() {
  local cur prev sub
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev="${COMP_WORDS[COMP_CWORD-1]}"
  sub="${COMP_WORDS[1]}"
  local subcommands="run deps validate index report probe fit identify compare"
  if [[ ${COMP_CWORD} -eq 1 ]]; then
    COMPREPLY=($(compgen -W "${subcommands} --help --version" -- "${cur}"))
    return
  fi
  case "${prev}" in
    --out|--report|--diff) COMPREPLY=($(compgen -d -- "${cur}")); return ;;
    --makefile|--log|--trace|--magpend) COMPREPLY=($(compgen -f -- "${cur}")); return ;;
    --profile) COMPREPLY=($(compgen -W "full quick" -- "${cur}")); return ;;
    --model) COMPREPLY=($(compgen -W "1 2 hb" -- "${cur}")); return ;;
    --angle-unit|--lvm-angle-unit) COMPREPLY=($(compgen -W "counts deg rad" -- "${cur}")); return ;;
    --time-unit) COMPREPLY=($(compgen -W "s ms" -- "${cur}")); return ;;
    --delimiter) COMPREPLY=($(compgen -W "comma semicolon tab whitespace" -- "${cur}")); return ;;
    --decimal) COMPREPLY=($(compgen -W "point comma" -- "${cur}")); return ;;
    --intervals) COMPREPLY=($(compgen -W "profile linearised" -- "${cur}")); return ;;
    --lvm-encoding) COMPREPLY=($(compgen -W "utf-8 windows-1250 windows-1252" -- "${cur}")); return ;;
    --laws) COMPREPLY=($(compgen -W "viscous coulomb quadratic viscous+coulomb viscous+quadratic
                                     viscous+coulomb+stribeck" -- "${cur}")); return ;;
  esac
  local opts=""
  case "${sub}" in
    run) opts="--out -q --profile --help" ;;
    deps) opts="--makefile --out --profile --magpend --help" ;;
    validate) opts="--help" ;;
    index) opts="--help" ;;
    report) opts="--out --report --no-pdf --help" ;;
    probe) opts="--model --alpha --currents --sigma --set --json --frequency --amplitude
                 --amplitudes --phase --ic --help" ;;
    fit) opts="--log --free --model --set --sigma --segment --window --trace --json
               --angle-offset --intervals --lvm-angle --lvm-angle-unit --lvm-current-1
               --lvm-current-2 --lvm-encoding --lvm-segment --lvm-counts-per-rev --time-column
               --angle-column --current-1-column --current-2-column --angle-unit --time-unit
               --counts-per-rev --angle-resolution --sample-rate --delimiter --decimal
               --skip-lines --skip-non-data --help" ;;
    identify) opts="--out --no-report --json --laws --inertia --noise --threshold --lvm-angle
                    --lvm-angle-unit --lvm-current-1 --lvm-current-2 --lvm-encoding --lvm-segment
                    --lvm-counts-per-rev --time-column --angle-column --current-1-column
                    --current-2-column --angle-unit --time-unit --counts-per-rev
                    --angle-resolution --sample-rate --delimiter --decimal --skip-lines
                    --skip-non-data --help" ;;
    compare) opts="--diff --json --help" ;;
  esac
  if [[ "${cur}" == -* ]]; then
    COMPREPLY=($(compgen -W "${opts}" -- "${cur}"))
    return
  fi
  case "${sub}" in
    run|deps|validate) COMPREPLY=($(compgen -f -X '!*.yaml' -- "${cur}") $(compgen -d -- "${cur}")) ;;
    identify) COMPREPLY=($(compgen -f -- "${cur}")) ;;
    index|compare) COMPREPLY=($(compgen -d -- "${cur}") $(compgen -f -X '!*.json' -- "${cur}")) ;;
  esac
}
complete -o filenames -F _magpend magpend
