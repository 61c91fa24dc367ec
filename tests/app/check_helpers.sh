# Shared by the end-to-end shell tests (sourced, after `sulci` is set): a
# scratch folder to work in, and the two kinds of check with their counts.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
check() {  # check DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $what"; fi
}
# expect_error CODE WORD COMMAND...: exits with CODE and stderr names WORD
expect_error() {
  local code=$1 word=$2
  shift 2
  "$@" 2>err.txt >/dev/null
  local rc=$?
  if [ $rc -eq "$code" ] && grep -qF -- "$word" err.txt; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: '$*' exited $rc (want $code) with: $(cat err.txt) (want '$word')"
  fi
}
