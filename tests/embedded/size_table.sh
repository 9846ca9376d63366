#!/bin/sh
# The code of an object per section of aniso_cache.h, largest first within each, in bytes:
#   sh tests/embedded/size_table.sh OBJECT [NM]
# OBJECT compiled with -g (nm -l finds each function's line); NM: arm-none-eabi-nm by default.
# Symbols without a line (tables the compiler made, string constants) are listed last.
obj=$1
nm=${2:-arm-none-eabi-nm}
grep -n '^/\* \(----\|====\) ' aniso_cache.h | sed 's/^\([0-9]*\):\/\* [-=]* *\(.*[^ =-]\) *[-=]* *\*\/.*$/\1 \2/' >"$obj.sections"
"$nm" -S -l -t d --size-sort "$obj" | awk -v sections="$obj.sections" '
  BEGIN { while ((getline l < sections) > 0) { n++; at[n] = l + 0; sub(/^[0-9]* /, "", l); name[n] = l } }
  NF >= 4 && $3 ~ /^[tTrRdDbB]$/ {
    line = 0
    if (NF >= 5 && match($5, /:[0-9]+$/)) line = substr($5, RSTART + 1) + 0
    s = 0
    for (k = 1; k <= n; k++) if (at[k] <= line) s = k
    total[s] += $2; all += $2
    list[s] = sprintf("%7d %s\n", $2, $4) list[s]
  }
  END {
    for (s = 1; s <= n; s++) if (total[s] > 0) printf "%6d  %s (line %d)\n%s", total[s], name[s], at[s], list[s]
    if (total[0] > 0) printf "%6d  (no line)\n%s", total[0], list[0]
    printf "%6d  every symbol\n", all
  }'
rm -f "$obj.sections"
