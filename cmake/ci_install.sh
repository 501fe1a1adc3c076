# cmake/ci_install.sh: sourced by the bash CI scripts (cmake/ci_arm.sh, ci_fuzz.sh, ci_qemu.sh).
#   install_missing TAG PACKAGE...   apt-get installs the Debian packages that are missing, as
#                                    root or with sudo; does nothing without dpkg.
install_missing() {
  local tag=$1 missing=() p
  shift
  command -v dpkg >/dev/null 2>&1 || return 0
  for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  echo "$tag: installing ${missing[*]}"
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    "${missing[@]}"
}
