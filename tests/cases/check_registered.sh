#!/usr/bin/env bash
# Every model registered in the sources is listed by the built binary, under its family:
#   check_registered.sh SPHSOLVE SOURCE_DIR...
# The expected models are read from the sources, not written here: each SHIZUKU_REGISTER(
# <family>Registry(), {"<name>", ...}) call in a .cpp under SOURCE_DIR (the one registration
# form, libraries/core/Registry.hpp), its family from the registry's constructor
# (`static XRegistry registry("<family>")`), and the kernels from the shapes' names in
# kernels/KernelShapes.hpp. A call the parser cannot read fails the test, so a new form of
# registration cannot slip past it. A model missing from `-list` means its library was dropped
# from the binary (the linker's --as-needed) or its source was not compiled (the folder globs).
set -u
bin=$1; shift
[ $# -ge 1 ] || { echo "usage: $0 SPHSOLVE SOURCE_DIR..."; exit 2; }
listing=$("$bin" -list) || { echo "$bin -list failed"; exit 1; }

# "family name" lines from the sources (perl: a registration spans lines).
expected=$(find "$@" -name '*.cpp' -print0 | xargs -0 perl -0777 -ne '
  while (/(\w+Registry)\(\)\s*\{\s*static\s+\w+\s+registry\("(\w+)"\)/g) { $family{$1} = $2; }
  push @calls, [$ARGV, $1, $2] while /^[^\n#]*SHIZUKU_REGISTER\(\s*(\w+Registry)\(\)\s*,\s*(?:\{\s*"(\w+)")?/mg;
  END {
    for my $c (@calls) {
      my ($file, $registry, $name) = @$c;
      defined $family{$registry} or die "$file: registry $registry() is not constructed in any scanned source\n";
      defined $name or die "$file: a SHIZUKU_REGISTER call whose model name this test cannot read\n";
      print "$family{$registry} $name\n";
    }
  }') || { echo "could not read the registrations from the sources"; exit 1; }
kernels=$(find "$@" -path '*kernels/KernelShapes.hpp' -print0 |
          xargs -0 perl -ne 'print "kernel $1\n" if /static constexpr const char\* name = "(\w+)"/')
expected=$(printf '%s\n%s\n' "$expected" "$kernels" | sed '/^$/d' | sort -u)
count=$(wc -l <<<"$expected")
# Every family has at least one built-in model; a scan that finds fewer families read nothing useful.
families=$(cut -d' ' -f1 <<<"$expected" | sort -u | wc -l)
[ "$families" -ge 8 ] || { echo "only $families model families found in the sources ($*):"; echo "$expected"; exit 1; }

missing=0
while read -r family name; do
  # The model's line under its own "family:" heading of -list.
  if ! awk -v f="$family:" -v n="$name" '/^[^ ]/ { in_f = ($1 == f) } in_f && $1 == n { found = 1 } END { exit !found }' <<<"$listing"; then
    echo "not listed by $bin under $family: $name"
    missing=1
  fi
done <<<"$expected"
[ $missing -eq 0 ] && echo "all $count models registered in the sources are listed ($families families)"
exit $missing
