# The assertions of the shell tests in this folder (sourced): each check prints ok/FAILED and
# leaves `fail` at 1 once one failed.
#   check "what" COMMAND...   the command must succeed
#   has "$text" piece          the text contains the piece (fixed string)
#   lacks "$text" piece        it does not
fail=0
check() {
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
has() { grep -qF -- "$2" <<<"$1"; }
lacks() { ! grep -qF -- "$2" <<<"$1"; }
