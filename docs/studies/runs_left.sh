# Sourced by the study scripts beside it. runs_still_to_make SAID: the run numbers, one per
# line, that `tbm study … --runs none` names in SAID (its stderr) as still to make
# ("still to make: --runs 1-3,7"); nothing when every run is in.
runs_still_to_make() {
  local line item
  line=$(sed -n 's/.*still to make: --runs \([0-9,-]*\).*/\1/p' <<< "$1")
  for item in ${line//,/ }; do
    if [[ $item == *-* ]]; then seq "${item%-*}" "${item#*-}"; else echo "$item"; fi
  done
}
