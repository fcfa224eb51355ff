#!/usr/bin/env bash
# Installs everything StarBench needs on Debian 12: the Debian packages (clang, its
# sanitizer and libFuzzer runtimes and llvm-symbolizer for the fuzz build; poppler-utils'
# pdftoppm, with which the report tests render the PDF's pages; PostgreSQL 15, whose
# initdb/pg_ctl the archive tests start a throw-away cluster with, and libpq), and Qwt 6.3
# for Qt6 (built once from Debian's own upstream tarball into a prefix outside the repo).
# Idempotent: a second run finds everything in place and only says so.
#
# Environment:
#   STARBENCH_DEPS_PREFIX  where Qwt is built and installed (default ~/.cache/starbench/deps)
set -euo pipefail

say()  { printf '[setup] %s\n' "$*"; }
fail() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

DEPS_PREFIX="${STARBENCH_DEPS_PREFIX:-${HOME}/.cache/starbench/deps}"
QWT_VERSION=6.3.0
QWT_TARBALL="qwt_${QWT_VERSION}.orig.tar.bz2"
QWT_SHA256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
QWT_PREFIX="${DEPS_PREFIX}/qwt-${QWT_VERSION}-qt6"

PACKAGES=(
  cmake ninja-build g++ pkg-config bzip2 dpkg-dev ccache
  qt6-base-dev qt6-base-dev-tools qmake6 qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-svg-dev libqt6sql6-sqlite libgl-dev qt6-translations-l10n fonts-wqy-microhei
  libeigen3-dev libopencv-dev libopencv-videoio-dev libmodbus-dev libcfitsio-dev libsqlite3-dev libssl-dev
  libbenchmark-dev libgtest-dev python3-pymodbus python3-serial python3-serial-asyncio python3-numpy
  xvfb xauth poppler-utils
  postgresql-15 postgresql-common libpq-dev
  clang libclang-rt-14-dev llvm
  libaravis-dev libusb-1.0-0-dev aravis-tools aravis-tools-cli
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@";
  else fail "need root (or sudo) to run: $*"; fi
}

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    say "Debian packages: all ${#PACKAGES[@]} present"
    return
  fi
  say "Debian packages missing: ${missing[*]}"
  as_root apt-get update -q || fail "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q --no-install-recommends "${missing[@]}" \
    || fail "apt-get could not install: ${missing[*]}"
}

# A Qwt built for Qt6 already on the system (Fedora, Arch, vcpkg, Debian unstable)?
system_qwt_qt6() {
  local d
  for d in /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib /usr/local/lib; do
    [ -e "$d/libqwt-qt6.so" ] || [ -e "$d/libqwt6-qt6.so" ] && return 0
  done
  return 1
}

# The archive URI of the machine's own Debian source list (deb822 or one-line format).
debian_archive_uri() {
  local uri=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    uri=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" && $0 !~ /security/ { for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit} }' /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || fail "cannot find a Debian archive URI in /etc/apt/sources.list(.d)"
  printf '%s' "$uri"
}

fetch_qwt_tarball() {
  local work="$1"
  local tarball="${work}/${QWT_TARBALL}"
  if [ -f "$tarball" ] && echo "${QWT_SHA256}  ${tarball}" | sha256sum -c --quiet 2>/dev/null; then
    say "Qwt tarball already fetched and verified"
    return
  fi
  local uri; uri=$(debian_archive_uri)
  local aptdir="${work}/apt"
  mkdir -p "${aptdir}/lists/partial"
  printf 'deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] %s sid main\n' "$uri" > "${aptdir}/sources.list"
  local opts=(-o "Dir::Etc::sourcelist=${aptdir}/sources.list" -o Dir::Etc::sourceparts=/dev/null
              -o "Dir::State::Lists=${aptdir}/lists" -o APT::Sandbox::User=root)
  say "reading the unstable (sid) source index from the machine's own Debian archive"
  apt-get "${opts[@]}" update -q || fail "could not read the sid source index"
  say "fetching ${QWT_TARBALL} (the mirror may lack the .dsc and .debian.tar.xz; only the tarball is needed)"
  (cd "$work" && apt-get "${opts[@]}" source --download-only -q "qwt=${QWT_VERSION}-4") || true
  [ -f "$tarball" ] || fail "could not fetch ${QWT_TARBALL} from the sid sources"
  echo "${QWT_SHA256}  ${tarball}" | sha256sum -c --quiet \
    || fail "${QWT_TARBALL} has the wrong SHA-256 (expected ${QWT_SHA256})"
  say "Qwt tarball verified (SHA-256 ${QWT_SHA256})"
}

build_qwt() {
  if system_qwt_qt6; then
    say "Qwt for Qt6: found on the system"
    return
  fi
  if [ -f "${QWT_PREFIX}/.starbench-built" ]; then
    say "Qwt ${QWT_VERSION} for Qt6: already built in ${QWT_PREFIX}"
    return
  fi
  local work="${DEPS_PREFIX}/src"
  mkdir -p "$work"
  fetch_qwt_tarball "$work"
  rm -rf "${work}/qwt-${QWT_VERSION}"
  tar -xjf "${work}/${QWT_TARBALL}" -C "$work"
  local src="${work}/qwt-${QWT_VERSION}"
  [ -f "${src}/qwtconfig.pri" ] || fail "unexpected Qwt tarball layout (no qwtconfig.pri)"
  # Configure: our prefix, only the libraries StarBench uses (no OpenGL canvas, no designer plugin).
  sed -i \
    -e "s|^\(\s*QWT_INSTALL_PREFIX\s*=\).*|\1 ${QWT_PREFIX}|" \
    -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtDesigner\)|#\1|' \
    -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtExamples\)|#\1|' \
    -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtPlayground\)|#\1|' \
    -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtTests\)|#\1|' \
    -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtOpenGL\)|#\1|' \
    "${src}/qwtconfig.pri"
  grep -Eq '^\s*QWT_CONFIG\s*\+=\s*QwtPolar' "${src}/qwtconfig.pri" || echo 'QWT_CONFIG += QwtPolar' >> "${src}/qwtconfig.pri"
  grep -Eq '^\s*QWT_CONFIG\s*\+=\s*QwtSvg' "${src}/qwtconfig.pri" || echo 'QWT_CONFIG += QwtSvg' >> "${src}/qwtconfig.pri"
  say "building Qwt ${QWT_VERSION} with qmake6 into ${QWT_PREFIX} (a few minutes)"
  (cd "$src" && qmake6 qwt.pro && make -j"$(nproc)" && make install) > "${work}/qwt-build.log" 2>&1 \
    || { tail -n 30 "${work}/qwt-build.log" >&2; fail "Qwt build failed (log: ${work}/qwt-build.log)"; }
  touch "${QWT_PREFIX}/.starbench-built"
  say "Qwt ${QWT_VERSION} for Qt6 installed in ${QWT_PREFIX}"
}

install_packages
build_qwt
say "dependencies ready (Qwt prefix: ${QWT_PREFIX})"
