# bash completion for facsrig. Options are read from `facsrig [COMMAND] --help`
# when first needed, so they never fall behind the binary.
_facsrig_options() {
  local cmd=$1 var="_facsrig_opts_${1//-/_}"
  if [[ -z ${!var-} ]]; then
    local help
    # shellcheck disable=SC2086
    help=$("${_facsrig_bin:-facsrig}" $cmd --help 2>/dev/null) || return
    printf -v "$var" '%s' "$(grep -oE -- '(^|[ ,])--?[A-Za-z][A-Za-z0-9-]*' <<<"$help" | tr -d ' ,' | sort -u | tr '\n' ' ')"
  fi
  printf '%s' "${!var}"
}

_facsrig() {
  local cur prev words cword
  _init_completion 2>/dev/null || {
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD - 1]}
    words=("${COMP_WORDS[@]}")
    cword=$COMP_CWORD
  }
  _facsrig_bin=${words[0]}
  local commands="render inspect bench play heatmap devices hid-learn check"
  local cmd="" i
  for ((i = 1; i < cword; i++)); do
    if [[ " $commands " == *" ${words[i]} "* ]]; then
      cmd=${words[i]}
      break
    fi
  done

  case $prev in
    --log-level) COMPREPLY=($(compgen -W "error warn info debug" -- "$cur")); return ;;
    --camera) COMPREPLY=($(compgen -W "front three-quarter profile" -- "$cur")); return ;;
    --aa) COMPREPLY=($(compgen -W "none fxaa msaa" -- "$cur")); return ;;
    --kind) COMPREPLY=($(compgen -W "mapping profile timeline openface replay model" -- "$cur")); return ;;
    --profile)
      COMPREPLY=($(compgen -W "arkit openfacs" -- "$cur") $(compgen -f -X '!*.json' -- "$cur"))
      compopt -o filenames 2>/dev/null
      return ;;
    --model) COMPREPLY=($(compgen -f -X '!*.gl@(b|tf)' -- "$cur") $(compgen -d -- "$cur")); compopt -o filenames 2>/dev/null; return ;;
    --out | --video | --mapping | --timeline | --openface | --record | --record-devices | --device-replay | \
      --gamecontrollerdb | --screenshot | --learn-out)
      COMPREPLY=($(compgen -f -- "$cur"))
      compopt -o filenames 2>/dev/null
      return ;;
  esac

  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_facsrig_options "$cmd")" -- "$cur"))
  elif [[ -z $cmd ]]; then
    COMPREPLY=($(compgen -W "$commands" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
    compopt -o filenames 2>/dev/null
  fi
}
complete -F _facsrig facsrig
