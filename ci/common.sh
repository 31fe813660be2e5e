# Shared by ci/demo and ci/test: install what is missing, link the shared data, build.
# Sourced, not run.

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# ccache (CMakeLists.txt uses it when installed): paths relative to the checkout, so a fresh
# clone in another folder is served from the cache of the last one.
export CCACHE_BASEDIR="$ROOT" CCACHE_NOHASHDIR=1 CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-12G}"

# Links data/cmu and data/extra to the shared clips when they sit beside the project
# (../shared/mocap), as in this repository's CI. Elsewhere, pass --mocap DIR or set
# MOCAPNAV_MOCAP (see docs/data.md).
link_shared_data() {
    mkdir -p data
    local name
    for name in cmu accad extra; do
        if [[ -d ../shared/mocap/$name && ! -e data/$name ]]; then
            ln -sfn "../../shared/mocap/$name" "data/$name"
        fi
    done
    if [[ ! -e data/cmu/MANIFEST.tsv && -z "${MOCAPNAV_MOCAP:-}" ]]; then
        echo "warning: no motion-capture data at data/cmu and MOCAPNAV_MOCAP is unset (see docs/data.md)" >&2
    fi
}

# build PRESET [CONFIGURE_PRESET]: configure once, then build. A build preset of its own
# configure preset's name (release, asan) builds everything; 'fuzz' builds the harnesses of
# the asan build.
build() {
    local preset="$1" configure="${2:-$1}"
    if [[ ! -f "build/$configure/build.ninja" ]]; then
        cmake --preset "$configure" >"build-$configure-configure.log" 2>&1 || { cat "build-$configure-configure.log"; return 1; }
        rm -f "build-$configure-configure.log"
    fi
    cmake --build --preset "$preset" -j "$(nproc)"
}

# Seconds since the script started, for the timing lines.
elapsed() { echo "$(( $(date +%s) - CI_START ))s"; }
CI_START=$(date +%s)
