# bash completion for segrheo: subcommands, each one's options, help topics, and the dotted case
# keys after --set, --over, --vary and --free (from `segrheo help keys`). Installed by
# `cmake --install` as share/bash-completion/completions/segrheo; or `source` this file.
# The option lists must match `segrheo SUBCOMMAND --help` (tests/cli/test_help_cli.cpp checks).

_segrheo_options() {
  case "$1" in
    check) echo "--set" ;;
    run) echo "--out --no-plot --force --set" ;;
    calibrate) echo "--out --set --resume --restart --threads --cycles --stop-after" ;;
    compare) echo "--out --y-min --y-max --height-from --steady-from --block-time --raw-block-errors --no-plot --vary --set --band-samples" ;;
    fit) echo "--out --y-min --y-max --height-from --steady-from --block-time --raw-block-errors --no-plot --vary --set --band-samples --free --on" ;;
    sweep) echo "--over --zip --jobs --out --set --reference --y-min --y-max --plot --no-plot --restart --emit --collect" ;;
    help) echo "" ;;
    dem) echo "export-lammps analyse-lammps" ;;
  esac
}

_segrheo() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}
  local sub="" w
  for w in "${COMP_WORDS[@]:1:COMP_CWORD-1}"; do
    case "$w" in
      check|run|calibrate|compare|fit|sweep|help|dem) sub=$w; break ;;
    esac
  done
  if [[ -z "$sub" ]]; then
    mapfile -t COMPREPLY < <(compgen -W "check run calibrate compare fit sweep help dem --help --version" -- "$cur")
    return
  fi
  local program=${COMP_WORDS[0]}
  case "$prev" in
    --set|--over|--vary)
      compopt -o nospace 2>/dev/null
      mapfile -t COMPREPLY < <(compgen -S = -W "$("$program" help keys 2>/dev/null)" -- "$cur")
      return ;;
    --free)
      mapfile -t COMPREPLY < <(compgen -W "$("$program" help keys 2>/dev/null)" -- "$cur")
      return ;;
    --out|--emit|--collect)
      mapfile -t COMPREPLY < <(compgen -d -- "$cur")
      return ;;
    --height-from)
      mapfile -t COMPREPLY < <(compgen -W "case reference" -- "$cur")
      return ;;
    --on)
      mapfile -t COMPREPLY < <(compgen -W "f_L f_L,u" -- "$cur")
      return ;;
    --threads|--cycles|--stop-after|--jobs|--y-min|--y-max|--steady-from|--block-time|--band-samples|--plot)
      return ;;
  esac
  if [[ "$sub" == help ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$("$program" help 2>/dev/null | awk 'NR > 1 {print $1}')" -- "$cur")
    return
  fi
  if [[ "$cur" == -* || "$sub" == dem ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_segrheo_options "$sub") --help" -- "$cur")
    return
  fi
  # Case files and run directories.
  mapfile -t COMPREPLY < <(compgen -f -X '!*.@(yaml|yml|csv)' -- "$cur"; compgen -d -- "$cur")
}

complete -F _segrheo segrheo
