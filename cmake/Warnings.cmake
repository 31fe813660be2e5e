# Warning and sanitizer flags for mocapnav's own targets (third-party headers are SYSTEM).
add_library(mocapnav_options INTERFACE)
target_compile_options(mocapnav_options INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
    -Wcast-align -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(MOCAPNAV_WERROR)
    target_compile_options(mocapnav_options INTERFACE -Werror)
endif()
# UBSan's 'undefined' leaves out two checks under GCC (float-divide-by-zero under clang too):
# a double cast to an integer it does not fit (float-cast-overflow: a tolerance file's 1.2e122
# mask reached an int unchecked) and a float divided by zero. mocapnav's code means neither,
# so both are on.
set(MOCAPNAV_UBSAN undefined,float-cast-overflow,float-divide-by-zero)
if(MOCAPNAV_FUZZ)
    # Coverage for libFuzzer on all of mocapnav's code, plus ASan and UBSan; the harness
    # executables add -fsanitize=fuzzer (fuzz/CMakeLists.txt).
    target_compile_options(mocapnav_options INTERFACE
        -fsanitize=fuzzer-no-link,address,${MOCAPNAV_UBSAN} -fno-omit-frame-pointer
        -fno-sanitize-recover=all)
    target_link_options(mocapnav_options INTERFACE -fsanitize=address,${MOCAPNAV_UBSAN})
elseif(MOCAPNAV_SANITIZE)
    target_compile_options(mocapnav_options INTERFACE
        -fsanitize=address,${MOCAPNAV_UBSAN} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(mocapnav_options INTERFACE -fsanitize=address,${MOCAPNAV_UBSAN})
endif()
# The checkout's paths are not compile definitions: they live in one generated file
# (core/build_info.h: SourceDir, DefaultDataDir), so ccache serves every other object of a
# fresh clone in another folder from the cache.

# mocapnav_plugin(NAME SOURCES... DEPS ...): a shared module, libmocapnav_NAME.so in
# build/plugins/, that a stage loads on first use (core/plugin.h). Only its entry point is
# exported.
function(mocapnav_plugin name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_library(mocapnav_plugin_${name} MODULE ${ARG_SOURCES})
    set_target_properties(mocapnav_plugin_${name} PROPERTIES
        OUTPUT_NAME mocapnav_${name} PREFIX lib
        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_include_directories(mocapnav_plugin_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(mocapnav_plugin_${name} PRIVATE ${ARG_DEPS} mocapnav_options)
    # The plugin's own symbols first: nothing of the program that loads it takes their place.
    target_link_options(mocapnav_plugin_${name} PRIVATE -Wl,-Bsymbolic)
    if(NOT MOCAPNAV_SANITIZE AND NOT MOCAPNAV_FUZZ)
        # (Sanitized, the runtime's symbols come from the program.)
        target_link_options(mocapnav_plugin_${name} PRIVATE -Wl,--no-undefined)
    endif()
endfunction()

# mocapnav_module(NAME SOURCES... [DEPS ...]): one static library per pipeline stage.
function(mocapnav_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(mocapnav_${name} STATIC ${ARG_SOURCES})
    target_include_directories(mocapnav_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(mocapnav_${name} PUBLIC ${ARG_DEPS} PRIVATE mocapnav_options ${ARG_PRIVATE_DEPS})
    add_library(mocapnav::${name} ALIAS mocapnav_${name})
endfunction()
